#include <gtest/gtest.h>

#include "../support/test_support.hpp"
#include "ladderflow/single_node.hpp"

using namespace ladderflow;

namespace {
std::map<std::string, Value> run(const std::string& type, const Params& params, std::map<std::string, Value> inputs = {}) {
  return run_single_node(test::registry(), type, params, std::move(inputs));
}
}  // namespace

TEST(BoxFromPose, FallbackWithoutPoseAndPlacedAtPose) {
  Params params;
  const auto fallback = run("geometry.box_from_pose", params).at("box").get<OrientedBox>();
  EXPECT_TRUE(fallback.center.isApprox(Eigen::Vector3d(1.25, 0, 0)));
  EXPECT_TRUE(fallback.size.isApprox(Eigen::Vector3d(2.5, 5, 5)));
  Pose pose;
  pose.matrix.topLeftCorner<3, 3>() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.matrix.topRightCorner<3, 1>() = Eigen::Vector3d(2, 0, -1.2);
  const auto box = run("geometry.box_from_pose", params, {{"pose", Value::of(pose)}}).at("box").get<OrientedBox>();
  EXPECT_TRUE(box.center.isApprox(Eigen::Vector3d(2, 0, 1.3)));  // 2.5 m up the ladder from its foot
  EXPECT_TRUE(box.size.isApprox(Eigen::Vector3d(0.9, 0.9, 5.0)));
  EXPECT_TRUE(box.rotation.isIdentity());  // square to the sensor, as the paper
}

TEST(TransformCloud, MovesPointsAndNormalsAndReportsTheTransform) {
  PointCloud cloud;
  cloud.points = {{1, 0, 0}};
  cloud.normals = {{1, 0, 0}};
  Params params;
  params.set("rpy_deg", std::vector<double>{0, 0, 90});
  params.set("translation_m", std::vector<double>{0, 0, 1});
  const auto out = run("geometry.transform_cloud", params, {{"in", Value::of(cloud)}});
  const auto& moved = out.at("out").get<PointCloud>();
  EXPECT_TRUE(moved.points[0].isApprox(Eigen::Vector3f(0, 1, 1), 1e-6f));
  EXPECT_TRUE(moved.normals[0].isApprox(Eigen::Vector3f(0, 1, 0), 1e-6f));
  const Eigen::Matrix4d T = out.at("transform").get<Pose>().matrix;
  EXPECT_TRUE((T * Eigen::Vector4d(1, 0, 0, 1)).isApprox(Eigen::Vector4d(0, 1, 1, 1), 1e-12));
}

TEST(ComposePoses, MultipliesInOrderAndInverts) {
  Pose a, b;
  a.matrix(0, 3) = 1;
  b.matrix.topLeftCorner<3, 3>() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  b.matrix(1, 3) = 2;
  Params params;
  auto pose = run("geometry.compose_poses", params, {{"a", Value::of(a)}, {"b", Value::of(b)}}).at("pose").get<Pose>();
  EXPECT_TRUE(pose.matrix.isApprox(a.matrix * b.matrix));
  params.set("invert_b", true);
  pose = run("geometry.compose_poses", params, {{"a", Value::of(b)}, {"b", Value::of(b)}}).at("pose").get<Pose>();
  EXPECT_TRUE(pose.matrix.isApprox(Eigen::Matrix4d::Identity(), 1e-12));
}

// After pass 2 (the default) an unconfirmed pose gives way to the runner-up,
// once; a confirmed one, or none left to try, ends the passes.
TEST(NextHypothesis, TriesTheRunnerUpOnceWhenThePoseIsNotConfirmed) {
  Pose pose, runner_up;
  pose.matrix(0, 3) = 1;
  runner_up.matrix(0, 3) = 2;
  Params params;
  const auto at = [&](int pass, bool confirmed, bool has_runner_up) {
    return run_single_node(test::registry(), "geometry.next_hypothesis", params,
                           {{"confirmed", Value::of(confirmed)},
                            {"pose", Value::of(pose)},
                            {"runner_up", Value::of(runner_up)},
                            {"has_runner_up", Value::of(has_runner_up)}},
                           pass);
  };
  const auto next_x = [](const std::map<std::string, Value>& out) { return out.at("next").get<Pose>().matrix(0, 3); };
  auto out = at(1, false, true);  // the rough pass: refined next
  EXPECT_EQ(next_x(out), 1.0);
  EXPECT_FALSE(out.at("done").get<bool>());
  out = at(2, false, true);  // the best is not confirmed: the runner-up
  EXPECT_EQ(next_x(out), 2.0);
  EXPECT_FALSE(out.at("done").get<bool>());
  EXPECT_TRUE(out.at("tried_runner_up").get<bool>());
  out = at(2, true, true);  // confirmed: done, the pose kept
  EXPECT_EQ(next_x(out), 1.0);
  EXPECT_TRUE(out.at("done").get<bool>());
  out = at(2, false, false);  // nothing else to try
  EXPECT_EQ(next_x(out), 1.0);
  EXPECT_TRUE(out.at("done").get<bool>());
  out = at(3, false, true);  // the runner-up was tried: done
  EXPECT_TRUE(out.at("done").get<bool>());
  EXPECT_FALSE(out.at("tried_runner_up").get<bool>());
  out = at(1, true, true);  // confirmed in the rough pass: refined all the same
  EXPECT_FALSE(out.at("done").get<bool>());
  // Tracking (one pass, the global search skipped): no runner-up input at all.
  for (bool confirmed : {true, false}) {
    out = run_single_node(test::registry(), "geometry.next_hypothesis", params,
                          {{"confirmed", Value::of(confirmed)}, {"pose", Value::of(pose)}}, 1);
    EXPECT_EQ(next_x(out), 1.0);
    EXPECT_FALSE(out.at("tried_runner_up").get<bool>());
  }
  out = run_single_node(test::registry(), "geometry.next_hypothesis", params,
                        {{"confirmed", Value::of(false)}, {"pose", Value::of(pose)}}, 2);
  EXPECT_TRUE(out.at("done").get<bool>());  // nothing to try after pass 2
}
