// The nodes of graphs/ladder.yaml and the FPFH baseline on inputs whose
// answers are known (verification.model_coverage: test_model_coverage.cpp).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <nlohmann/json.hpp>

#include "../support/ladder_fixtures.hpp"
#include "../support/test_support.hpp"
#include "ladderflow/single_node.hpp"

using namespace ladderflow;

namespace {

using test::run;
using test::facing_pose;
using test::ladder_model;
using test::visible_scan;

}  // namespace

TEST(LadderAxis, StandsTheHypothesisOnTheFloorFacingTheSensor) {
  const Model model = ladder_model();
  const Eigen::Matrix4d truth = facing_pose(2.5, 0.3, 80, -1.2);
  Params params;
  const auto out = run("registration.ladder_axis", params,
                       {{"candidates", Value::of(visible_scan(model, truth))}, {"model", Value::of(model)}, {"floor_z", Value::of(-1.2)}});
  ASSERT_TRUE(out.at("found").get<bool>());
  const Eigen::Matrix4d pose = out.at("pose").get<Pose>().matrix;
  EXPECT_NEAR(pose(2, 3), -1.2, 1e-9);                                          // on the floor
  EXPECT_LT((pose.topRightCorner<3, 1>() - truth.topRightCorner<3, 1>()).norm(), 0.05);
  const Eigen::Vector3d y_axis = pose.block<3, 1>(0, 1), to_sensor = -pose.topRightCorner<3, 1>().normalized();
  EXPECT_GT(y_axis.dot(to_sensor), 0.5);  // y toward the sensor (a rough hypothesis: ICP refines it)
  EXPECT_GT(y_axis.dot(truth.block<3, 1>(0, 1)), std::cos(15 * M_PI / 180));
  EXPECT_GT(pose(2, 2), 0.999);                                                 // upright
}

TEST(LadderAxis, RejectsClustersOfTheWrongWidth) {
  const Model model = ladder_model();
  PointCloud pole;  // a 3 m post, 10 cm wide: tall and flat, but no ladder
  for (double z = -1.2; z < 1.8; z += 0.01)
    for (double y = -0.05; y <= 0.05; y += 0.01) pole.points.emplace_back(2.0, y, z);
  Params params;
  const auto out = run("registration.ladder_axis", params, {{"candidates", Value::of(pole)}, {"model", Value::of(model)}});
  EXPECT_FALSE(out.at("found").get<bool>());
}

// Only the model's rails, as a slanted view shows them when the rungs are
// too thin against the rails to join them into one cluster.
PointCloud rails_only(const Model& model, const Eigen::Matrix4d& T, double rail_inner_x) {
  PointCloud scan = visible_scan(model, T), rails;
  const Eigen::Matrix4d to_model = T.inverse();
  for (const auto& p : scan.points)
    if (std::abs((to_model * p.cast<double>().homogeneous()).x()) > rail_inner_x) rails.points.push_back(p);
  return rails;
}

TEST(LadderAxis, PairsTwoRailsIntoALadder) {
  const Model model = ladder_model();
  Eigen::Matrix4d truth = facing_pose(3.0, -0.5, 130, -1.2);  // 40 deg from face on
  truth.topLeftCorner<3, 3>() = truth.topLeftCorner<3, 3>() * Eigen::AngleAxisd(-0.2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const PointCloud rails = rails_only(model, truth, 0.2);
  Params params;
  params.set("tolerance_m", 0.08);
  const auto out = run("registration.ladder_axis", params,
                       {{"candidates", Value::of(rails)}, {"model", Value::of(model)}, {"floor_z", Value::of(-1.2)}});
  ASSERT_TRUE(out.at("found").get<bool>());
  const Eigen::Matrix4d pose = out.at("pose").get<Pose>().matrix;
  EXPECT_LT((pose.topRightCorner<3, 1>() - truth.topRightCorner<3, 1>()).norm(), 0.05);
  EXPECT_GT((pose.block<3, 1>(0, 2).dot(truth.block<3, 1>(0, 2))), std::cos(2 * M_PI / 180));  // leaning like the truth
  // Modulo the half turn, the rungs' direction matches.
  EXPECT_GT(std::abs(pose.block<3, 1>(0, 0).dot(truth.block<3, 1>(0, 0))), std::cos(5 * M_PI / 180));
}

TEST(LadderAxis, StandsALadderWhoseFootIsHiddenOnTheFloor) {
  const Model model = ladder_model();
  const Eigen::Matrix4d truth = facing_pose(2.5, 0.3, 90, -1.2);
  PointCloud upper;  // a box hides the lowest 1.2 m
  for (const auto& p : visible_scan(model, truth).points)
    if (p.z() > 0.0) upper.points.push_back(p);
  Params params;
  const auto out = run("registration.ladder_axis", params,
                       {{"candidates", Value::of(upper)}, {"model", Value::of(model)}, {"floor_z", Value::of(-1.2)}});
  ASSERT_TRUE(out.at("found").get<bool>());
  EXPECT_LT((out.at("pose").get<Pose>().matrix.topRightCorner<3, 1>() - truth.topRightCorner<3, 1>()).norm(), 0.05);
  // Lifted 1 m, the same points reach higher than the ladder could: no hypothesis.
  PointCloud lifted = upper;
  for (auto& p : lifted.points) p.z() += 1.0f;
  EXPECT_FALSE(run("registration.ladder_axis", params,
                   {{"candidates", Value::of(lifted)}, {"model", Value::of(model)}, {"floor_z", Value::of(-1.2)}})
                   .at("found")
                   .get<bool>());
}

// Two ladders: the whole one is the best, the one half hidden (its lower
// half behind a box) the runner-up; alone, a ladder has no runner-up.
TEST(LadderAxis, GivesTheBestHypothesisElsewhereAsTheRunnerUp) {
  const Model model = ladder_model();
  const Eigen::Matrix4d whole = facing_pose(2.5, 0.3, 90, -1.2), half = facing_pose(3.0, -1.5, 70, -1.2);
  PointCloud scan = visible_scan(model, whole);
  Params params;
  const auto alone = run("registration.ladder_axis", params,
                         {{"candidates", Value::of(scan)}, {"model", Value::of(model)}, {"floor_z", Value::of(-1.2)}});
  ASSERT_TRUE(alone.at("found").get<bool>());
  EXPECT_FALSE(alone.at("has_runner_up").get<bool>());
  EXPECT_EQ(alone.at("runner_up_score").get<double>(), 0.0);
  for (const auto& p : visible_scan(model, half).points)
    if (p.z() > 0.0) scan.points.push_back(p);
  const auto out = run("registration.ladder_axis", params,
                       {{"candidates", Value::of(scan)}, {"model", Value::of(model)}, {"floor_z", Value::of(-1.2)}});
  ASSERT_TRUE(out.at("has_runner_up").get<bool>());
  EXPECT_LT((out.at("pose").get<Pose>().matrix.topRightCorner<3, 1>() - whole.topRightCorner<3, 1>()).norm(), 0.05);
  EXPECT_LT((out.at("runner_up").get<Pose>().matrix.topRightCorner<3, 1>() - half.topRightCorner<3, 1>()).norm(), 0.05);
  EXPECT_GT(out.at("score").get<double>(), out.at("runner_up_score").get<double>());
  EXPECT_GT(out.at("runner_up_score").get<double>(), 0.0);
}

TEST(LadderAxis, ALoneRailIsAHypothesisOnlyWhenAskedFor) {
  const Model model = ladder_model();
  // Edge on, leaning: the sensor looks along the rungs and sees the near rail.
  Eigen::Matrix4d truth = facing_pose(3.0, 0.0, 0, -1.2);
  truth.topLeftCorner<3, 3>() = truth.topLeftCorner<3, 3>() * Eigen::AngleAxisd(-0.25, Eigen::Vector3d::UnitX()).toRotationMatrix();
  truth.topRightCorner<3, 1>() = Eigen::Vector3d(3.0 + 0.24, 0.0, -1.2);
  PointCloud near_rail;
  const Eigen::Matrix4d to_model = truth.inverse();
  for (const auto& p : visible_scan(model, truth).points)
    if ((to_model * p.cast<double>().homogeneous()).x() < -0.2) near_rail.points.push_back(p);
  ASSERT_GT(near_rail.size(), 50u);
  std::map<std::string, Value> inputs{{"candidates", Value::of(near_rail)}, {"model", Value::of(model)}, {"floor_z", Value::of(-1.2)}};
  Params params;
  EXPECT_FALSE(run("registration.ladder_axis", params, inputs).at("found").get<bool>());
  params.set("single_rails", true);
  const auto out = run("registration.ladder_axis", params, inputs);
  ASSERT_TRUE(out.at("found").get<bool>());
  const Eigen::Matrix4d pose = out.at("pose").get<Pose>().matrix;
  EXPECT_LT((pose.topRightCorner<3, 1>() - truth.topRightCorner<3, 1>()).norm(), 0.06);
  EXPECT_GT(std::abs(pose.block<3, 1>(0, 1).dot(truth.block<3, 1>(0, 1))), std::cos(5 * M_PI / 180));  // the lean says which way it faces
}

TEST(IcpCloud, RefinesAnOffsetStartAndSnapsToTheFloor) {
  const Model model = ladder_model(8000);
  const Eigen::Matrix4d truth = facing_pose(2.0, -0.2, 100, -1.1);
  Params normals_params;
  const PointCloud scene = run("features.normals", normals_params, {{"in", Value::of(visible_scan(model, truth))}}).at("out").get<PointCloud>();
  Eigen::Matrix4d start = truth;
  start.topLeftCorner<3, 3>() = Eigen::AngleAxisd(3 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix() * start.topLeftCorner<3, 3>();
  start(0, 3) += 0.04;
  start(1, 3) -= 0.03;
  Params params;
  const auto out = run("registration.icp_cloud", params,
                       {{"model", Value::cloud_with_normals(model.cloud)}, {"scene", Value::cloud_with_normals(scene)},
                        {"initial", Value::of(Pose{start})}, {"floor_z", Value::of(-1.1)}});
  const Eigen::Matrix4d pose = out.at("pose").get<Pose>().matrix;
  EXPECT_LT((pose.topRightCorner<3, 1>() - truth.topRightCorner<3, 1>()).norm(), 0.005);
  const Eigen::AngleAxisd relative(Eigen::Matrix3d(truth.topLeftCorner<3, 3>().transpose() * pose.topLeftCorner<3, 3>()));
  EXPECT_LT(relative.angle() * 180 / M_PI, 0.3);
  EXPECT_NEAR(pose(2, 3), -1.1, 1e-9);
  // The scan is the model's own points: the fit's residual is far under the last distance (2 cm).
  const double rms = out.at("rms_m").get<double>();
  EXPECT_TRUE(std::isfinite(rms));
  EXPECT_LT(rms, 0.005);
}

TEST(IcpCloud, AStepWithTooFewPairsStopsWithoutPclWritingToStderr) {
  const Model model = ladder_model(8000);
  const Eigen::Matrix4d truth = facing_pose(2.0, -0.2, 100, -1.1);
  Eigen::Matrix4d far = truth;
  far(1, 3) += 2.0;  // the scan two metres beside where the start puts the model
  Params normals_params;
  const PointCloud scene = run("features.normals", normals_params, {{"in", Value::of(visible_scan(model, far))}}).at("out").get<PointCloud>();
  Params params;
  params.set("distances_m", std::vector<double>{0.02});
  testing::internal::CaptureStderr();
  const auto out = run("registration.icp_cloud", params,
                       {{"model", Value::cloud_with_normals(model.cloud)}, {"scene", Value::cloud_with_normals(scene)},
                        {"initial", Value::of(Pose{truth})}});
  const std::string printed = testing::internal::GetCapturedStderr();
  EXPECT_EQ(printed, "");
  EXPECT_FALSE(out.at("converged").get<bool>());
  EXPECT_TRUE(out.at("pose").get<Pose>().matrix.isApprox(truth, 1e-9));
}

TEST(SelectPose, PrefersThePreferredWhenGiven) {
  Pose a, b;
  a.matrix(0, 3) = 1;
  b.matrix(0, 3) = 2;
  Params params;
  EXPECT_EQ(run("geometry.select_pose", params, {{"fallback", Value::of(b)}}).at("pose").get<Pose>().matrix(0, 3), 2);
  EXPECT_EQ(run("geometry.select_pose", params, {{"fallback", Value::of(b)}, {"preferred", Value::of(a)}}).at("pose").get<Pose>().matrix(0, 3), 1);
}

TEST(SelectScalar, PrefersThePreferredEvenWhenItIsNaNAndFailsWithNeither) {
  Params params;
  EXPECT_EQ(run("geometry.select_scalar", params, {{"fallback", Value::of(-1.5)}}).at("value").get<double>(), -1.5);
  const auto chosen = run("geometry.select_scalar", params, {{"fallback", Value::of(-1.5)}, {"preferred", Value::of(std::nan(""))}});
  EXPECT_TRUE(std::isnan(chosen.at("value").get<double>()));  // the planes ran and found no floor: that is their answer
  EXPECT_TRUE(chosen.at("used_preferred").get<bool>());
  try {
    run("geometry.select_scalar", params, {});
    ADD_FAILURE() << "no input must fail";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("neither 'preferred' nor 'fallback' has a value"), std::string::npos) << e.what();
  }
}

TEST(LadderDescription, RungsPitchWidthAndLeanOfTheDefaultLadder) {
  const Model model = ladder_model(20000);
  Eigen::Matrix4d pose = facing_pose(2.0, 0.0, 90, -1.2);
  pose.topLeftCorner<3, 3>() = pose.topLeftCorner<3, 3>() * Eigen::AngleAxisd(10 * M_PI / 180, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Params params;
  const auto out = run("geometry.ladder_description", params, {{"model", Value::of(model)}, {"pose", Value::of(Pose{pose})}});
  const auto json = nlohmann::json::parse(out.at("json").get<std::string>());
  EXPECT_NEAR(json["rung_pitch_m"].get<double>(), 0.30, 0.005);
  EXPECT_EQ(json["rungs_m"].size(), 9u);  // 0.3 m to 2.7 m
  EXPECT_NEAR(json["clear_width_m"].get<double>(), 0.45, 0.01);
  EXPECT_NEAR(json["width_between_rail_centres_m"].get<double>(), 0.475, 0.01);
  EXPECT_NEAR(json["lean_deg"].get<double>(), 10.0, 1e-6);
  EXPECT_NEAR(json["foot_point_m"][2].get<double>(), -1.2, 1e-3);
}

TEST(FpfhRansac, AlignsAShapeToAMovedCopy) {
  // An asymmetric object: three boxes' surfaces of different sizes.
  PointCloud shape;
  auto add_box = [&](Eigen::Vector3f c, Eigen::Vector3f s) {
    for (float a = -0.5f; a <= 0.5f; a += 0.05f)
      for (float b = -0.5f; b <= 0.5f; b += 0.05f)
        for (int axis = 0; axis < 3; ++axis)
          for (float side : {-0.5f, 0.5f}) {
            Eigen::Vector3f p;
            p[axis] = side;
            p[(axis + 1) % 3] = a;
            p[(axis + 2) % 3] = b;
            shape.points.push_back(c + p.cwiseProduct(s));
          }
  };
  add_box({0, 0, 0}, {0.6f, 0.4f, 0.3f});
  add_box({0.5f, 0.3f, 0.1f}, {0.3f, 0.2f, 0.5f});
  add_box({-0.3f, 0.4f, 0.2f}, {0.2f, 0.3f, 0.2f});
  Params voxel;
  voxel.set("leaf_m", 0.04);
  shape = run("filters.voxel_grid", voxel, {{"in", Value::of(shape)}}).at("out").get<PointCloud>();
  Eigen::Matrix4d truth = Eigen::Matrix4d::Identity();
  truth.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.8, Eigen::Vector3d(0.2, 0.3, 1).normalized()).toRotationMatrix();
  truth.topRightCorner<3, 1>() = Eigen::Vector3d(2, 0.5, -0.3);
  PointCloud moved;
  for (const auto& p : shape.points) moved.points.push_back((truth * p.cast<double>().homogeneous()).head<3>().cast<float>());
  Params normals;
  normals.set("radius_m", 0.1);
  normals.set("viewpoint_m", std::vector<double>{10, 10, 10});
  const Value source = run("features.normals", normals, {{"in", Value::of(shape)}}).at("out");
  const Value target = run("features.normals", normals, {{"in", Value::of(moved)}}).at("out");
  Params params;
  params.set("feature_radius_m", 0.2);
  params.set("max_correspondence_m", 0.03);
  params.set("max_iterations", std::int64_t{1500});
  const auto out = run("registration.fpfh_ransac", params, {{"source", source}, {"target", target}});
  ASSERT_TRUE(out.at("converged").get<bool>());
  const Eigen::Matrix4d pose = out.at("pose").get<Pose>().matrix;
  EXPECT_LT((pose.topRightCorner<3, 1>() - truth.topRightCorner<3, 1>()).norm(), 0.05);
  // Same seed, same answer.
  EXPECT_EQ(run("registration.fpfh_ransac", params, {{"source", source}, {"target", target}}).at("pose").get<Pose>().matrix, pose);
}

namespace {

// A floor 1.2 m below a sensor, and two walls, seen from a sensor turned
// by `R_sensor_level` (level-frame points p appear at R p).
PointCloud tilted_room(const Eigen::Matrix3d& R_sensor_level) {
  PointCloud room;
  for (double x = -4; x <= 6; x += 0.05)
    for (double y = -4; y <= 4; y += 0.05) room.points.push_back((R_sensor_level * Eigen::Vector3d(x, y, -1.2)).cast<float>());
  for (double y = -4; y <= 4; y += 0.05)
    for (double z = -1.2; z <= 2; z += 0.05) room.points.push_back((R_sensor_level * Eigen::Vector3d(6, y, z)).cast<float>());
  for (double x = -4; x <= 6; x += 0.05)
    for (double z = -1.2; z <= 2; z += 0.05) room.points.push_back((R_sensor_level * Eigen::Vector3d(x, 4, z)).cast<float>());
  return room;
}

double angle_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

}  // namespace

TEST(GravityFrame, EstimatesGravityFromTheFloorOfATiltedSensor) {
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX())).toRotationMatrix();
  Params params;
  const auto out = run("geometry.gravity_frame", params, {{"in", Value::of(tilted_room(R))}});
  const auto json = nlohmann::json::parse(out.at("json").get<std::string>());
  EXPECT_EQ(json["source"], "floor");
  const Eigen::Vector3d g(json["direction_sensor"][0], json["direction_sensor"][1], json["direction_sensor"][2]);
  EXPECT_LT(angle_deg(g, R * -Eigen::Vector3d::UnitZ()), 0.05);
  // In the level frame the floor is flat, 1.2 m below the sensor.
  const auto& level = out.at("out").get<PointCloud>().points;  // the floor's points come first
  for (std::size_t i = 0; i < 100; ++i) EXPECT_NEAR(level[i].z(), -1.2, 1e-3);
  const Eigen::Matrix4d back = out.at("sensor_from_level").get<Pose>().matrix * out.at("level_from_sensor").get<Pose>().matrix;
  EXPECT_TRUE(back.isIdentity(1e-9));
}

TEST(GravityFrame, TakesAGivenGravityUpsideDownAndRejectsNonsense) {
  const Eigen::Matrix3d upside_down = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  Params params;
  params.set("gravity", std::string("[0, 0, 2]"));  // only the direction counts
  const auto out = run("geometry.gravity_frame", params, {{"in", Value::of(tilted_room(upside_down))}});
  const auto json = nlohmann::json::parse(out.at("json").get<std::string>());
  EXPECT_EQ(json["source"].get<std::string>().rfind("given", 0), 0u) << json.dump();
  EXPECT_NEAR(json["tilt_deg"].get<double>(), 180, 0.1);
  EXPECT_NEAR(out.at("out").get<PointCloud>().points[0].z(), -1.2, 1e-3);
  for (const std::string bad : {"up", "[0, 0]", "[0, 0, 0]", "[1, 2, 3, 4]"}) {
    params.set("gravity", bad);
    try {
      run("geometry.gravity_frame", params, {{"in", Value::of(PointCloud{})}});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("gravity must be auto or a direction"), std::string::npos) << e.what();
    }
  }
}

TEST(RemoveVeilPoints, RemovesTheSheetAlongTheBeamsAndKeepsARail) {
  PointCloud cloud;
  // A veil: points along the beams between a near edge at 2 m and a wall at 2.5 m.
  for (double z = -0.5; z <= 0.5; z += 0.02)
    for (double r = 2.05; r < 2.45; r += 0.02) cloud.points.emplace_back(r, 0.3 * r / 2.0, z);
  const std::size_t veil = cloud.size();
  // A thin upright rail far away: a line across the beams.
  for (double z = -1; z <= 1; z += 0.03) cloud.points.emplace_back(5.0, -1.0, z);
  Params params;
  const auto out = run("filters.remove_veil_points", params, {{"in", Value::of(cloud)}});
  EXPECT_GT(out.at("removed").get<std::int64_t>(), static_cast<std::int64_t>(0.9 * veil));
  const auto& surface = out.at("surface").get<Indices>().values;
  std::size_t rail_kept = 0;
  for (int i : surface) rail_kept += static_cast<std::size_t>(i) >= veil;
  EXPECT_EQ(rail_kept, cloud.size() - veil);
}

