// The part of the scan verification.model_coverage looks at: cones from
// the sensor around the posed ladder, so that the sensor view (its depth
// and sample cells) is built from the returns that can matter only.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "../common/ladder_dimensions.hpp"
#include "../common/sensor_view.hpp"
#include "ladderflow/types.hpp"

namespace ladderflow {
namespace {

// A cone around the ladder's middle that holds every point within half a
// metre of it. From closer than that (the one cone would be the whole
// sphere), cones around eight slices of the box that holds every point
// judged: the model, its hole and end samples, at the pose and its shifts
// by a pitch along the rails and 10 cm across. A slice's cone takes in
// each point of its box (half its diagonal from the centre) and every cell
// sight() looks at around it: the lateral window (`inlier_m`, or 0.8 of
// the angular step), the 4 deg line gap, a few cells of rounding.
// `to_sensor_frame` turns the pose's frame into the scan's.
inline std::vector<SensorView::Cone> view_cones(const LadderDimensions& dims, const PointCloud& model,
                                                const Eigen::Matrix4d& pose, const Eigen::Matrix3f& to_sensor_frame,
                                                double inlier_m, double angular_step_rad) {
  const double middle_z = 0.5 * (dims.bottom_z + dims.top_z);
  const Eigen::Vector3f middle = (pose * Eigen::Vector4d(0, 0, middle_z, 1)).head<3>().cast<float>();
  const double reach = 0.5 * std::hypot(dims.top_z - dims.bottom_z, 2 * dims.rail_x) + 0.5;
  std::vector<SensorView::Cone> cones;
  if (middle.norm() > reach) {
    cones.push_back({to_sensor_frame * middle, std::asin(reach / middle.norm()) + 0.05});
    return cones;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const auto& p : model.points) lo = lo.cwiseMin(p.cast<double>()), hi = hi.cwiseMax(p.cast<double>());
  const double shift = std::max(0.0, dims.pitch);
  lo -= Eigen::Vector3d(0.11, 0.01, 2 * shift + 0.01), hi += Eigen::Vector3d(0.11, 0.01, 2 * shift + 0.01);
  constexpr int kSlices = 8;
  for (int k = 0; k < kSlices && lo.allFinite(); ++k) {
    const double z0 = lo.z() + (hi.z() - lo.z()) * k / kSlices, z1 = lo.z() + (hi.z() - lo.z()) * (k + 1) / kSlices;
    const Eigen::Vector3d centre_model(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), 0.5 * (z0 + z1));
    const double half_diagonal = 0.5 * Eigen::Vector3d(hi.x() - lo.x(), hi.y() - lo.y(), z1 - z0).norm();
    const Eigen::Vector3d centre = (pose * centre_model.homogeneous()).head<3>();
    const double d = centre.norm();
    double angle = M_PI;
    if (d > half_diagonal) {
      const double window_rad = std::min(0.5, std::max(inlier_m / (d - half_diagonal), 0.8 * angular_step_rad));
      angle = std::min(M_PI, std::asin(half_diagonal / d) + window_rad + 0.1);
    }
    cones.push_back({to_sensor_frame * centre.cast<float>(), angle});
  }
  return cones;
}

}  // namespace
}  // namespace ladderflow
