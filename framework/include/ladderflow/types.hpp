// The data that travels on ports. Plain structs over Eigen and the standard
// library only: no PCL type crosses the plugin boundary, so a plugin built
// against another PCL (or none) still talks to the core.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

namespace ladderflow {

// Points in metres. `normals` is either empty or one unit vector per point;
// a cloud with normals travels as port type `cloud_normals`.
struct PointCloud {
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3f> normals;

  std::size_t size() const { return points.size(); }
  bool has_normals() const { return !normals.empty() && normals.size() == points.size(); }
};

// Indices into a cloud.
struct Indices {
  std::vector<int> values;
};

// A rigid transform T_a_b (maps frame-b points into frame a).
struct Pose {
  Eigen::Matrix4d matrix = Eigen::Matrix4d::Identity();
};

// A box with its own frame: `rotation` columns are the box axes in the
// parent frame, `size` the full edge lengths along them.
struct OrientedBox {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d size = Eigen::Vector3d::Zero();

  bool contains(const Eigen::Vector3d& p) const {
    const Eigen::Vector3d local = rotation.transpose() * (p - center);
    return (local.array().abs() <= 0.5 * size.array()).all();
  }
};

// Key-points of the 3D Vector Pair kind (or any descriptor-carrying points):
// `points` are what registration aligns, `centroids` and `features` are kept
// so later stages can use them separately (K = G + c S keeps both).
struct KeypointSet {
  std::vector<Eigen::Vector3f> points;
  std::vector<Eigen::Vector3f> centroids;
  std::vector<Eigen::Vector3f> features;

  std::size_t size() const { return points.size(); }
};

// A rigid object model in its own frame (ladderflow's ladder frame: origin on
// the floor between the rail feet, x along the rungs, y out of the climbing
// face, z up). `symmetries` are transforms S with model(S p) == model(p);
// the identity is always the first.
struct Model {
  std::string name;
  PointCloud cloud;
  std::vector<Eigen::Matrix4d> symmetries{Eigen::Matrix4d::Identity()};
};

}  // namespace ladderflow
