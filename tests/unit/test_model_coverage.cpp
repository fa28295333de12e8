// verification.model_coverage on posed copies of the ladder model: what it
// confirms, the holes a wall fills, the poses a rung pitch along the rails,
// and what it says of an origin the scan cannot decide.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <nlohmann/json.hpp>

#include "../support/ladder_fixtures.hpp"
#include "../support/test_support.hpp"

using namespace ladderflow;
using namespace ladderflow::test;  // run, ladder_model, visible_scan, facing_pose

TEST(ModelCoverage, AcceptsALadderAndRejectsAWall) {
  const Model model = ladder_model();
  const Eigen::Matrix4d pose = facing_pose(2.0, 0.0, 90, -1.2);
  Params params;
  auto out = run("verification.model_coverage", params,
                 {{"model", Value::cloud_with_normals(model.cloud)}, {"scene", Value::of(visible_scan(model, pose))}, {"pose", Value::of(Pose{pose})}});
  EXPECT_TRUE(out.at("found").get<bool>()) << out.at("reason").get<std::string>();
  EXPECT_GT(out.at("score").get<double>(), 0.9);
  PointCloud wall;  // a wall where the ladder's face would be confirms every model point, and fills every hole
  for (double y = -1; y <= 1; y += 0.01)
    for (double z = -1.2; z < 2.0; z += 0.01) wall.points.emplace_back(1.975, y, z);
  out = run("verification.model_coverage", params,
            {{"model", Value::cloud_with_normals(model.cloud)}, {"scene", Value::of(wall)}, {"pose", Value::of(Pose{pose})}});
  EXPECT_FALSE(out.at("found").get<bool>());
  EXPECT_NE(out.at("reason").get<std::string>().find("hole samples filled"), std::string::npos) << out.at("reason").get<std::string>();
  out = run("verification.model_coverage", params,
            {{"model", Value::cloud_with_normals(model.cloud)}, {"scene", Value::of(PointCloud{})}, {"pose", Value::of(Pose{pose})},
             {"hypothesis", Value::of(false)}});
  EXPECT_FALSE(out.at("found").get<bool>());
  EXPECT_EQ(out.at("reason").get<std::string>(), "no ladder-shaped cluster in the scan");
}

TEST(ModelCoverage, TheGridAndFlannCountTheSameConfirmedPointsAndFilledHoles) {
  const Model model = ladder_model();
  const Eigen::Matrix4d truth = facing_pose(3.0, 0.4, 75, -1.2);
  // A noisy scan of the ladder, a patch of wall through its lower holes and scattered clutter.
  PointCloud scene = visible_scan(model, truth);
  std::mt19937 random(7);
  std::normal_distribution<float> noise(0.f, 0.01f);
  for (auto& p : scene.points) p += Eigen::Vector3f(noise(random), noise(random), noise(random));
  for (double y = 0.2; y <= 0.6; y += 0.01)
    for (double z = -1.2; z < -0.4; z += 0.01) scene.points.emplace_back(3.0 + 0.01 * std::sin(10 * y), y, z);
  std::uniform_real_distribution<float> around(-1.5f, 1.5f);
  for (int k = 0; k < 3000; ++k) scene.points.emplace_back(3.0f + around(random), 0.4f + around(random), 0.3f + around(random));
  Params grid, flann;
  flann.set("search", std::string("flann"));
  for (const double along : {0.0, 0.02, 0.06, 0.3}) {
    for (const double across : {0.0, 0.04}) {
      Eigen::Matrix4d pose = truth;
      pose.topRightCorner<3, 1>() += along * truth.block<3, 1>(0, 2) + across * truth.block<3, 1>(0, 0);
      const std::map<std::string, Value> inputs{
          {"model", Value::cloud_with_normals(model.cloud)}, {"scene", Value::of(scene)}, {"pose", Value::of(Pose{pose})}};
      const auto a = run("verification.model_coverage", grid, inputs), b = run("verification.model_coverage", flann, inputs);
      EXPECT_EQ(a.at("reason").get<std::string>(), b.at("reason").get<std::string>()) << "along " << along << " across " << across;
      EXPECT_EQ(a.at("score").get<double>(), b.at("score").get<double>());
      EXPECT_EQ(a.at("found").get<bool>(), b.at("found").get<bool>());
      EXPECT_EQ(a.at("origin").get<std::string>(), b.at("origin").get<std::string>());
    }
  }
  Params wrong;
  wrong.set("search", std::string("kdtree"));
  try {
    run("verification.model_coverage", wrong,
        {{"model", Value::cloud_with_normals(model.cloud)}, {"scene", Value::of(scene)}, {"pose", Value::of(Pose{truth})}});
    ADD_FAILURE() << "an unknown search must be refused";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("search must be grid or flann, not 'kdtree'"), std::string::npos) << e.what();
  }
}

TEST(ModelCoverage, DoesNotJudgeHolesTheLadderHidesEdgeOn) {
  const Model model = ladder_model();
  // Edge on: the sensor looks along the rungs, the near rail hides the rest.
  const Eigen::Matrix4d edge_on = facing_pose(3.0, 0.0, 0, -1.2);
  PointCloud rail_side = visible_scan(model, edge_on);
  for (double z = -1.2; z < 1.8; z += 0.02)  // and clutter right behind it, where the holes are
    for (double x = 3.05; x < 3.4; x += 0.02) rail_side.points.emplace_back(x, 0.0, z);
  Params params;
  const auto out = run("verification.model_coverage", params,
                       {{"model", Value::cloud_with_normals(model.cloud)}, {"scene", Value::of(rail_side)}, {"pose", Value::of(Pose{edge_on})}});
  const std::string reason = out.at("reason").get<std::string>();
  EXPECT_NE(reason.find("holes not judged"), std::string::npos) << reason;
  // Face on, the same kind of clutter in the holes is judged and refused.
  const Eigen::Matrix4d face_on = facing_pose(3.0, 0.0, 90, -1.2);
  PointCloud filled = visible_scan(model, face_on);
  for (double z = -1.2; z < 1.8; z += 0.01)
    for (double y = -0.2; y < 0.2; y += 0.01) filled.points.emplace_back(3.0, y, z);
  const auto refused = run("verification.model_coverage", params,
                           {{"model", Value::cloud_with_normals(model.cloud)}, {"scene", Value::of(filled)}, {"pose", Value::of(Pose{face_on})}});
  EXPECT_FALSE(refused.at("found").get<bool>());
  EXPECT_NE(refused.at("reason").get<std::string>().find("0 hidden by the model"), std::string::npos) << refused.at("reason").get<std::string>();
}

// One rung pitch up the rails, every rung lines up again: the rails' ends
// in view must refuse the shifted pose.
TEST(ModelCoverage, RefusesAPoseOneRungPitchAlongTheRails) {
  const Model model = ladder_model();
  const Eigen::Matrix4d pose = facing_pose(2.5, 0.0, 90, -1.2);
  PointCloud scan = visible_scan(model, pose);
  Params params;
  const auto right = run("verification.model_coverage", params,
                         {{"model", Value::cloud_with_normals(model.cloud)}, {"scene", Value::of(scan)}, {"pose", Value::of(Pose{pose})},
                          {"view", Value::of(scan)}});
  EXPECT_TRUE(right.at("found").get<bool>()) << right.at("reason").get<std::string>();
  EXPECT_EQ(nlohmann::json::parse(right.at("origin").get<std::string>())["along_rails"], "decided");
  for (double shift : {0.3, -0.3, 0.6}) {
    Eigen::Matrix4d wrong = pose;
    wrong(2, 3) += shift;
    const auto out = run("verification.model_coverage", params,
                         {{"model", Value::cloud_with_normals(model.cloud)}, {"scene", Value::of(scan)}, {"pose", Value::of(Pose{wrong})},
                          {"view", Value::of(scan)}});
    EXPECT_FALSE(out.at("found").get<bool>()) << "shift " << shift << ": " << out.at("reason").get<std::string>();
  }
}

// With max_origin_steps, a pose whole pitches off along the rails is moved
// to where the rails' ends in view put it, and found there.
TEST(ModelCoverage, MovesAPoseWholePitchesOffAlongTheRailsToWhereItsEndsAre) {
  const Model model = ladder_model();
  const Eigen::Matrix4d pose = facing_pose(2.5, 0.0, 90, -1.2);
  PointCloud scan = visible_scan(model, pose);
  Params params;
  params.set("max_origin_steps", std::int64_t{12});
  for (int steps : {1, -1, 2, 3}) {
    SCOPED_TRACE(testing::Message() << steps << " pitches up");
    Eigen::Matrix4d wrong = pose;
    wrong(2, 3) += 0.3 * steps;
    const auto out = run("verification.model_coverage", params,
                         {{"model", Value::cloud_with_normals(model.cloud)}, {"scene", Value::of(scan)}, {"pose", Value::of(Pose{wrong})},
                          {"view", Value::of(scan)}});
    const std::string reason = out.at("reason").get<std::string>();
    EXPECT_TRUE(out.at("found").get<bool>()) << reason;
    const Eigen::Matrix4d judged = out.at("pose").get<Pose>().matrix;
    EXPECT_LT((judged.topRightCorner<3, 1>() - pose.topRightCorner<3, 1>()).norm(), 0.01) << reason;
    EXPECT_TRUE((judged.topLeftCorner<3, 3>().isApprox(pose.topLeftCorner<3, 3>())));
    const auto origin = nlohmann::json::parse(out.at("origin").get<std::string>());
    EXPECT_EQ(origin["along_rails"], "decided") << origin.dump();
    EXPECT_EQ(origin["moved_steps"].get<int>(), -steps) << origin.dump();
    EXPECT_EQ(reason.rfind("moved " + std::to_string(std::abs(steps)) + " rung pitch", 0), 0u) << reason;
  }
  // Allowed fewer steps than it is off, it is refused where it stops.
  params.set("max_origin_steps", std::int64_t{1});
  Eigen::Matrix4d far_off = pose;
  far_off(2, 3) += 0.9;
  const auto out = run("verification.model_coverage", params,
                       {{"model", Value::cloud_with_normals(model.cloud)}, {"scene", Value::of(scan)}, {"pose", Value::of(Pose{far_off})},
                        {"view", Value::of(scan)}});
  EXPECT_FALSE(out.at("found").get<bool>()) << out.at("reason").get<std::string>();
  EXPECT_EQ(nlohmann::json::parse(out.at("origin").get<std::string>())["moved_steps"].get<int>(), -1);
  EXPECT_NEAR(out.at("pose").get<Pose>().matrix(2, 3), far_off(2, 3) - 0.3, 1e-3);  // the model's own pitch
}

// Only the middle of a tall ladder in view: found, the origin ambiguous by the pitch.
TEST(ModelCoverage, SaysTheOriginIsAmbiguousWhenNeitherEndIsInView) {
  const Model model = ladder_model();
  const Eigen::Matrix4d pose = facing_pose(1.5, 0.0, 90, -1.2);
  PointCloud scan;
  for (const auto& p : visible_scan(model, pose).points)
    if (p.z() > -0.6 && p.z() < 0.9) scan.points.push_back(p);  // the rails' ends out of the field of view
  const auto out = test::verify_on_floor(model, scan, pose, -1.2);
  EXPECT_TRUE(out.at("found").get<bool>()) << out.at("reason").get<std::string>();
  const auto origin = nlohmann::json::parse(out.at("origin").get<std::string>());
  EXPECT_EQ(origin["along_rails"], "ambiguous") << origin.dump();
  EXPECT_NEAR(origin["step_m"].get<double>(), 0.3, 0.01);
  EXPECT_EQ(origin["origin_from"], "floor");
}

// The same view, and no floor known: the pose two pitches too high stays
// where the fit put it, unless the scan's lowest returns say how low the
// floor is at most; its foot goes the highest whole pitch under them, and
// the origin is still called ambiguous.
TEST(ModelCoverage, PutsAnAmbiguousFootUnderTheScansLowestReturns) {
  const Model model = ladder_model();
  const Eigen::Matrix4d pose = facing_pose(1.5, 0.0, 90, -1.2);
  PointCloud scan;
  for (const auto& p : visible_scan(model, pose).points)
    if (p.z() > -0.6 && p.z() < 0.9) scan.points.push_back(p);
  Eigen::Matrix4d high = pose;
  high(2, 3) += 0.6;
  Params params;
  params.set("max_origin_steps", std::int64_t{12});
  std::map<std::string, Value> inputs{{"model", Value::cloud_with_normals(model.cloud)}, {"scene", Value::of(scan)},
                                      {"pose", Value::of(Pose{high})}, {"view", Value::of(scan)}};
  auto out = run("verification.model_coverage", params, inputs);
  ASSERT_TRUE(out.at("found").get<bool>()) << out.at("reason").get<std::string>();
  EXPECT_NEAR(out.at("pose").get<Pose>().matrix(2, 3), high(2, 3), 1e-9);
  EXPECT_EQ(nlohmann::json::parse(out.at("origin").get<std::string>())["origin_from"], "fit");
  for (const double lowest : {-1.25, -1.2, -1.12}) {  // under the floor by noise, on it, or a little above it
    SCOPED_TRACE(testing::Message() << "lowest returns at " << lowest);
    inputs["lowest_z"] = Value::of(lowest);
    out = run("verification.model_coverage", params, inputs);
    const std::string reason = out.at("reason").get<std::string>();
    ASSERT_TRUE(out.at("found").get<bool>()) << reason;
    EXPECT_NEAR(out.at("pose").get<Pose>().matrix(2, 3), -1.2, 1e-3) << reason;
    const auto origin = nlohmann::json::parse(out.at("origin").get<std::string>());
    EXPECT_EQ(origin["along_rails"], "ambiguous") << origin.dump();
    EXPECT_EQ(origin["origin_from"], "lowest returns") << origin.dump();
    EXPECT_EQ(origin["moved_steps"].get<int>(), -2) << origin.dump();
  }
  inputs["lowest_z"] = Value::of(-0.85);  // returns this low: the foot may be a pitch above the floor
  out = run("verification.model_coverage", params, inputs);
  EXPECT_NEAR(out.at("pose").get<Pose>().matrix(2, 3), -0.9, 1e-3) << out.at("reason").get<std::string>();
  params.set("max_origin_steps", std::int64_t{0});  // off
  inputs["lowest_z"] = Value::of(-1.2);
  out = run("verification.model_coverage", params, inputs);
  EXPECT_NEAR(out.at("pose").get<Pose>().matrix(2, 3), high(2, 3), 1e-9);
}
