// The part of a posed model a sensor at the origin could see: points whose
// outward normal, moved by the pose, faces the sensor. (No occlusion by
// other objects; self-occlusion only through the normals.)
#pragma once

#include <Eigen/Geometry>

#include "ladderflow/types.hpp"

namespace ladderflow {

struct PosedPoints {
  std::vector<Eigen::Vector3f> points;   // sensor frame
  std::vector<Eigen::Vector3f> normals;  // sensor frame
  std::vector<int> model_index;
};

inline PosedPoints visible_model_points(const PointCloud& model, const Eigen::Matrix4d& T, float min_cosine = 0.05f) {
  PosedPoints out;
  const Eigen::Matrix3f R = T.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Vector3f t = T.topRightCorner<3, 1>().cast<float>();
  for (std::size_t i = 0; i < model.size(); ++i) {
    const Eigen::Vector3f p = R * model.points[i] + t;
    const Eigen::Vector3f n = R * model.normals[i];
    if (n.dot(-p.normalized()) <= min_cosine) continue;
    out.points.push_back(p);
    out.normals.push_back(n);
    out.model_index.push_back(static_cast<int>(i));
  }
  return out;
}

}  // namespace ladderflow
