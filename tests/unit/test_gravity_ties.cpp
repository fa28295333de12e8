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

// Tracking: the last scan's level frame and floor, the sensor swayed 3 deg
// since, are followed to this scan's floor; with no floor to follow, or a
// prior turned farther than a sensor turns between scans, the scan's planes
// are searched from scratch, and a wall near the prior's floor is not taken.
TEST(GravityFrame, TheLastScansFloorIsFollowed) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(20 * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Vector3d truth = R * -Eigen::Vector3d::UnitZ();
  const PointCloud scan = tilted_box_room(R);
  const auto last_at = [&](double sway_deg) {
    const Eigen::Matrix3d swayed = Eigen::AngleAxisd(sway_deg * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix() * R;
    return run_single_node(test::registry(), "geometry.gravity_frame", Params(), {{"in", Value::of(tilted_box_room(swayed))}});
  };
  const auto with_prior = [&](const Value& level, const Value& floor_z) {
    return run_single_node(test::registry(), "geometry.gravity_frame", Params(),
                           {{"in", Value::of(scan)}, {"prior_level", level}, {"prior_floor_z", floor_z}});
  };
  const auto source = [](const std::map<std::string, Value>& out) {
    return nlohmann::json::parse(out.at("json").get<std::string>())["source"].get<std::string>();
  };
  const auto last = last_at(3.0);
  const auto followed = with_prior(last.at("level_from_sensor"), last.at("floor_z_m"));
  EXPECT_EQ(source(followed), "floor, followed from the last scan");
  EXPECT_LT(gravity_error_deg(followed, truth), 0.05);
  EXPECT_NEAR(followed.at("floor_z_m").get<double>(), -1.2, 0.005);

  const auto no_floor = with_prior(last.at("level_from_sensor"), Value::of(std::nan("")));
  EXPECT_EQ(source(no_floor), "floor");
  EXPECT_LT(gravity_error_deg(no_floor, truth), 0.05);
  const auto far = last_at(40.0);
  const auto searched = with_prior(far.at("level_from_sensor"), far.at("floor_z_m"));
  EXPECT_EQ(source(searched), "floor");
  EXPECT_LT(gravity_error_deg(searched, truth), 0.05);
}
