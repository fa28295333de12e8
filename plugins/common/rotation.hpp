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

// A ladder's axes (x along the rungs, y out of its face, z up its rails)
// turned about the face's normal `y` until x is level (square to the
// frame's z), x keeping its side: a standing ladder leans back, never
// sideways. Nothing when the face lies near flat or the turn would put the
// rails down.
inline bool level_rungs(const Eigen::Vector3d& x, const Eigen::Vector3d& y, Eigen::Matrix3d& axes) {
  Eigen::Vector3d level = y.cross(Eigen::Vector3d::UnitZ());
  if (level.norm() <= 0.1) return false;
  level.normalize();
  if (level.dot(x) < 0) level = -level;
  const Eigen::Vector3d up = level.cross(y);
  if (up.z() <= 0) return false;
  axes << level, y, up;
  return true;
}

}  // namespace ladderflow
