// geometry.gravity_frame with a sensor tilted just past 45 deg in a box
// room: a wall is then nearer the sensor's z than the floor, and both have
// the same planes parallel and square to them. The drums standing on the
// floor decide it (clutter_tie_break).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "../support/test_support.hpp"
#include "ladderflow/single_node.hpp"

using namespace ladderflow;

namespace {

// A 6 x 6 m room, 3.2 m high, its floor 1.2 m below the sensor, with four
// drums on the floor, every 5 cm; in the sensor frame `R * world`.
PointCloud tilted_box_room(const Eigen::Matrix3d& R) {
  std::vector<Eigen::Vector3d> world;
  for (double a = -3; a <= 3; a += 0.05)
    for (double b = -3; b <= 3; b += 0.05) world.emplace_back(a, b, -1.2);
  for (double a = -3; a <= 3; a += 0.05)
    for (double z = -1.2; z <= 2.0; z += 0.05) {
      world.emplace_back(a, -3, z), world.emplace_back(a, 3, z);
      world.emplace_back(-3, a, z), world.emplace_back(3, a, z);
    }
  for (const Eigen::Vector2d c : {Eigen::Vector2d(1.5, 1.0), Eigen::Vector2d(-1.5, 1.2), Eigen::Vector2d(1.0, -1.8), Eigen::Vector2d(-1.2, -1.0)})
    for (double t = 0; t < 2 * M_PI; t += 0.1)
      for (double z = -1.15; z <= -0.3; z += 0.05) world.emplace_back(c.x() + 0.3 * std::cos(t), c.y() + 0.3 * std::sin(t), z);
  PointCloud cloud;
  for (const auto& p : world) cloud.points.push_back((R * p).cast<float>());
  return cloud;
}

double gravity_error_deg(const std::map<std::string, Value>& out, const Eigen::Vector3d& truth) {
  const auto json = nlohmann::json::parse(out.at("json").get<std::string>());
  const Eigen::Vector3d g(json["direction_sensor"][0], json["direction_sensor"][1], json["direction_sensor"][2]);
  return std::acos(std::clamp(g.normalized().dot(truth.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

}  // namespace

TEST(GravityFrame, WhatStandsOnTheFloorTellsItFromAWallAt47Degrees) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(47 * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const PointCloud cloud = tilted_box_room(R);
  const Eigen::Vector3d truth = R * -Eigen::Vector3d::UnitZ();
  Params plain;
  const double without = gravity_error_deg(run_single_node(test::registry(), "geometry.gravity_frame", plain, {{"in", Value::of(cloud)}}), truth);
  EXPECT_NEAR(without, 90.0, 1.0);  // the wall, 43 deg from the sensor's z, wins on the prior alone
  Params tie_break;
  tie_break.set("clutter_tie_break", true);
  const double with = gravity_error_deg(run_single_node(test::registry(), "geometry.gravity_frame", tie_break, {{"in", Value::of(cloud)}}), truth);
  EXPECT_LT(with, 1.0);  // the floor (its refit takes in the drums' lowest points)
}

TEST(GravityFrame, TheTieBreakLeavesAClearFloorAlone) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(20 * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Params tie_break;
  tie_break.set("clutter_tie_break", true);
  EXPECT_LT(gravity_error_deg(run_single_node(test::registry(), "geometry.gravity_frame", tie_break, {{"in", Value::of(tilted_box_room(R))}}),
                              R * -Eigen::Vector3d::UnitZ()),
            0.5);
}
