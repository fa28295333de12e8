// Angles from YAML (degrees) to rotations.
#pragma once

#include <Eigen/Geometry>
#include <cmath>
#include <vector>

namespace ladderflow {

inline double deg_to_rad(double degrees) { return degrees * M_PI / 180.0; }
inline double rad_to_deg(double radians) { return radians * 180.0 / M_PI; }

// Roll, pitch, yaw in degrees (about x, then y, then z; R = Rz Ry Rx).
inline Eigen::Matrix3d rotation_from_rpy_deg(const std::vector<double>& rpy_deg) {
  return (Eigen::AngleAxisd(deg_to_rad(rpy_deg[2]), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(deg_to_rad(rpy_deg[1]), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(deg_to_rad(rpy_deg[0]), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace ladderflow
