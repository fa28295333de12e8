// What a floor is, and where the field of view ends: a horizontal plane
// with returns under it is not the floor (geometry.gravity_frame,
// filters.remove_planes), a known floor rules out the ladder a pitch
// further down (verification.model_coverage), a cluster cut short by the
// field of view is kept (filters.remove_small_patches), nothing beyond
// the last line of the scan is expected (SensorView), the floor's noise
// lies along the beams (remove_planes along_beams), and what ICP and the
// hypotheses need when no floor is known or the view is slanted
// (icp_cloud rung_phase_search, ladder_axis level_rungs).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "../../plugins/common/sensor_view.hpp"
#include "../support/ladder_fixtures.hpp"
#include "../support/test_support.hpp"

using namespace ladderflow;
using test::run;

namespace {

// The band of a tower's wall that a 45 deg lidar sees from near its axis,
// 1.15 m above a floor it cannot see (radius 2 m: about 0.7 m under the
// sensor to 0.7 m over it), every 4 cm. Tilted 6 deg, so that its edges
// are no level rings.
void add_tower_band(PointCloud& cloud) {
  for (double a = 0; a < 2 * M_PI; a += 0.02) {
    const double tilt = 0.2 * std::cos(a);
    for (double z = -0.7; z <= 0.7; z += 0.04) cloud.points.emplace_back(2.0 * std::cos(a), 2.0 * std::sin(a), z + tilt);
  }
}

// A level square `side` wide at height z, every 2 cm: a box top, or a floor.
void add_level_square(PointCloud& cloud, double cx, double cy, double side, double z) {
  for (double x = -side / 2; x <= side / 2; x += 0.02)
    for (double y = -side / 2; y <= side / 2; y += 0.02) cloud.points.emplace_back(cx + x, cy + y, z);
}

// A floor 1.2 m under a sensor, out to `max_r`, `step` apart, with range
// noise of `sigma` along the beams.
PointCloud floor_under_sensor(double max_r, double step, double sigma, unsigned seed) {
  PointCloud cloud;
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma);
  for (double r = 0.3; r < max_r; r += step)
    for (double a = 0; a < 2 * M_PI; a += step / r) {
      const Eigen::Vector3d on_floor(r * std::cos(a), r * std::sin(a), -1.2);
      cloud.points.push_back((on_floor * (1 + noise(rng) / on_floor.norm())).cast<float>());
    }
  return cloud;
}

}  // namespace

TEST(GravityFrame, ALevelPlaneWithReturnsUnderItIsNotTheFloor) {
  PointCloud tower;
  add_tower_band(tower);
  add_level_square(tower, 0.8, 0.4, 1.2, -0.45);  // box tops 0.7 m above the unseen floor
  add_level_square(tower, -0.7, -0.6, 1.0, -0.45);
  Params params;
  const auto out = run("geometry.gravity_frame", params, {{"in", Value::of(tower)}});
  EXPECT_TRUE(std::isnan(out.at("floor_z_m").get<double>())) << out.at("floor_z_m").get<double>() << " " << out.at("json").get<std::string>();
  const auto json = nlohmann::json::parse(out.at("json").get<std::string>());
  EXPECT_FALSE(json.contains("sensor_above_floor_m")) << json.dump();

  // The same with the floor in view: the floor, not the tops.
  add_level_square(tower, 0.0, 0.0, 3.0, -1.15);
  const auto with_floor = run("geometry.gravity_frame", params, {{"in", Value::of(tower)}});
  EXPECT_NEAR(with_floor.at("floor_z_m").get<double>(), -1.15, 0.02) << with_floor.at("json").get<std::string>();
}

// A given sensor height (a TF tree) puts the floor under a tower's box tops
// when the scan shows no floor; a floor in view is still the one taken.
// Nonsense is an error naming the parameter.
TEST(GravityFrame, AGivenSensorHeightIsTheFloorWhenNoneIsSeen) {
  PointCloud tower;
  add_tower_band(tower);
  add_level_square(tower, 0.8, 0.4, 1.2, -0.45);  // box tops 0.7 m above the unseen floor
  Params params;
  params.set("sensor_height", std::string("1.2"));
  const auto out = run("geometry.gravity_frame", params, {{"in", Value::of(tower)}});
  EXPECT_DOUBLE_EQ(out.at("floor_z_m").get<double>(), -1.2);
  EXPECT_EQ(nlohmann::json::parse(out.at("json").get<std::string>())["floor_from"], "sensor_height");
  add_level_square(tower, 0.0, 0.0, 3.0, -1.15);
  const auto seen = run("geometry.gravity_frame", params, {{"in", Value::of(tower)}});
  EXPECT_NEAR(seen.at("floor_z_m").get<double>(), -1.15, 0.02);
  EXPECT_FALSE(nlohmann::json::parse(seen.at("json").get<std::string>()).contains("floor_from"));
  for (const char* bad : {"-1", "0", "tall", "1.2m", ""}) {
    params.set("sensor_height", std::string(bad));
    try {
      run("geometry.gravity_frame", params, {{"in", Value::of(tower)}});
      ADD_FAILURE() << "'" << bad << "' was taken";
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find("sensor_height must be auto or a height above the floor"), std::string::npos)
          << e.what();
    }
  }
}

// The floor is no higher than the scan's lowest returns: the tenth lowest,
// so that a stray return or two under the floor does not count.
TEST(GravityFrame, SaysHowLowTheScansReturnsReach) {
  PointCloud tower;
  add_tower_band(tower);
  add_level_square(tower, 0.8, 0.4, 1.2, -0.45);
  float lowest = std::numeric_limits<float>::infinity();
  for (const auto& p : tower.points) lowest = std::min(lowest, p.z());
  for (int k = 0; k < 9; ++k) tower.points.emplace_back(1.0f, 0.1f * k, lowest - 0.5f);  // strays, far under the rest
  Params params;
  params.set("gravity", std::string("[0, 0, -1]"));
  auto out = run("geometry.gravity_frame", params, {{"in", Value::of(tower)}});
  EXPECT_NEAR(out.at("lowest_z_m").get<double>(), lowest, 1e-6);
  tower.points.emplace_back(2.0f, 0.0f, lowest - 0.4f);  // a tenth: they count now
  out = run("geometry.gravity_frame", params, {{"in", Value::of(tower)}});
  EXPECT_NEAR(out.at("lowest_z_m").get<double>(), lowest - 0.4, 1e-6);
  out = run("geometry.gravity_frame", params, {{"in", Value::of(PointCloud{})}});
  EXPECT_TRUE(std::isnan(out.at("lowest_z_m").get<double>()));
}

TEST(RemovePlanes, TheLowestLevelPlaneWithPointsUnderItIsNoFloor) {
  PointCloud cloud;
  add_level_square(cloud, 1.5, 0.0, 1.6, -0.4);  // 2.6 m^2: large
  Params params;
  params.set("min_area_m2", 1.5);
  params.set("cell_m", 0.03);
  EXPECT_NEAR(run("filters.remove_planes", params, {{"in", Value::of(cloud)}}).at("floor_z_m").get<double>(), -0.4, 0.01);
  for (double y = -1.5; y <= 1.5; y += 0.03)  // a wall beside it, down to where the floor would be
    for (double z = -1.2; z <= -0.5; z += 0.03) cloud.points.emplace_back(3.0, y, z);
  EXPECT_TRUE(std::isnan(run("filters.remove_planes", params, {{"in", Value::of(cloud)}}).at("floor_z_m").get<double>()));
}

TEST(SelectScalar, SkipNanGivesANaNPreferredUpToTheFallback) {
  Params params;
  params.set("skip_nan", true);
  const auto chosen = run("geometry.select_scalar", params, {{"fallback", Value::of(-1.5)}, {"preferred", Value::of(std::nan(""))}});
  EXPECT_EQ(chosen.at("value").get<double>(), -1.5);
  EXPECT_FALSE(chosen.at("used_preferred").get<bool>());
  EXPECT_EQ(run("geometry.select_scalar", params, {{"fallback", Value::of(-1.5)}, {"preferred", Value::of(-0.9)}}).at("value").get<double>(), -0.9);
  EXPECT_TRUE(std::isnan(run("geometry.select_scalar", params, {{"preferred", Value::of(std::nan(""))}}).at("value").get<double>()));
}

// A noisy floor under the rails' feet fills the samples below them, which
// made the pose a pitch lower (its feet under the floor, hidden) fit
// better. Standing on a known floor, that pose is not judged.
TEST(ModelCoverage, AKnownFloorRulesOutTheShiftDown) {
  const Model model = test::ladder_model();
  const Eigen::Matrix4d pose = test::facing_pose(1.5, 0.0, 90, -1.2);
  PointCloud scan = test::visible_scan(model, pose);
  std::mt19937 rng(5);
  std::normal_distribution<float> noise(0.f, 0.04f);
  for (double x = 1.0; x <= 2.0; x += 0.02)
    for (double y = -0.6; y <= 0.6; y += 0.02) scan.points.emplace_back(x, y, -1.2f + noise(rng));
  const auto out = test::verify_on_floor(model, scan, pose, -1.2);
  EXPECT_TRUE(out.at("found").get<bool>()) << out.at("reason").get<std::string>();
  const auto origin = nlohmann::json::parse(out.at("origin").get<std::string>());
  EXPECT_EQ(origin["fit_down"], "under the floor") << origin.dump();
  EXPECT_EQ(origin["along_rails"], "decided") << origin.dump();
  EXPECT_NE(origin["decided_by"].get<std::string>().find("the floor"), std::string::npos) << origin.dump();
}

// Two upright 0.6 m bands, one reaching the top of the sensor's view and
// one in its middle: only the first is cut short by the field of view.
TEST(RemoveSmallPatches, KeepsAShortClusterTheFieldOfViewCuts) {
  PointCloud view, in;
  for (double a = -M_PI; a < M_PI; a += 0.01)  // a 45 deg view of a 3 m room
    for (double e = -22.5; e <= 22.5; e += 0.7)
      view.points.emplace_back(3 * std::cos(a), 3 * std::sin(a), 3 * std::tan(e * M_PI / 180));
  const double top = 1.0 * std::tan(22.5 * M_PI / 180);  // 0.41 m up at 1 m
  for (double y = -0.25; y <= 0.25; y += 0.02)
    for (double z = top - 0.6; z <= top + 0.001; z += 0.02) in.points.emplace_back(1.0, y, z), in.points.emplace_back(-1.0, y, z - top + 0.3);
  view.points.insert(view.points.end(), in.points.begin(), in.points.end());
  Params params;
  params.set("min_extent_m", 0.8);
  params.set("min_points", 20);
  EXPECT_EQ(run("filters.remove_small_patches", params, {{"in", Value::of(in)}, {"view", Value::of(view)}}).at("out").get<PointCloud>().size(), 0u);
  params.set("cut_min_extent_m", 0.4);
  const auto kept = run("filters.remove_small_patches", params, {{"in", Value::of(in)}, {"view", Value::of(view)}}).at("out").get<PointCloud>();
  ASSERT_EQ(kept.size(), in.size() / 2);
  for (const auto& p : kept.points) EXPECT_GT(p.x(), 0.f);
}

TEST(SensorView, NothingBeyondTheLastLineOfTheFieldOfViewIsExpected) {
  PointCloud scan;
  for (double a = -M_PI; a < M_PI; a += 0.004)
    for (double e = -22.5; e <= 22.5; e += 0.35) scan.points.emplace_back(2 * std::cos(a), 2 * std::sin(a), 2 * std::tan(e * M_PI / 180));
  const SensorView view(scan.points, Eigen::Vector3f::Zero(), M_PI);
  const float top = 2 * std::tan(22.5f * static_cast<float>(M_PI) / 180);
  // 2 cm under the last line at 2 m: inside the view.
  EXPECT_EQ(view.sight(Eigen::Vector3f(2, 0, top - 0.02f), 0.03, 0.25), SensorView::Sight::Expected);
  // 2 cm over it: a beam passes within 3 cm, but none went there.
  EXPECT_EQ(view.sight(Eigen::Vector3f(2, 0, top + 0.02f), 0.03, 0.25), SensorView::Sight::Unsampled);
}

// A 64-ring lidar with a 90 deg field of view: its rings 1.43 deg apart,
// 8.7 cm on a wall 3.5 m ahead. Midway between two rings no beam passed
// within 3 cm, though one passed within the window of whole cells around
// the point's own; 0.7 cm from a ring one did.
TEST(SensorView, BetweenASparseLidarsRingsTheExactWindowExpectsNothing) {
  PointCloud wall;
  for (int ring = 0; ring < 64; ++ring) {
    const double e = (-45 + ring * 90.0 / 63) * M_PI / 180;
    for (double a = -0.6; a <= 0.6; a += 0.003)
      wall.points.emplace_back(3.5f, static_cast<float>(3.5 * std::tan(a)), static_cast<float>(3.5 / std::cos(a) * std::tan(e)));
  }
  const SensorView view(wall.points, Eigen::Vector3f(1, 0, 0), 0.7);
  const float inf = std::numeric_limits<float>::infinity();
  const Eigen::Vector3f midway(3.5f, 0, 0);  // 0.71 deg (4.4 cm) from the rings either side
  EXPECT_EQ(view.sight(midway, 0.03, 0.25, inf, true), SensorView::Sight::Unsampled);
  EXPECT_EQ(view.sight(midway, 0.03, 0.25, inf, false), SensorView::Sight::Expected);
  const Eigen::Vector3f near_ring(3.5f, 0, static_cast<float>(3.5 * std::tan(0.6 * M_PI / 180)));  // 0.11 deg (0.7 cm) under one
  EXPECT_EQ(view.sight(near_ring, 0.03, 0.25, inf, true), SensorView::Sight::Expected);
  EXPECT_EQ(view.sight(near_ring, 0.03, 0.25, inf, false), SensorView::Sight::Expected);
  // Behind the wall on a ring's line: hidden, either way.
  const Eigen::Vector3f behind(4.5f, 0, static_cast<float>(4.5 * std::tan(45.0 / 63 * M_PI / 180)));
  EXPECT_EQ(view.sight(behind, 0.03, 0.25, inf, true), SensorView::Sight::Hidden);
  EXPECT_EQ(view.sight(behind, 0.03, 0.25, inf, false), SensorView::Sight::Hidden);
}

// A view of cones keeps the returns of each: a wall 2 m ahead behind a
// point hides it where a cone takes the wall in, and nothing hides it
// where no cone does (no return is kept there).
TEST(SensorView, ConesKeepTheReturnsOfEachAndNoOther) {
  PointCloud wall;
  for (double y = -3; y <= 3; y += 0.01)
    for (double z = -1; z <= 1; z += 0.01) wall.points.emplace_back(2.0f, static_cast<float>(y), static_cast<float>(z));
  const std::vector<SensorView::Cone> cones{{Eigen::Vector3f(2, 1.2f, 0), 0.1}, {Eigen::Vector3f(2, -1.2f, 0), 0.1}};
  const SensorView view(wall.points, cones);
  EXPECT_EQ(view.sight(Eigen::Vector3f(3, 1.8f, 0), 0.03, 0.05), SensorView::Sight::Hidden);
  EXPECT_EQ(view.sight(Eigen::Vector3f(3, -1.8f, 0), 0.03, 0.05), SensorView::Sight::Hidden);
  EXPECT_EQ(view.sight(Eigen::Vector3f(3, 0, 0), 0.03, 0.05), SensorView::Sight::Expected);
  const SensorView whole(wall.points, std::vector<SensorView::Cone>{{Eigen::Vector3f(2, 1.2f, 0), 0.1}, {Eigen::Vector3f(0, 0, 0), 0.1}});
  EXPECT_EQ(whole.sight(Eigen::Vector3f(3, 0, 0), 0.03, 0.05), SensorView::Sight::Hidden);
}

// Range noise lies along the beams: under a sensor 1.2 m up the floor is
// seen face on and its returns spread 3 sigma off the plane, far off they
// graze it and spread little, and one plane distance fits neither. Left
// near a ladder's foot, they made its cluster a floor patch.
TEST(RemovePlanes, AlongTheBeamsRemovesTheFloorUnderTheSensor) {
  const PointCloud cloud = floor_under_sensor(6.0, 0.03, 0.03, 3);
  const auto left_near = [&](bool along_beams) {
    Params params;
    params.set("noise_adaptive", true);
    params.set("along_beams", along_beams);
    params.set("seed", std::int64_t{4});
    std::size_t near = 0;
    for (const auto& p : run("filters.remove_planes", params, {{"in", Value::of(cloud)}}).at("out").get<PointCloud>().points)
      near += std::hypot(p.x(), p.y()) < 1.0;
    return near;
  };
  std::size_t under = 0;
  for (const auto& p : cloud.points) under += std::hypot(p.x(), p.y()) < 1.0;
  EXPECT_GT(left_near(false), under / 20) << "of " << under;  // one distance leaves the near floor's spread
  EXPECT_LT(left_near(true), under / 200) << "of " << under;
}

// Returns at the origin (how some drivers write "no return") pass the
// face-on test of every plane (0 <= 0): they go with the floor, as before
// the test learnt to skip its square root.
TEST(RemovePlanes, AlongTheBeamsTakesReturnsAtTheOriginWithThePlane) {
  PointCloud cloud = floor_under_sensor(5.0, 0.04, 0.02, 5);
  for (int k = 0; k < 5; ++k) cloud.points.emplace_back(0.f, 0.f, 0.f);
  Params params;
  params.set("noise_adaptive", true);
  params.set("along_beams", true);
  const auto out = run("filters.remove_planes", params, {{"in", Value::of(cloud)}});
  ASSERT_EQ(out.at("planes").get<std::int64_t>(), 1);
  for (const auto& p : out.at("out").get<PointCloud>().points) EXPECT_NE(p, Eigen::Vector3f::Zero());
}

// A band of a tall ladder in view, no floor known, the start 12 cm up its
// rails: the rails fit at every height, so ICP alone keeps the rungs 12 cm
// off (its correspondences are shorter than the gap); the rung phase
// search slides it into place first.
TEST(IcpCloud, WithNoFloorTheRungPhaseSearchPutsTheRungsInPlace) {
  const Model model = test::ladder_model(20000);
  const Eigen::Matrix4d truth = test::facing_pose(1.0, 0.0, 90, -1.2);
  const PointCloud band = test::visible_scan(model, truth, -0.4, 0.5, true);
  ASSERT_GT(band.size(), 200u);
  Eigen::Matrix4d start = truth;
  start(2, 3) += 0.12;
  const auto height_error = [&](bool search) {
    Params params;
    params.set("rung_phase_search", search);
    const auto out = run("registration.icp_cloud", params,
                         {{"model", Value::of(model.cloud)}, {"scene", Value::of(band)}, {"initial", Value::of(Pose{start})}});
    return std::abs(out.at("pose").get<Pose>().matrix(2, 3) - truth(2, 3));
  };
  EXPECT_GT(height_error(false), 0.05);
  EXPECT_LT(height_error(true), 0.01);
}

// The same band seen as a sparse lidar sees it, in rows 4.5 cm apart: the
// search judged on the rungs alone puts them in place too, and a way of
// judging it other than the model's or the rungs' is an error.
TEST(IcpCloud, TheRungPhaseSearchCanJudgeOnTheRungsAlone) {
  const Model model = test::ladder_model(20000);
  const Eigen::Matrix4d truth = test::facing_pose(1.0, 0.0, 90, -1.2);
  const PointCloud band = test::visible_scan(model, truth, -0.4, 0.5, true);
  PointCloud rows;
  for (std::size_t i = 0; i < band.size(); ++i) {
    const double ring = (band.points[i].z() + 1.2) / 0.045;
    if (std::abs(ring - std::round(ring)) > 0.1) continue;
    rows.points.push_back(band.points[i]);
    rows.normals.push_back(band.normals[i]);
  }
  ASSERT_GT(rows.size(), 50u);
  Eigen::Matrix4d start = truth;
  start(2, 3) += 0.12;
  const auto height_error = [&](const std::string& from) {
    Params params;
    params.set("rung_phase_search", true);
    params.set("rung_phase_from", from);
    const auto out = run("registration.icp_cloud", params,
                         {{"model", Value::of(model.cloud)}, {"scene", Value::of(rows)}, {"initial", Value::of(Pose{start})}});
    return std::abs(out.at("pose").get<Pose>().matrix(2, 3) - truth(2, 3));
  };
  EXPECT_LT(height_error("rungs"), 0.01);
  try {
    height_error("rails");
    ADD_FAILURE() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("rung_phase_from must be model or rungs, not 'rails'"), std::string::npos) << e.what();
  }
}

// A sensor rolled 40 deg cuts a slanted 1.3 m band out of a fixed ladder: its
// long axis is several degrees off the rails. With level_rungs the
// hypothesis keeps the band's face but turns in it until the rungs are
// level, as on every standing ladder.
TEST(LadderAxis, LevelRungsTurnsASlantedBandUpright) {
  const Model model = test::ladder_model();
  const Eigen::Matrix4d truth = test::facing_pose(0.8, 0.0, 90, -1.2);
  PointCloud band;
  for (const auto& p : test::visible_scan(model, truth).points) {
    const double slant = p.z() - std::tan(40 * M_PI / 180) * p.y();  // the field of view's edges, tilted 40 deg
    if (slant > -1.0 && slant < 0.3) band.points.push_back(p);
  }
  ASSERT_GT(band.size(), 200u);
  std::map<std::string, Value> inputs{{"candidates", Value::of(band)}, {"model", Value::of(model)}, {"floor_z", Value::of(-1.2)}};
  const auto rails_off_deg = [&](bool level) {
    Params params;
    params.set("tolerance_m", 0.08);
    params.set("min_face_height_m", 0.35);
    params.set("level_rungs", level);
    const auto out = run("registration.ladder_axis", params, inputs);
    EXPECT_TRUE(out.at("found").get<bool>());
    return std::acos(std::clamp(out.at("pose").get<Pose>().matrix(2, 2), -1.0, 1.0)) * 180 / M_PI;
  };
  EXPECT_GT(rails_off_deg(false), 5.0);
  EXPECT_LT(rails_off_deg(true), 1.0);
}

// Refined on points that show it rolled 3 deg (a noisy partial view lets
// ICP roll a ladder so), the result is turned level in its face with
// level_rungs, about the points it matched: a standing ladder does not
// lean sideways.
TEST(IcpCloud, LevelRungsTurnsARolledResultLevel) {
  const Model model = test::ladder_model(20000);
  Eigen::Matrix4d rolled = test::facing_pose(1.2, 0.0, 90, -1.2);
  rolled.topLeftCorner<3, 3>() = Eigen::AngleAxisd(3 * M_PI / 180, rolled.block<3, 1>(0, 1)).toRotationMatrix() * rolled.topLeftCorner<3, 3>();
  const PointCloud scan = test::visible_scan(model, rolled, -1.3, 0.6, true);
  const auto rungs_off_deg = [&](bool level) {
    Params params;
    params.set("level_rungs", level);
    const auto out = run("registration.icp_cloud", params,
                         {{"model", Value::of(model.cloud)}, {"scene", Value::of(scan)}, {"initial", Value::of(Pose{rolled})}});
    const Eigen::Matrix4d pose = out.at("pose").get<Pose>().matrix;
    const double face = pose.block<3, 1>(0, 1).dot(rolled.block<3, 1>(0, 1));
    EXPECT_NEAR(face, 1.0, 1e-6);  // the face stays
    return std::abs(std::asin(pose(2, 0))) * 180 / M_PI;
  };
  EXPECT_NEAR(rungs_off_deg(false), 3.0, 0.3);
  EXPECT_LT(rungs_off_deg(true), 0.01);
}

// A ladder whose points show it turned 6 deg from the wall 20 cm behind it
// (a noisy short view leaves the yaw loose): with wall_yaw the result
// turns about the vertical until its face is parallel to the wall; with
// no wall in the scan nothing moves.
TEST(IcpCloud, WallYawTurnsTheFaceParallelToTheWallBehindIt) {
  const Model model = test::ladder_model(20000);
  const Eigen::Matrix4d upright = test::facing_pose(1.2, 0.0, 90, -1.2);
  Eigen::Matrix4d turned = upright;
  turned.topLeftCorner<3, 3>() = Eigen::AngleAxisd(6 * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix() * upright.topLeftCorner<3, 3>();
  PointCloud scan = test::visible_scan(model, turned, -1.2, 0.6, true);
  const std::size_t ladder_points = scan.size();
  const Eigen::Vector3d wall_normal = upright.block<3, 1>(0, 1);  // the face's, toward the sensor
  for (double a = -0.6; a <= 0.6; a += 0.02)
    for (double z = -1.2; z <= 0.6; z += 0.02) {
      const Eigen::Vector3d p = upright.topRightCorner<3, 1>() - 0.22 * wall_normal + a * upright.block<3, 1>(0, 0) + Eigen::Vector3d(0, 0, z + 1.2);
      scan.points.push_back(p.cast<float>());
      scan.normals.push_back(wall_normal.cast<float>());
    }
  const auto off_the_wall_deg = [&](const PointCloud& cloud, bool wall_yaw) {
    Params params;
    params.set("wall_yaw", wall_yaw);
    const auto out = run("registration.icp_cloud", params,
                         {{"model", Value::of(model.cloud)}, {"scene", Value::of(cloud)}, {"initial", Value::of(Pose{turned})}});
    const double c = out.at("pose").get<Pose>().matrix.block<3, 1>(0, 1).dot(wall_normal);
    return std::acos(std::clamp(c, -1.0, 1.0)) * 180 / M_PI;
  };
  EXPECT_NEAR(off_the_wall_deg(scan, false), 6.0, 0.5);
  EXPECT_LT(off_the_wall_deg(scan, true), 0.5);
  PointCloud no_wall = scan;
  no_wall.points.resize(ladder_points);
  no_wall.normals.resize(ladder_points);
  EXPECT_NEAR(off_the_wall_deg(no_wall, true), 6.0, 0.5);
}

// A fixed ladder whose points show it leaning 1.5 deg off the vertical
// (ICP leaves a close view's lean loose by about that), a wall 22 cm
// behind it: with upright_by_a_wall_deg 2 the rails are turned upright;
// without the option, without the wall, or leaning more than the option
// allows, the lean stays.
TEST(IcpCloud, UprightByAWallTakesASmallLeanAsNone) {
  const Model model = test::ladder_model(20000);
  const Eigen::Matrix4d upright = test::facing_pose(1.2, 0.0, 90, -1.2);
  const Eigen::Vector3d wall_normal = upright.block<3, 1>(0, 1);
  const auto leaning = [&](double deg) {
    Eigen::Matrix4d pose = upright;
    pose.topLeftCorner<3, 3>() = Eigen::AngleAxisd(deg * M_PI / 180, upright.block<3, 1>(0, 0)).toRotationMatrix() * upright.topLeftCorner<3, 3>();
    return pose;
  };
  const auto scan_of = [&](const Eigen::Matrix4d& pose, bool with_wall) {
    PointCloud scan = test::visible_scan(model, pose, -1.2, 0.6, true);
    if (!with_wall) return scan;
    for (double a = -0.6; a <= 0.6; a += 0.02)
      for (double z = -1.2; z <= 0.6; z += 0.02) {
        const Eigen::Vector3d p = upright.topRightCorner<3, 1>() - 0.22 * wall_normal + a * upright.block<3, 1>(0, 0) + Eigen::Vector3d(0, 0, z + 1.2);
        scan.points.push_back(p.cast<float>());
        scan.normals.push_back(wall_normal.cast<float>());
      }
    return scan;
  };
  const auto lean_deg = [&](double lean, bool with_wall, double upright_by_a_wall_deg) {
    const Eigen::Matrix4d start = leaning(lean);
    Params params;
    params.set("wall_yaw", true);
    params.set("upright_by_a_wall_deg", upright_by_a_wall_deg);
    const auto out = run("registration.icp_cloud", params,
                         {{"model", Value::of(model.cloud)}, {"scene", Value::of(scan_of(start, with_wall))}, {"initial", Value::of(Pose{start})}});
    return std::acos(std::clamp(out.at("pose").get<Pose>().matrix(2, 2), -1.0, 1.0)) * 180 / M_PI;
  };
  EXPECT_LT(lean_deg(1.5, true, 2), 0.01);
  EXPECT_NEAR(lean_deg(1.5, true, 0), 1.5, 0.3);
  EXPECT_NEAR(lean_deg(1.5, false, 2), 1.5, 0.3);
  EXPECT_NEAR(lean_deg(3.0, true, 2), 3.0, 0.3);
}
