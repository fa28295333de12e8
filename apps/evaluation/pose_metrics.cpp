#include "pose_metrics.hpp"

#include <cmath>

namespace ladderflow::eval {

namespace {
double rotation_angle_deg(const Eigen::Matrix3d& relative) {
  const double c = std::clamp(0.5 * (relative.trace() - 1.0), -1.0, 1.0);
  return std::acos(c) * 180.0 / M_PI;
}

double yaw_of(const Eigen::Matrix3d& R) {
  // Heading of the model's x axis (along the rungs) in the sensor's x-y plane.
  return std::atan2(R(1, 0), R(0, 0));
}
}  // namespace

PoseError pose_error(const Eigen::Matrix4d& estimate, const Eigen::Matrix4d& truth,
                     const std::vector<Eigen::Matrix4d>& symmetries) {
  PoseError best;
  bool first = true;
  std::vector<Eigen::Matrix4d> all = symmetries;
  if (all.empty()) all.push_back(Eigen::Matrix4d::Identity());
  for (const auto& S : all) {
    const Eigen::Matrix4d T = estimate * S;
    PoseError e;
    e.position_xyz_m = T.topRightCorner<3, 1>() - truth.topRightCorner<3, 1>();
    e.position_m = e.position_xyz_m.norm();
    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>(), Rt = truth.topLeftCorner<3, 3>();
    e.rotation_deg = rotation_angle_deg(Rt.transpose() * R);
    double yaw = (yaw_of(R) - yaw_of(Rt)) * 180.0 / M_PI;
    yaw = std::fmod(yaw + 540.0, 360.0) - 180.0;
    e.yaw_deg = std::abs(yaw);
    if (first || e.rotation_deg < best.rotation_deg - 1e-9 ||
        (std::abs(e.rotation_deg - best.rotation_deg) <= 1e-9 && e.position_m < best.position_m)) {
      best = e;
      first = false;
    }
  }
  return best;
}

}  // namespace ladderflow::eval
