// What verification.model_coverage makes of one posed model (Judgement),
// and its verdict on the poses next to it: a rung pitch down and up the
// rails, and 5 or 10 cm across the rungs (judge_shifts). Along the rails
// a ladder repeats itself every pitch; only the rails' ends in sight, or
// a known floor under its feet, tell those poses apart.
#pragma once

#include <Eigen/Core>
#include <cstdio>
#include <string>

namespace ladderflow {
namespace {

// What the scan shows of one posed model.
struct Judgement {
  std::size_t facing = 0, expected = 0, confirmed = 0, hidden = 0, unsampled = 0;
  std::size_t holes = 0, holes_filled = 0, holes_self_hidden = 0, holes_unseen = 0;
  std::size_t ends = 0, ends_filled = 0;
  std::size_t ends_below = 0, ends_above = 0;  // of `ends`, those under the rails' feet and over their tops
  std::size_t ends_below_filled = 0, ends_above_filled = 0;
  double coverage() const { return expected ? static_cast<double>(confirmed) / static_cast<double>(expected) : 0.0; }
  double occupancy(std::size_t min_holes) const {
    return holes >= min_holes ? static_cast<double>(holes_filled) / static_cast<double>(holes) : 0.0;
  }
  double end_fill(std::size_t min_ends) const {
    return ends >= min_ends ? static_cast<double>(ends_filled) / static_cast<double>(ends) : 0.0;
  }
};

// Across the rungs, the poses judged beside the one checked (metres along its x).
constexpr double kSideOffsets[] = {-0.10, -0.05, 0.05, 0.10};

inline Eigen::Matrix4d shifted(const Eigen::Matrix4d& pose, double along_z) {
  Eigen::Matrix4d out = pose;
  out.topRightCorner<3, 1>() += along_z * pose.block<3, 1>(0, 2);
  return out;
}

inline std::string fixed(double v, int digits = 3) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.*f", digits, v);
  return text;
}

// The fit (coverage - hole occupancy - end fill) of the pose and of its
// neighbours, and what tells them apart.
struct Shifts {
  double fit;
  const Judgement *pose, *down, *up;  // the pose, and the poses a pitch down and up its rails
  double fit_down, fit_up;
  double fit_side[4];  // at kSideOffsets
  bool on_floor;       // the pose stands on a known floor
  bool under_lowest;   // else, its foot was put under the scan's lowest returns
  double pitch, margin;
  std::size_t min_end_samples;
};

struct ShiftVerdict {
  bool refused = false;
  std::string reason;  // appended to the verification's reason
  std::string origin;  // the result's `origin` (JSON)
  int move = 0;        // contradicted: -1 or 1, the direction along the rails of the pose that fits better
  bool ambiguous = false;
};

inline ShiftVerdict judge_shifts(const Shifts& s) {
  ShiftVerdict v;
  std::string fits = "\"fit\": " + fixed(s.fit);
  double best_other = -1e9;
  int best_k = 0;
  bool settled = true;  // every shift along the rails ruled out by what is in view
  for (int k : {-1, 1}) {
    // Standing on a known floor, the ladder cannot go a pitch further
    // down: its foot would be under the floor, where no beam reaches to
    // say so (and a noisy floor's returns fill the samples under the
    // rails' feet, which favours the shift down).
    if (k < 0 && s.on_floor) {
      fits += ", \"fit_down\": \"under the floor\"";
      continue;
    }
    const double f = k < 0 ? s.fit_down : s.fit_up;
    fits += std::string(", \"fit_") + (k < 0 ? "down" : "up") + "\": " + fixed(f);
    if (f > best_other) best_other = f, best_k = k;
    // The two poses differ only at the rails' ends: past this pose's end
    // on that side, and past the other's end on the far side. A worse fit
    // with neither in sight (cut off by the field of view) is noise, not
    // the rails' end: it rules nothing out.
    const Judgement& other = k < 0 ? *s.down : *s.up;
    const std::size_t telling = k < 0 ? s.pose->ends_below + other.ends_above : s.pose->ends_above + other.ends_below;
    if (s.fit - f <= s.margin || telling < s.min_end_samples) settled = false;
  }
  // Across the rungs: sparse scan lines (a 32-ring lidar) confirm rungs
  // wherever the model slides along them; only the rails pin it, and a
  // pose that fits better a few centimetres to the side is not settled.
  double best_side = -1e9, best_offset = 0;
  for (std::size_t k = 0; k < 4; ++k)
    if (s.fit_side[k] > best_side) best_side = s.fit_side[k], best_offset = kSideOffsets[k];
  fits += ", \"fit_side\": " + fixed(best_side);
  const std::string step = "\"step_m\": " + fixed(s.pitch);
  // Of the two kinds of neighbour, the one that fits best says what is
  // wrong: a pose whole pitches off along the rails fits worse a few
  // centimetres aside too, but less so, as its rails' ends are then missed.
  if (best_side > s.fit + s.margin && best_side > best_other) {
    v.refused = true;
    v.reason = "; the pose " + fixed(100 * std::abs(best_offset), 0) + " cm to the side fits better (" + fixed(best_side, 2) +
               " against " + fixed(s.fit, 2) + "): the fit across the rungs is not settled";
    v.origin = "{\"along_rails\": \"not judged\", " + step + ", " + fits + "}";
  } else if (best_other > s.fit + s.margin) {
    v.refused = true;
    v.reason = "; the pose one rung pitch " + std::string(best_k < 0 ? "down" : "up") + " the rails fits better (" +
               fixed(best_other, 2) + " against " + fixed(s.fit, 2) + "): the origin along the rails is wrong";
    v.origin = "{\"along_rails\": \"contradicted\", " + step + ", " + fits + "}";
    v.move = best_k;
  } else if (!settled) {
    const std::string from = s.on_floor       ? "the floor: the ladder is taken to stand on it"
                             : s.under_lowest ? "the scan's lowest returns: the floor, out of view, is no higher"
                                              : "the fit: nothing in view decides it";
    v.reason = "; origin along the rails ambiguous by " + fixed(s.pitch, 2) + " m (neither end of the rails in view), taken from " + from;
    v.origin = "{\"along_rails\": \"ambiguous\", " + step + ", \"origin_from\": \"" +
               (s.on_floor ? "floor" : s.under_lowest ? "lowest returns" : "fit") + "\", " + fits + "}";
    v.ambiguous = true;
  } else {
    const char* by = s.on_floor ? "the floor below and the rails' ends in view above" : "the rails' ends in view";
    v.origin = "{\"along_rails\": \"decided\", \"decided_by\": \"" + std::string(by) + "\", " + step + ", " + fits + "}";
  }
  return v;
}

}  // namespace
}  // namespace ladderflow
