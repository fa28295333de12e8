#include <gtest/gtest.h>

#include <fstream>

#include "../support/test_support.hpp"
#include "laser_scanner.hpp"
#include "ladderflow/single_node.hpp"
#include "pose_metrics.hpp"
#include "random_scenes.hpp"
#include "ray_caster.hpp"

using namespace ladderflow;
using namespace ladderflow::sim;

TEST(RayCasting, PlaneBoxAndCylinderAtKnownRanges) {
  Primitive floor;
  floor.kind = Primitive::Kind::Plane;
  EXPECT_NEAR(intersect(floor, {0, 0, 1.2}, Eigen::Vector3d(1, 0, -1).normalized()), 1.2 * std::sqrt(2.0), 1e-9);
  EXPECT_LT(intersect(floor, {0, 0, 1.2}, {0, 0, 1}), 0);  // looking up: no floor

  Primitive box;
  box.pose.translation() = Eigen::Vector3d(3, 0, 0);
  box.half_size = Eigen::Vector3d(0.5, 1, 1);
  EXPECT_NEAR(intersect(box, {0, 0, 0}, {1, 0, 0}), 2.5, 1e-9);
  EXPECT_LT(intersect(box, {0, 0, 0}, {0, 1, 0}), 0);
  box.pose.linear() = Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  // Turned 45 deg, the ray meets the face of half-width 0.5 at 3 - 0.5 sqrt(2).
  EXPECT_NEAR(intersect(box, {0, 0, 0}, {1, 0, 0}), 3 - 0.5 * std::sqrt(2.0), 1e-9);

  Primitive drum;  // vertical cylinder, radius 0.3, 1 m high, centred at (2, 0, 0.5)
  drum.kind = Primitive::Kind::Cylinder;
  drum.radius = 0.3;
  drum.half_length = 0.5;
  drum.pose.translation() = Eigen::Vector3d(2, 0, 0.5);
  EXPECT_NEAR(intersect(drum, {0, 0, 0.5}, {1, 0, 0}), 1.7, 1e-9);
  EXPECT_NEAR(intersect(drum, {2, 0, 3}, {0, 0, -1}), 2.0, 1e-9);  // its top cap
  EXPECT_LT(intersect(drum, {0, 0, 1.5}, {1, 0, 0}), 0);           // above it
}

TEST(RayCasting, NearestObjectWins) {
  Primitive near_box, far_box;
  near_box.pose.translation() = Eigen::Vector3d(2, 0, 0);
  near_box.half_size = Eigen::Vector3d(0.1, 0.1, 0.1);
  far_box.pose.translation() = Eigen::Vector3d(5, 0, 0);
  far_box.half_size = Eigen::Vector3d(0.1, 1, 1);
  RayCaster caster({{"box", {far_box}}, {"box", {near_box}}});
  int object = -1;
  EXPECT_NEAR(caster.cast({0, 0, 0}, {1, 0, 0}, 30, object), 1.9, 1e-9);
  EXPECT_EQ(object, 1);
  EXPECT_LT(caster.cast({0, 0, 0}, {1, 0, 0}, 1.0, object), 0);  // past the maximum range
}

// The truth says where the ladder is: the model moved by it must lie on the
// scan's ladder points.
TEST(Simulator, TruthPutsTheModelOnTheScannedLadder) {
  Scene scene = parse_scene(R"(name: t
seed: 4
sensor: {noise_sigma_m: 0.003, spin_step_deg: 1.0}
room: {x_m: [-2, 5], y_m: [-3, 3]}
ladders:
  - {position_m: [2.5, 0.4], yaw_deg: 70, lean_deg: 12}
)",
                            "t.yaml");
  const Scan scan = simulate_scan(scene);
  ASSERT_EQ(scan.T_sensor_model.size(), 1u);
  Params params;
  params.set("path", test::source_dir() + "/data/models/ladder.stl");
  params.set("points", std::int64_t{60000});
  const auto model = run_single_node(test::registry(), "io.read_model", params).at("model").get<Model>();
  std::vector<Eigen::Vector3d> placed;
  for (const auto& p : model.cloud.points) placed.push_back((scan.T_sensor_model[0] * p.cast<double>().homogeneous()).head<3>());
  std::vector<double> distances;
  for (std::size_t i = 0; i < scan.cloud.size(); ++i) {
    if (scan.object[i] != scan.ladder_object[0]) continue;
    double best = 1e9;
    for (const auto& q : placed) best = std::min(best, (q - scan.cloud.points[i].cast<double>()).squaredNorm());
    distances.push_back(std::sqrt(best));
    if (distances.size() >= 400) break;
  }
  ASSERT_GE(distances.size(), 400u);
  std::nth_element(distances.begin(), distances.begin() + distances.size() / 2, distances.end());
  EXPECT_LT(distances[distances.size() / 2], 0.01);
}

TEST(Simulator, SameSeedSameScanAndNothingPastMaximumRange) {
  const std::string yaml = "sensor: {spin_step_deg: 2, range_max_m: 4}\nroom: {x_m: [-8, 8], y_m: [-8, 8]}\n";
  const Scan a = simulate_scan(parse_scene(yaml, "a.yaml")), b = simulate_scan(parse_scene(yaml, "a.yaml"));
  EXPECT_EQ(a.cloud.points, b.cloud.points);
  for (const auto& p : a.cloud.points) EXPECT_LE(p.norm(), 4.0f + 0.1f);
}

TEST(Simulator, BadSceneYamlNamesFileLineAndColumn) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"ladders:\n  - {position_m: [1, 2, 3]}\n", "s.yaml:2:18: position_m must be a list of 2 numbers"},
      {"objects:\n  - {type: crate, center_m: [1, 1, 1]}\n", "s.yaml:2:12: unknown object type 'crate' (expected box, wall, drum, pipe, curved_wall)"},
      {"sensor: {height_m: -1}\n", "s.yaml:1:20: height_m must be positive"},
      {"sensor: {hieght_m: 1}\n", "s.yaml:1:10: unknown key 'hieght_m' in sensor"},
      {"ladders: [{lean_deg: 80}]\n", "s.yaml:1:22: lean_deg must be from 0 to 45"},
      {"objects: [{type: box, center_m: [1, 1, x], size_m: [1, 1, 1]}]\n", "s.yaml:1:40: center_m must be a number, not 'x'"},
      {"room: {x_m: [1, 2]\n", "s.yaml:2:1: YAML syntax error"},
  };
  for (const auto& [yaml, message] : cases) {
    try {
      parse_scene(yaml, "s.yaml");
      ADD_FAILURE() << "accepted: " << yaml;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()).rfind(message, 0), 0u) << e.what();
    }
  }
}

TEST(Simulator, RandomScenesAreSeededAndParse) {
  RandomSceneOptions options;
  options.seed = 3;
  EXPECT_EQ(random_scene_yaml(options, 5), random_scene_yaml(options, 5));
  EXPECT_NE(random_scene_yaml(options, 5), random_scene_yaml(options, 6));
  int with_ladder = 0;
  for (int i = 0; i < 40; ++i) {
    const Scene scene = parse_scene(random_scene_yaml(options, i), "r.yaml");
    with_ladder += !scene.ladders.empty();
    for (const auto& l : scene.ladders) {
      const double d = std::hypot(l.x_m, l.y_m);
      EXPECT_GE(d, 0.99);
      EXPECT_LE(d, 6.01);
      EXPECT_GE(l.lean_deg, 0);
      EXPECT_LE(l.lean_deg, 20);
    }
  }
  EXPECT_GT(with_ladder, 25);
  EXPECT_LT(with_ladder, 40);
}

TEST(PoseMetrics, HalfTurnScoresZeroAndErrorsAddUp) {
  Eigen::Matrix4d truth = Eigen::Matrix4d::Identity();
  truth.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  truth.topRightCorner<3, 1>() = Eigen::Vector3d(2, 0.3, -1.2);
  Eigen::Matrix4d half = Eigen::Matrix4d::Identity();
  half(0, 0) = half(1, 1) = -1;
  const std::vector<Eigen::Matrix4d> symmetries{Eigen::Matrix4d::Identity(), half};
  const auto turned = eval::pose_error(truth * half, truth, symmetries);
  EXPECT_NEAR(turned.position_m, 0, 1e-12);
  EXPECT_NEAR(turned.rotation_deg, 0, 1e-6);
  // Without the symmetry the same estimate is 180 deg off.
  EXPECT_NEAR(eval::pose_error(truth * half, truth, {Eigen::Matrix4d::Identity()}).rotation_deg, 180, 1e-6);
  Eigen::Matrix4d off = truth;
  off.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.7 + M_PI / 36, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  off(0, 3) += 0.03;
  off(2, 3) -= 0.04;
  const auto e = eval::pose_error(off, truth, symmetries);
  EXPECT_NEAR(e.position_m, 0.05, 1e-12);
  EXPECT_NEAR(e.position_xyz_m.x(), 0.03, 1e-12);
  EXPECT_NEAR(e.rotation_deg, 5.0, 1e-9);
  EXPECT_NEAR(e.yaw_deg, 5.0, 1e-9);
  eval::PoseError edge;
  edge.position_m = 0.0499;
  edge.rotation_deg = 4.99;
  EXPECT_TRUE(eval::is_success(edge));
  edge.rotation_deg = 5.0;  // "under 5 deg": 5 itself fails
  EXPECT_FALSE(eval::is_success(edge));
}

// What the scene fuzzer found: a list where a name or key belongs, and a
// seed no generator can take, are errors naming the file, line and column.
TEST(Simulator, SceneValuesOfTheWrongShapeNameTheFile) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"name: [a, b]\n", "scene.yaml:1:7: name must be a single value, not a list or a map"},
      {"objects:\n  - {type: {a: 1}}\n", "scene.yaml:2:12: an object's type must be a single value"},
      {"? [a, b]\n: 1\n", "scene.yaml:1:3: a key of the scene must be a single value"},
      {"seed: -3\n", "scene.yaml:1:7: seed must be a whole number from 0 to 2^64 - 1"},
      {"seed: 1e91\n", "scene.yaml:1:7: seed must be a whole number from 0 to 2^64 - 1"},
  };
  for (const auto& [text, expected] : cases) {
    try {
      sim::parse_scene(text, "scene.yaml");
      ADD_FAILURE() << text << " was accepted";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
}
