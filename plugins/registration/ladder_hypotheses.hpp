// The hypotheses registration.ladder_axis makes (a ladder's pose, how well
// its shape and the candidates support it, what it was made from), and
// which of them go on: the best, and the best of the others that stands
// apart from it (another place or another direction), for a pass of its
// own when the best is not confirmed.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <vector>

namespace ladderflow {

struct Hypothesis {
  Eigen::Matrix4d T;  // T_sensor_model
  double score;
  const char* kind;   // whole ladder, short face, rail pair, lone rail
};

struct ChosenHypotheses {
  const Hypothesis* best = nullptr;
  const Hypothesis* runner_up = nullptr;
};

// The first of equal scores wins, as the hypotheses are made in a fixed
// order. The runner-up's middle (`mid_height_m` up its rails) lies
// `apart_m` from the best's, or its axes are turned `apart_rad` from them.
inline ChosenHypotheses choose_hypotheses(const std::vector<Hypothesis>& made, double mid_height_m, double apart_m,
                                          double apart_rad) {
  ChosenHypotheses chosen;
  for (const auto& h : made)
    if (h.score > 0 && (!chosen.best || h.score > chosen.best->score)) chosen.best = &h;
  if (!chosen.best) return chosen;
  const Hypothesis& best = *chosen.best;
  const Eigen::Vector3d best_mid = best.T.block<3, 1>(0, 3) + mid_height_m * best.T.block<3, 1>(0, 2);
  for (const auto& h : made) {
    if (&h == &best || h.score <= 0 || (chosen.runner_up && h.score <= chosen.runner_up->score)) continue;
    const Eigen::Vector3d h_mid = h.T.block<3, 1>(0, 3) + mid_height_m * h.T.block<3, 1>(0, 2);
    const Eigen::Matrix3d turn = best.T.block<3, 3>(0, 0).transpose() * h.T.block<3, 3>(0, 0);
    const double angle = std::acos(std::clamp(0.5 * (turn.trace() - 1.0), -1.0, 1.0));
    if ((h_mid - best_mid).norm() >= apart_m || angle >= apart_rad) chosen.runner_up = &h;
  }
  return chosen;
}

// Whether `p` lies in the face of one of the first `count` hypotheses:
// within half the ladder's `width` (and 5 cm) of its middle line, and
// `depth` (and 10 cm) of its plane.
inline bool lies_in_a_face(const std::vector<Hypothesis>& made, std::size_t count, const Eigen::Vector3d& p, double width,
                           double depth) {
  for (std::size_t k = 0; k < std::min(count, made.size()); ++k) {
    const Eigen::Matrix4d& T = made[k].T;
    const Eigen::Vector3d q = T.topLeftCorner<3, 3>().transpose() * (p - T.topRightCorner<3, 1>());
    if (std::abs(q.x()) < 0.5 * width + 0.05 && std::abs(q.y()) < depth + 0.1) return true;
  }
  return false;
}

}  // namespace ladderflow
