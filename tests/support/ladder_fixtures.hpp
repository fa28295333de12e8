// Inputs whose answers are known, shared by the ladder nodes' tests: the
// bundled ladder model, posed, and what a sensor at the origin sees of it.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <string>

#include "ladderflow/single_node.hpp"
#include "test_support.hpp"

namespace ladderflow::test {

inline std::map<std::string, Value> run(const std::string& type, const Params& params, std::map<std::string, Value> inputs) {
  return run_single_node(registry(), type, params, std::move(inputs));
}

// data/models/ladder.stl sampled to `points` points with normals.
inline Model ladder_model(std::int64_t points = 6000) {
  Params params;
  params.set("path", source_dir() + "/data/models/ladder.stl");
  params.set("points", points);
  return run("io.read_model", params, {}).at("model").get<Model>();
}

// The posed model's points that face the sensor, with their normals when
// `with_normals`, whose height is within [z0, z1]: a clean "scan" (a
// narrow field of view when the band is short).
inline PointCloud visible_scan(const Model& model, const Eigen::Matrix4d& T, double z0 = -1e9, double z1 = 1e9,
                               bool with_normals = false) {
  PointCloud scan;
  for (std::size_t i = 0; i < model.cloud.size(); ++i) {
    const Eigen::Vector3d p = (T * model.cloud.points[i].cast<double>().homogeneous()).head<3>();
    const Eigen::Vector3d n = T.topLeftCorner<3, 3>() * model.cloud.normals[i].cast<double>();
    if (n.dot(-p) <= 0 || p.z() < z0 || p.z() > z1) continue;
    scan.points.push_back(p.cast<float>());
    if (with_normals) scan.normals.push_back(n.cast<float>());
  }
  return scan;
}

// Upright at (x, y) on the floor at `floor_z`, turned `yaw_deg` about z.
// A ladder's front (rails 0.5 m apart, a rung every 0.3 m) in the plane
// x = `x`, facing the sensor at the origin, from z0 to z1, every 1 cm.
inline std::size_t add_ladder_front(PointCloud& cloud, double x, double z0, double z1) {
  const std::size_t before = cloud.size();
  for (double z = z0; z < z1; z += 0.01)
    for (double side : {-0.2375, 0.2375})
      for (double dy = -0.0125; dy <= 0.0125; dy += 0.01) cloud.points.emplace_back(x, side + dy, z);
  for (double z = -0.9; z < z1; z += 0.3)
    if (z > z0)
      for (double y = -0.225; y <= 0.225; y += 0.01) cloud.points.emplace_back(x, y, z);
  return cloud.size() - before;
}

inline Eigen::Matrix4d facing_pose(double x, double y, double yaw_deg, double floor_z) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  T.topRightCorner<3, 1>() = Eigen::Vector3d(x, y, floor_z);
  return T;
}

// registration.ladder_axis found a face standing on the floor at
// `floor_z`, centred across (y 0), its origin at x in (x_low, x_high).
inline void expect_face_between(const std::map<std::string, Value>& out, double x_low, double x_high, double floor_z = -1.2) {
  ASSERT_TRUE(out.at("found").get<bool>());
  const Eigen::Matrix4d pose = out.at("pose").get<Pose>().matrix;
  EXPECT_NEAR(pose(2, 3), floor_z, 1e-9);
  EXPECT_NEAR(pose(1, 3), 0.0, 0.03);
  EXPECT_GT(pose(0, 3), x_low);
  EXPECT_LT(pose(0, 3), x_high);
}

// verification.model_coverage, default parameters, on `scan` as both the
// scene and the view, with the floor at `floor_z`.
inline std::map<std::string, Value> verify_on_floor(const Model& model, const PointCloud& scan, const Eigen::Matrix4d& pose,
                                                    double floor_z) {
  return run("verification.model_coverage", Params{},
             {{"model", Value::cloud_with_normals(model.cloud)}, {"scene", Value::of(scan)}, {"pose", Value::of(Pose{pose})},
              {"view", Value::of(scan)}, {"floor_z", Value::of(floor_z)}});
}

}  // namespace ladderflow::test
