// Which way is up, from a scan: the floor first, the walls when no floor
// is in view, the sensor's own z when the scan shows neither. Used by
// geometry.gravity_frame, which turns the scan into a level frame so that
// no later stage assumes the sensor is level.
//
// Planes are fitted on a thinned copy of the scan (one point per 10 cm
// voxel, so near surfaces do not outvote far ones). A plane below the
// sensor whose normal is within `max_tilt` of the prior up is a floor
// candidate; a direction is scored by the area of the planes parallel to it
// (floor, box tops, ceiling) and square to it (walls, box sides), times a
// prior that prefers directions near the prior up; with clutter_tie_break,
// a wall that scores within half of the floor is weighed against it by
// what stands on each (drums, boxes and ladders stand on the floor), which
// a sensor tilted about 45 deg in a box room needs. The winning floor is
// refitted on every point of the scan near it, which is what makes the
// level frame's floor flat to a fraction of a degree.
#pragma once

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "plane_ransac.hpp"
#include "under_floor.hpp"

namespace ladderflow {

struct GravityEstimate {
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();  // sensor frame, unit, against gravity
  std::string source = "sensor z";                // floor | walls | sensor z
  double confidence = 0;                          // 0 to 1
  double floor_area_m2 = 0;
  double floor_height_m = std::nan("");  // sensor above the floor, along `up`; NaN when returns lie under the plane
  std::size_t under_floor = 0;           // returns more than `under_floor_m` under the floor plane
  int planes = 0;
  double runner_up_deg = std::nan("");   // how far the best other direction was
};

struct GravityOptions {
  double max_tilt_rad = 50 * M_PI / 180;  // floors farther than this from prior_up are walls
  double voxel_m = 0.10;
  double distance_m = 0.06;               // RANSAC inlier distance on the thinned scan
  double min_area_m2 = 0.5;
  int max_planes = 8;
  int iterations = 300;
  std::size_t max_sample = 40000;         // points looked at before thinning (stride sample)
  std::uint64_t seed = 1;
  bool clutter_tie_break = false;         // a floor and a wall about as likely (within 2x): the one more stands on wins
  double under_floor_m = kUnderFloorDepthM;  // a floor has nothing under it: returns this far below make it a box top
};

namespace gravity_detail {

struct Plane {
  Eigen::Vector3d normal;  // toward the sensor
  double offset = 0;       // distance of the sensor from the plane
  double area = 0;
};

inline double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.dot(b), -1.0, 1.0));
}

inline std::vector<Eigen::Vector3f> thinned(const std::vector<Eigen::Vector3f>& points, const GravityOptions& o) {
  const std::size_t stride = std::max<std::size_t>(1, points.size() / std::max<std::size_t>(1, o.max_sample));
  // The cells seen: an open-addressing table of their keys (a key is 63
  // bits, so all ones marks a free slot), at most half full. A node-based
  // set cost an allocation per point.
  const std::size_t sampled = (points.size() + stride - 1) / stride;
  std::size_t capacity = 16;
  while (capacity < 2 * sampled) capacity *= 2;
  constexpr std::uint64_t free_slot = ~std::uint64_t{0};
  std::vector<std::uint64_t> seen(capacity, free_slot);
  const auto first_time = [&](std::uint64_t key) {
    for (std::size_t slot = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> 20) & (capacity - 1);;
         slot = (slot + 1) & (capacity - 1)) {
      if (seen[slot] == key) return false;
      if (seen[slot] == free_slot) return seen[slot] = key, true;
    }
  };
  std::vector<Eigen::Vector3f> out;
  for (std::size_t i = 0; i < points.size(); i += stride) {
    const Eigen::Vector3f& p = points[i];
    if (!p.allFinite() || p.cwiseAbs().maxCoeff() > 1e4f) continue;
    const auto cell = [&](float v) { return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v / o.voxel_m)) + (1 << 20)) & 0x1fffff; };
    if (first_time(cell(p.x()) << 42 | cell(p.y()) << 21 | cell(p.z()))) out.push_back(p);
  }
  return out;
}

// Least-squares plane through the points of `all` within `distance` of
// `plane`, normal kept on the sensor's side.
inline Plane refit(const std::vector<Eigen::Vector3f>& all, const Plane& plane, double distance) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  Eigen::Matrix3d outer = Eigen::Matrix3d::Zero();
  std::size_t count = 0;
  for (const auto& pf : all) {
    const Eigen::Vector3d p = pf.cast<double>();
    if (std::abs(plane.normal.dot(p) + plane.offset) > distance) continue;
    sum += p, outer += p * p.transpose(), ++count;
  }
  if (count < 10) return plane;
  const Eigen::Vector3d centroid = sum / static_cast<double>(count);
  const Eigen::Matrix3d covariance = outer / static_cast<double>(count) - centroid * centroid.transpose();
  Eigen::Vector3d n = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors().col(0);
  if (n.dot(plane.normal) < 0) n = -n;
  Plane out = plane;
  out.normal = n;
  out.offset = -n.dot(centroid);
  return out;
}

// The floor plane refitted on every point of the scan within 5 and then
// 3 cm of `plane`: what makes the level frame's floor flat to a fraction
// of a degree, whether the plane was searched for or followed.
inline Plane fitted_floor(const std::vector<Eigen::Vector3f>& all, const Plane& plane) {
  return refit(all, refit(all, plane, 0.05), 0.03);
}

}  // namespace gravity_detail

// `prior_up`: the sensor's +z when nothing is known, or against a given
// gravity (then `max_tilt` is how far the floor may be from it).
inline GravityEstimate estimate_gravity(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& prior_up,
                                        const GravityOptions& o) {
  using namespace gravity_detail;
  GravityEstimate out;
  out.up = prior_up.normalized();
  std::vector<Eigen::Vector3f> remaining = thinned(points, o);
  const std::vector<Eigen::Vector3f> thin = remaining;
  const double cell_area = o.voxel_m * o.voxel_m;
  std::vector<Plane> planes;
  for (int k = 0; k < o.max_planes && remaining.size() >= 3; ++k) {
    const auto fit = PlaneRansac(remaining).fit(static_cast<float>(o.distance_m), o.iterations, o.seed + static_cast<std::uint64_t>(k));
    if (!fit) break;
    Plane plane{fit->head<3>().cast<double>(), static_cast<double>((*fit)[3]), 0};
    if (plane.offset < 0) plane.normal = -plane.normal, plane.offset = -plane.offset;
    std::vector<Eigen::Vector3f> rest;
    std::size_t inliers = 0;
    for (const auto& p : remaining) {
      if (std::abs(plane.normal.dot(p.cast<double>()) + plane.offset) <= o.distance_m) ++inliers;
      else rest.push_back(p);
    }
    plane.area = static_cast<double>(inliers) * cell_area;
    if (plane.area < o.min_area_m2) break;
    planes.push_back(plane);
    remaining.swap(rest);
  }
  out.planes = static_cast<int>(planes.size());
  if (planes.empty()) return out;

  const double parallel = std::cos(5 * M_PI / 180), square = std::sin(5 * M_PI / 180);
  const auto support = [&](const Eigen::Vector3d& u) {
    double s = 0;
    for (const auto& p : planes) {
      const double c = std::abs(p.normal.dot(u));
      if (c > parallel || c < square) s += p.area;
    }
    return s;
  };
  const auto prior = [&](const Eigen::Vector3d& u) {
    const double a = angle(u, out.up) / (30 * M_PI / 180);
    return std::exp(-a * a);
  };
  // Floor candidates: planes below the sensor, near enough the prior up,
  // with nothing under them. In a tower whose floor is out of view, a plane
  // through both sides of the curved wall's band, or the drums' tops, has
  // the wall's lower returns under it.
  std::vector<char> candidate(planes.size(), 0);
  for (std::size_t i = 0; i < planes.size(); ++i)
    candidate[i] = angle(planes[i].normal, out.up) <= o.max_tilt_rad && planes[i].offset >= 0.1 &&
                   could_be_floor(returns_under(thin, planes[i].normal, planes[i].offset, o.under_floor_m), thin.size());
  int best = -1;
  double best_score = 0, runner_score = 0;
  for (std::size_t i = 0; i < planes.size(); ++i) {
    if (!candidate[i]) continue;
    const double score = support(planes[i].normal) * prior(planes[i].normal);
    if (best >= 0 && angle(planes[i].normal, planes[best].normal) < 10 * M_PI / 180) {
      // The same direction: keep the larger plane (the floor, not a box top).
      if (planes[i].area > planes[best].area) best = static_cast<int>(i), best_score = std::max(best_score, score);
      continue;
    }
    if (score > best_score) {
      if (best >= 0) runner_score = best_score, out.runner_up_deg = angle(planes[i].normal, planes[best].normal) * 180 / M_PI;
      best = static_cast<int>(i), best_score = score;
    } else if (score > runner_score) {
      runner_score = score;
      out.runner_up_deg = angle(planes[i].normal, planes[best].normal) * 180 / M_PI;
    }
  }
  if (best >= 0 && o.clutter_tie_break) {
    // A sensor tilted about 45 deg sees the floor and a wall about as far
    // from its z, and in a box room both directions have the same planes
    // parallel and square to them. What stands on the floor settles it:
    // drums, boxes, the ladder's foot, all within a metre and a half
    // above it, where only what stands near a wall is above the wall.
    int other = -1;
    double other_score = 0;
    for (std::size_t i = 0; i < planes.size(); ++i) {
      if (!candidate[i] || angle(planes[i].normal, planes[best].normal) < 60 * M_PI / 180) continue;
      const double score = support(planes[i].normal) * prior(planes[i].normal);
      if (score > other_score) other = static_cast<int>(i), other_score = score;
    }
    if (other >= 0 && other_score > 0.5 * best_score) {
      const auto standing_on = [&](const Plane& plane) {
        std::size_t n = 0;
        for (const auto& p : remaining) {
          const double height = plane.normal.dot(p.cast<double>()) + plane.offset;
          n += height > 0.1 && height < 1.5;
        }
        return n;
      };
      if (standing_on(planes[other]) > 1.25 * standing_on(planes[best])) {
        runner_score = best_score, out.runner_up_deg = angle(planes[other].normal, planes[best].normal) * 180 / M_PI;
        best = other, best_score = other_score;
        if (runner_score > best_score) std::swap(runner_score, best_score);
      }
    }
  }
  if (best >= 0) {
    const Plane floor = fitted_floor(points, planes[best]);
    out.up = floor.normal;
    out.source = "floor";
    out.floor_area_m2 = planes[best].area;
    // Its direction is up whatever it is, but a horizontal plane with
    // returns under it (the tops of drums and boxes in a tower whose floor
    // is out of view) is not the floor a ladder stands on.
    out.under_floor = returns_under(points, floor.normal, floor.offset, o.under_floor_m);
    out.floor_height_m = could_be_floor(out.under_floor, points.size()) ? floor.offset : std::nan("");
    out.confidence = std::min(1.0, planes[best].area / 2.0) * (1.0 - runner_score / best_score);
    return out;
  }
  // No floor: up is square to every wall (a curved wall gives many strips).
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  double wall_area = 0;
  for (const auto& p : planes)
    if (std::abs(p.normal.dot(out.up)) < std::sin(o.max_tilt_rad)) scatter += p.area * p.normal * p.normal.transpose(), wall_area += p.area;
  if (wall_area <= 0) return out;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(scatter);
  const Eigen::Vector3d lambda = solver.eigenvalues();  // ascending
  if (lambda[1] < 0.05 * lambda[2]) return out;          // all walls parallel: up could turn about their normal
  Eigen::Vector3d up = solver.eigenvectors().col(0);
  if (up.dot(out.up) < 0) up = -up;
  if (angle(up, out.up) > o.max_tilt_rad) return out;
  out.up = up;
  out.source = "walls";
  out.confidence = 0.5 * std::min(1.0, wall_area / 4.0) * std::min(1.0, lambda[1] / lambda[2] / 0.3);
  return out;
}

// The floor followed from the last scan's: the plane `prior_height_m`
// under the sensor along `prior_up` (the last scan's level frame, in this
// scan's sensor frame, which moved a little since), refitted on this
// scan's returns within 15 and then 8 cm of it (a sample of them), then
// on every return within 5 and 3 cm, as the estimate from scratch ends.
// Nothing when too few returns lie near it, when it turned more than
// `max_turn_rad` from the prior, or when returns lie under it (not a
// floor): the scan is then estimated from scratch.
inline std::optional<GravityEstimate> follow_floor(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& prior_up,
                                                   double prior_height_m, const GravityOptions& o,
                                                   double max_turn_rad = 6 * M_PI / 180) {
  using namespace gravity_detail;
  if (!(prior_height_m > 0.1) || !prior_up.allFinite() || prior_up.norm() < 0.5) return std::nullopt;
  const std::size_t stride = std::max<std::size_t>(1, points.size() / std::max<std::size_t>(1, o.max_sample));
  std::vector<Eigen::Vector3f> sample;
  sample.reserve(points.size() / stride + 1);
  for (std::size_t i = 0; i < points.size(); i += stride) sample.push_back(points[i]);
  const Plane prior{prior_up.normalized(), prior_height_m, 0};
  const Plane near = refit(sample, refit(sample, prior, 0.15), 0.08);
  std::size_t on_it = 0;
  for (const auto& p : sample) on_it += std::abs(near.normal.dot(p.cast<double>()) + near.offset) <= 0.05;
  if (on_it < std::max<std::size_t>(200, sample.size() / 50)) return std::nullopt;
  const Plane floor = fitted_floor(points, near);
  if (angle(floor.normal, prior.normal) > max_turn_rad || !(floor.offset > 0.1)) return std::nullopt;
  GravityEstimate out;
  out.under_floor = returns_under(points, floor.normal, floor.offset, o.under_floor_m);
  if (!could_be_floor(out.under_floor, points.size())) return std::nullopt;
  out.up = floor.normal;
  out.source = "floor";
  out.floor_height_m = floor.offset;
  out.floor_area_m2 = std::nan("");  // not measured: the plane was followed, not searched for
  out.confidence = 1;
  return out;
}

// Rows: the level frame's axes in the sensor frame. z is `up`; x is the
// sensor's x laid level (its y when x points nearly up or down).
inline Eigen::Matrix3d level_from_sensor(const Eigen::Vector3d& up) {
  const Eigen::Vector3d z = up.normalized();
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - z.x() * z;
  if (x.norm() < 0.3) x = Eigen::Vector3d::UnitY() - z.y() * z;
  x.normalize();
  Eigen::Matrix3d R;
  R.row(0) = x.transpose();
  R.row(1) = z.cross(x).transpose();
  R.row(2) = z.transpose();
  return R;
}

}  // namespace ladderflow
