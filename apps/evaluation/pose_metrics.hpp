// The accuracy metrics of ../shared/conventions.md: position error (model
// origins, with its sensor-axis parts), rotation error (angle of the
// relative rotation) and yaw error, each the minimum over the symmetries
// the model declares.
#pragma once

#include <Eigen/Geometry>
#include <vector>

namespace ladderflow::eval {

struct PoseError {
  double position_m = 0;
  Eigen::Vector3d position_xyz_m = Eigen::Vector3d::Zero();  // estimate - truth, sensor axes
  double rotation_deg = 0;
  double yaw_deg = 0;  // about the sensor's z
};

// `symmetries` are model-frame transforms S with model(S p) = model(p); the
// estimate T is compared as T S for each, and the smallest rotation error
// wins (position breaks ties).
PoseError pose_error(const Eigen::Matrix4d& estimate, const Eigen::Matrix4d& truth,
                     const std::vector<Eigen::Matrix4d>& symmetries);

// The conventions' success test: under 5 cm and 5 deg.
inline bool is_success(const PoseError& e) { return e.position_m < 0.05 && e.rotation_deg < 5.0; }

}  // namespace ladderflow::eval
