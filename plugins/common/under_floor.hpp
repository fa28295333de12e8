// A floor has nothing under it. A level plane with more returns under it
// than stray beams make (the tops of boxes and drums in a tower whose
// floor is out of view, a plane through a curved wall's band) is not the
// floor a ladder stands on. Used by geometry.gravity_frame's estimate and
// by filters.remove_planes.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cstddef>
#include <vector>

namespace ladderflow {

// How far under a plane a return must lie to count against it being the floor.
constexpr double kUnderFloorDepthM = 0.15;

// How many of `points` lie more than `depth` under the plane n.p + offset = 0 (n toward the sensor).
inline std::size_t returns_under(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& normal, double offset,
                                 double depth = kUnderFloorDepthM) {
  std::size_t n = 0;
  for (const auto& p : points) n += normal.dot(p.cast<double>()) + offset < -depth;
  return n;
}

// Whether `under` returns under a plane, of `points` in all, still allow it to be the floor (noise, a drain, stray beams).
inline bool could_be_floor(std::size_t under, std::size_t points) { return under <= std::max<std::size_t>(50, points / 100); }

}  // namespace ladderflow
