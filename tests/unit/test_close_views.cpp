// A fixed ladder seen from under a metre: the round wall of the tower it is
// bolted to (filters.remove_round_walls) and the short view of its face
// that the field of view leaves (registration.ladder_axis,
// min_face_height_m), on synthetic clouds whose answers are known.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "../support/ladder_fixtures.hpp"
#include "../support/test_support.hpp"
#include "ladderflow/single_node.hpp"

using namespace ladderflow;

namespace {

using test::add_ladder_front;
using test::expect_face_between;
using test::run;

// The inside of a vertical cylinder wall, radius `r` around (cx, cy), from
// the floor at z = -1.2 to 3 m above it, every 3 cm, with 1 cm of noise.
void add_round_wall(PointCloud& cloud, double cx, double cy, double r, std::mt19937& rng) {
  std::normal_distribution<double> noise(0.0, 0.01);
  for (double a = 0; a < 2 * M_PI; a += 0.03 / r)
    for (double z = -1.2; z < 1.8; z += 0.03) {
      const double rr = r + noise(rng);
      cloud.points.emplace_back(cx + rr * std::cos(a), cy + rr * std::sin(a), z);
    }
}

// Four flat walls of a 6 x 5 m box room, as tall as the round one.
void add_box_room(PointCloud& cloud) {
  for (double z = -1.2; z < 1.8; z += 0.03) {
    for (double x = -2.5; x <= 3.5; x += 0.03) cloud.points.emplace_back(x, -2.0, z), cloud.points.emplace_back(x, 3.0, z);
    for (double y = -2.0; y <= 3.0; y += 0.03) cloud.points.emplace_back(-2.5, y, z), cloud.points.emplace_back(3.5, y, z);
  }
}

std::size_t count_near_x(const PointCloud& cloud, double x) {
  std::size_t n = 0;
  for (const auto& p : cloud.points) n += std::abs(p.x() - x) < 0.005;
  return n;
}

using test::ladder_model;

}  // namespace

TEST(RemoveRoundWalls, TakesTheTowerWallAndLeavesTheLadderInFrontOfIt) {
  std::mt19937 rng(5);
  PointCloud cloud;
  add_round_wall(cloud, 0.6, 0.0, 2.0, rng);               // the sensor 0.6 m off the tower's axis
  const std::size_t ladder = add_ladder_front(cloud, 2.4, -1.1, 1.7);  // 0.2 m in front of the wall at x = 2.6
  const auto out = run("filters.remove_round_walls", Params(), {{"in", Value::of(cloud)}});
  EXPECT_NEAR(out.at("radius_m").get<double>(), 2.0, 0.02);
  const auto& kept = out.at("out").get<PointCloud>();
  EXPECT_EQ(count_near_x(kept, 2.4), ladder);               // every ladder point stays
  EXPECT_LT(kept.size(), ladder + 0.02 * (cloud.size() - ladder));  // and all but the wall's stray points go
}

// A point 10 km off makes the x, y grid too large for a table: the hash
// map's columns give the very same wall.
TEST(RemoveRoundWalls, TheTableAndTheHashMapFindTheSameWall) {
  std::mt19937 rng(7);
  PointCloud near;
  add_round_wall(near, 0.6, 0.0, 2.0, rng);
  add_ladder_front(near, 2.4, -1.1, 1.7);
  PointCloud far = near;
  far.points.emplace_back(1e4f, 1e4f, 0.0f);
  const auto a = run("filters.remove_round_walls", Params(), {{"in", Value::of(near)}});
  const auto b = run("filters.remove_round_walls", Params(), {{"in", Value::of(far)}});
  EXPECT_EQ(a.at("radius_m").get<double>(), b.at("radius_m").get<double>());
  EXPECT_EQ(a.at("out").get<PointCloud>().size() + 1, b.at("out").get<PointCloud>().size());
}

TEST(RemoveRoundWalls, LeavesABoxRoomAndATankSeenFromOutsideAlone) {
  PointCloud box;
  add_box_room(box);
  const auto in_box = run("filters.remove_round_walls", Params(), {{"in", Value::of(box)}});
  EXPECT_TRUE(std::isnan(in_box.at("radius_m").get<double>()));
  EXPECT_EQ(in_box.at("out").get<PointCloud>().size(), box.size());

  std::mt19937 rng(6);
  PointCloud tank;
  add_round_wall(tank, 5.0, 0.0, 1.5, rng);  // the sensor 3.5 m outside it
  const auto outside = run("filters.remove_round_walls", Params(), {{"in", Value::of(tank)}});
  EXPECT_TRUE(std::isnan(outside.at("radius_m").get<double>()));
  EXPECT_EQ(outside.at("out").get<PointCloud>().size(), tank.size());
}

TEST(RemoveRoundWalls, ARadiusRangeTheWrongWayRoundIsAnError) {
  Params params;
  params.set("min_radius_m", 5.0);
  params.set("max_radius_m", 2.0);
  try {
    run("filters.remove_round_walls", params, {{"in", Value::of(PointCloud{})}});
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("min_radius_m is above max_radius_m"), std::string::npos) << e.what();
  }
}

// 0.6 m of a fixed ladder's face, 0.7 m away, its foot 1.2 m below and out
// of view: too short for a whole ladder, taken as a face only when asked,
// and stood on the floor.
TEST(LadderAxis, AShortViewOfAFaceIsAHypothesisOnlyWhenAskedFor) {
  const Model model = ladder_model();
  PointCloud band;
  add_ladder_front(band, 0.7, -0.3, 0.3);
  std::map<std::string, Value> inputs{{"candidates", Value::of(band)}, {"model", Value::of(model)}, {"floor_z", Value::of(-1.2)}};
  Params params;
  params.set("tolerance_m", 0.08);
  EXPECT_FALSE(run("registration.ladder_axis", params, inputs).at("found").get<bool>());
  params.set("min_face_height_m", 0.35);
  const auto out = run("registration.ladder_axis", params, inputs);
  ASSERT_TRUE(out.at("found").get<bool>());
  const Eigen::Matrix4d pose = out.at("pose").get<Pose>().matrix;
  EXPECT_NEAR(pose(2, 3), -1.2, 1e-9);  // on the floor
  // The model's origin is mid-depth, behind the face seen.
  EXPECT_NEAR(pose(1, 3), 0.0, 0.03);
  EXPECT_GT(pose(0, 3), 0.7);
  EXPECT_LT(pose(0, 3), 0.8);
  EXPECT_GT(pose(2, 2), 0.999);                         // rails up
  EXPECT_GT(std::abs(pose(1, 0)), std::cos(3 * M_PI / 180));  // rungs along y
}

TEST(LadderAxis, AShortFaceSeenEdgeOnIsNoHypothesis) {
  const Model model = ladder_model();
  PointCloud band, edge_on;
  add_ladder_front(band, 0.0, -0.3, 0.3);
  for (const auto& p : band.points) edge_on.points.emplace_back(p.y() + 1.5, 0.02f * p.y(), p.z());  // the face in the plane y ~ 0
  Params params;
  params.set("tolerance_m", 0.08);
  params.set("min_face_height_m", 0.35);
  EXPECT_FALSE(run("registration.ladder_axis", params,
                   {{"candidates", Value::of(edge_on)}, {"model", Value::of(model)}, {"floor_z", Value::of(-1.2)}})
                   .at("found")
                   .get<bool>());
}

// A tilted sensor's field of view cuts a slanted band from a fixed
// ladder's face: its long axis leans across the face, and read along it the
// band is too wide for the model. Read with its rails nearest to up, it is
// the ladder's face.
TEST(LadderAxis, ASlantedBandOfAFaceIsReadWithItsRailsUp) {
  const Model model = ladder_model();
  PointCloud face, band;
  add_ladder_front(face, 0.7, -1.0, 1.0);
  for (const auto& p : face.points)  // the field of view's edges, rolled 20 deg, 0.9 m apart
    if (std::abs(p.z() - std::tan(20 * M_PI / 180) * p.y()) < 0.45) band.points.push_back(p);
  Params params;
  params.set("tolerance_m", 0.08);
  params.set("min_face_height_m", 0.35);
  params.set("level_rungs", true);
  const auto out = run("registration.ladder_axis", params,
                       {{"candidates", Value::of(band)}, {"model", Value::of(model)}, {"floor_z", Value::of(-1.2)}});
  ASSERT_TRUE(out.at("found").get<bool>());
  const Eigen::Matrix4d pose = out.at("pose").get<Pose>().matrix;
  EXPECT_NEAR(pose(2, 3), -1.2, 1e-9);
  EXPECT_NEAR(pose(1, 3), 0.0, 0.03);
  EXPECT_GT(pose(2, 2), 0.999);
  EXPECT_GT(std::abs(pose(1, 0)), std::cos(3 * M_PI / 180));
}

// A noisy lidar spreads a face along its beams: thicker than a ladder can
// be, unless the measured range noise (`noise_sigma`) says why.
TEST(LadderAxis, ANoisyFaceIsThickerByItsMeasuredNoise) {
  const Model model = ladder_model();
  PointCloud band;
  add_ladder_front(band, 0.7, -0.3, 0.3);
  std::mt19937 rng(3);
  std::normal_distribution<float> along_beam(0.f, 0.05f);
  for (auto& p : band.points) p *= 1.f + along_beam(rng) / p.norm();
  Params params;
  params.set("tolerance_m", 0.12);
  params.set("min_face_height_m", 0.35);
  std::map<std::string, Value> inputs{{"candidates", Value::of(band)}, {"model", Value::of(model)}, {"floor_z", Value::of(-1.2)}};
  EXPECT_FALSE(run("registration.ladder_axis", params, inputs).at("found").get<bool>());
  inputs["noise_sigma"] = Value::of(0.05);
  const auto out = run("registration.ladder_axis", params, inputs);
  expect_face_between(out, 0.7, 0.85);
}

namespace {

// What a narrow field of view shows: the posed model's side facing the
// sensor, with normals, between two heights.
PointCloud posed_band(const Model& model, const Eigen::Matrix4d& T, double z0, double z1) {
  return test::visible_scan(model, T, z0, z1, true);
}

Eigen::Matrix4d leaning(double lean_deg) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = (Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()) *
                             Eigen::AngleAxisd(-lean_deg * M_PI / 180, Eigen::Vector3d::UnitX()))
                                .toRotationMatrix();  // face toward the sensor at the origin
  T.topRightCorner<3, 1>() = Eigen::Vector3d(0.8, 0.0, -1.2);
  return T;
}

double lean_deg(const Eigen::Matrix4d& T) { return std::acos(std::clamp(T(2, 2), -1.0, 1.0)) * 180 / M_PI; }

}  // namespace

// 0.6 m of a ladder in view, 1 m above its foot: a lean under
// upright_short_views_deg is taken as none; a larger one is kept.
TEST(IcpCloud, AShortViewOfANearlyUprightLadderIsTakenAsUpright) {
  const Model model = ladder_model(20000);
  Params params;
  params.set("upright_short_views_deg", 5.0);
  for (double truth_lean : {2.0, 8.0}) {
    const Eigen::Matrix4d truth = leaning(truth_lean);
    const PointCloud band = posed_band(model, truth, -0.2, 0.4);
    ASSERT_GT(band.size(), 200u);
    const auto out = run("registration.icp_cloud", params,
                         {{"model", Value::of(model.cloud)}, {"scene", Value::of(band)}, {"initial", Value::of(Pose{truth})},
                          {"floor_z", Value::of(-1.2)}});
    const Eigen::Matrix4d pose = out.at("pose").get<Pose>().matrix;
    if (truth_lean < 5) {
      EXPECT_NEAR(lean_deg(pose), 0.0, 1e-6);
      // Turned about the points in view, which stay where they are.
      const Eigen::Vector3d seen = truth.topRightCorner<3, 1>() + 1.3 * truth.block<3, 1>(0, 2);
      const Eigen::Vector3d moved = pose.topRightCorner<3, 1>() + 1.3 * pose.block<3, 1>(0, 2);
      EXPECT_LT((seen - moved).norm(), 0.02);
    } else {
      EXPECT_NEAR(lean_deg(pose), truth_lean, 1.0);
    }
  }
}

// A band of a ladder in view with one rail missing from the scan: half or
// so of what is in view is confirmed. Enough for the plain share; not when
// a partial view must be confirmed more fully, nor when the share must
// clear the need by many standard errors of its own.
TEST(ModelCoverage, APartialViewMustBeConfirmedMoreFully) {
  const Model model = ladder_model();
  const Eigen::Matrix4d pose = leaning(0.0);
  PointCloud scan;
  for (const auto& p : posed_band(model, pose, -0.3, 0.3).points)
    if (p.y() > -0.2) scan.points.push_back(p);  // no left rail
  const std::map<std::string, Value> inputs{{"model", Value::cloud_with_normals(model.cloud)},
                                            {"scene", Value::of(scan)},
                                            {"pose", Value::of(Pose{pose})},
                                            {"view", Value::of(scan)},
                                            {"floor_z", Value::of(-1.2)}};
  Params plain;
  const auto out = run("verification.model_coverage", plain, inputs);
  const double coverage = out.at("score").get<double>();
  ASSERT_TRUE(out.at("found").get<bool>()) << out.at("reason").get<std::string>();
  ASSERT_GT(coverage, 0.5);
  ASSERT_LT(coverage, 0.75);

  Params partial;
  partial.set("min_coverage_partial", 0.75);
  const auto refused = run("verification.model_coverage", partial, inputs);
  EXPECT_FALSE(refused.at("found").get<bool>()) << refused.at("reason").get<std::string>();
  EXPECT_NE(refused.at("reason").get<std::string>().find("(need 75%"), std::string::npos) << refused.at("reason").get<std::string>();

  Params sure;
  sure.set("min_coverage", 0.6);
  EXPECT_TRUE(run("verification.model_coverage", sure, inputs).at("found").get<bool>());
  sure.set("coverage_sigmas", 10.0);  // 10 standard errors of a share measured on some 800 points: about 0.16
  const auto unsure = run("verification.model_coverage", sure, inputs);
  EXPECT_FALSE(unsure.at("found").get<bool>()) << unsure.at("reason").get<std::string>();
  EXPECT_NE(unsure.at("reason").get<std::string>().find("at 10 standard errors under it"), std::string::npos)
      << unsure.at("reason").get<std::string>();
}

// A panel as wide and as tall as the ladder's band, seen face on: flat,
// upright, but solid. With max_face_fill a short face must be mostly open.
TEST(LadderAxis, ASolidPanelIsNoShortFace) {
  const Model model = ladder_model();
  PointCloud panel, band;
  for (double y = -0.25; y <= 0.25; y += 0.01)
    for (double z = -0.3; z < 0.3; z += 0.01) panel.points.emplace_back(0.7, y, z);
  add_ladder_front(band, 0.7, -0.3, 0.3);
  Params params;
  params.set("tolerance_m", 0.08);
  params.set("min_face_height_m", 0.35);
  const auto found_with = [&](const PointCloud& cloud) {
    return run("registration.ladder_axis", params,
               {{"candidates", Value::of(cloud)}, {"model", Value::of(model)}, {"floor_z", Value::of(-1.2)}})
        .at("found")
        .get<bool>();
  };
  EXPECT_TRUE(found_with(panel));  // without the fill test a panel passes for a face
  params.set("max_face_fill", 0.6);
  EXPECT_FALSE(found_with(panel));
  EXPECT_TRUE(found_with(band));
}

// The hypotheses' confirmed share asks, for each posed model point, whether
// a candidate lies within reach: the grid (stopping at the first) and
// FLANN's nearest give the same scores, so the same hypothesis and pose.
TEST(LadderAxis, GridAndFlannSearchGiveTheSameHypothesis) {
  const Model model = ladder_model();
  PointCloud scan = test::visible_scan(model, test::facing_pose(3.0, 0.4, 170, -1.1));
  std::mt19937 rng(4);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int i = 0; i < 400; ++i) scan.points.emplace_back(2.5f + u(rng), 2.f * u(rng), u(rng));  // clutter
  std::map<std::string, Value> inputs{{"candidates", Value::of(scan)}, {"model", Value::of(model)}, {"floor_z", Value::of(-1.1)}};
  Params grid, flann;
  flann.set("search", std::string("flann"));
  const auto a = run("registration.ladder_axis", grid, inputs);
  const auto b = run("registration.ladder_axis", flann, inputs);
  ASSERT_TRUE(a.at("found").get<bool>());
  EXPECT_EQ(b.at("found").get<bool>(), true);
  EXPECT_EQ(a.at("pose").get<Pose>().matrix, b.at("pose").get<Pose>().matrix);
  EXPECT_NEAR(a.at("pose").get<Pose>().matrix(0, 3), 3.0, 0.1);
  Params bad;
  bad.set("search", std::string("octree"));
  try {
    run("registration.ladder_axis", bad, inputs);
    ADD_FAILURE() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("search must be grid or flann, not 'octree'"), std::string::npos) << e.what();
  }
}
