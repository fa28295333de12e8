// Graph-level tests of the shipped ladder graphs on simulated scans: the
// graphs run headless through the real plugins, and their poses are
// checked against the simulator's truth.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/test_support.hpp"
#include "laser_scanner.hpp"
#include "random_scenes.hpp"
#include "ladderflow/single_node.hpp"
#include "pose_metrics.hpp"

using namespace ladderflow;

namespace {

// Writes a simulated scan where a graph can read it; returns its path.
std::string write_scan(const PointCloud& cloud, const std::string& dir) {
  Params write;
  write.set("path", dir + "/scan.pcd");
  run_single_node(test::registry(), "io.write_cloud", write, {{"in", Value::of(cloud)}});
  return dir + "/scan.pcd";
}

struct Detection {
  bool found = false;
  eval::PoseError error;
};

Detection detect(const std::string& graph_file, const std::string& scene_file, const std::string& name) {
  const sim::Scene scene = sim::load_scene(test::source_dir() + "/scenes/" + scene_file);
  const sim::Scan scan = sim::simulate_scan(scene);
  const std::string scan_path = write_scan(scan.cloud, test::temporary_dir("graph_" + name));
  const auto graph = validate_graph(parse_graph_file(test::source_dir() + "/graphs/" + graph_file), test::registry(),
                                    {{"scene", scan_path},
                                     {"model", test::source_dir() + "/data/models/ladder.stl"},
                                     {"seed", "1"}});
  Executor executor(graph);
  const RunResult result = executor.run();
  Detection d;
  const Value found = result.output(graph, "found");
  d.found = !found.empty() && found.get<bool>();
  const Value model = result.output(graph, "model");
  d.error = eval::pose_error(result.output(graph, "pose").get<Pose>().matrix, scan.T_sensor_model.at(0),
                             model.get<Model>().symmetries);
  return d;
}

}  // namespace

// The paper's method on its pattern 1, with the graph's default reading of
// the key-point (the 6-vector (G, c S), c = 1), over five seeds: the mean
// horizontal error the paper reports (its Table 2: 0.7 cm) measures 1.6 cm
// over these five (1.6 cm over ten, docs/results.md), the direction error
// 1.4 deg (2.3 deg), the 3D error, height included, 3.6 cm. One seed in ten
// is not found: the fine pass's box, well centred, holds too little floor
// for the plane filter, and the cluster filter removes floor and ladder
// together. The bounds leave about half again as much; one seed's 3D error,
// in the level frame the graph now works in, is 10.2 cm (every run under 12).
TEST(LadderPaperGraph, FindsTheLadderOfPatternOne) {
  const sim::Scene scene = sim::load_scene(test::source_dir() + "/scenes/pattern1.yaml");
  const sim::Scan scan = sim::simulate_scan(scene);
  const std::string scan_path = write_scan(scan.cloud, test::temporary_dir("graph_paper_p1"));
  int found = 0;
  double horizontal = 0, rotation = 0, position = 0;
  const int seeds = 5;
  for (int seed = 1; seed <= seeds; ++seed) {
    const auto graph = validate_graph(parse_graph_file(test::source_dir() + "/graphs/ladder_paper.yaml"), test::registry(),
                                      {{"scene", scan_path},
                                       {"model", test::source_dir() + "/data/models/ladder.stl"},
                                       {"seed", std::to_string(seed)}});
    Executor executor(graph);
    const RunResult result = executor.run();
    const Value found_value = result.output(graph, "found");
    found += !found_value.empty() && found_value.get<bool>();
    const eval::PoseError e = eval::pose_error(result.output(graph, "pose").get<Pose>().matrix, scan.T_sensor_model.at(0),
                                               result.output(graph, "model").get<Model>().symmetries);
    EXPECT_LT(e.position_m, 0.12) << "seed " << seed << ": x " << e.position_xyz_m.transpose();
    horizontal += std::hypot(e.position_xyz_m.x(), e.position_xyz_m.y()) / seeds;
    rotation += e.rotation_deg / seeds;
    position += e.position_m / seeds;
  }
  EXPECT_GE(found, seeds - 1);
  EXPECT_LT(horizontal, 0.025);
  EXPECT_LT(rotation, 2.5);
  EXPECT_LT(position, 0.06);
}

// The default graph: under 1 cm and 1 deg on both of the paper's patterns.
TEST(LadderGraph, PatternOneUnderOneCentimetreAndOneDegree) {
  const Detection d = detect("ladder.yaml", "pattern1.yaml", "ladder_p1");
  EXPECT_TRUE(d.found);
  EXPECT_LT(d.error.position_m, 0.01);
  EXPECT_LT(d.error.rotation_deg, 1.0);
}

TEST(LadderGraph, PatternTwoUnderOneCentimetreAndOneDegree) {
  const Detection d = detect("ladder.yaml", "pattern2.yaml", "ladder_p2");
  EXPECT_TRUE(d.found);
  EXPECT_LT(d.error.position_m, 0.01);
  EXPECT_LT(d.error.rotation_deg, 1.0);
}

namespace {
struct RunOutcome {
  bool found = false;
  Eigen::Matrix4d pose;
  std::string reason;
};

RunOutcome run_ladder_graph(const std::string& scan_path, int threads) {
  const auto graph = validate_graph(parse_graph_file(test::source_dir() + "/graphs/ladder.yaml"), test::registry(),
                                    {{"scene", scan_path}});
  Executor executor(graph);
  RunOptions options;
  options.threads = threads;
  const RunResult result = executor.run(options);
  return {result.output(graph, "found").get<bool>(), result.output(graph, "pose").get<Pose>().matrix,
          result.output(graph, "reason").get<std::string>()};
}

// Simulates a scene written in YAML, writes its scan and runs ladder.yaml on it.
RunOutcome run_ladder_graph_on_scene(const std::string& scene_yaml, const std::string& name) {
  const sim::Scene scene = sim::parse_scene(scene_yaml, name + ".yaml");
  return run_ladder_graph(write_scan(sim::simulate_scan(scene).cloud, test::temporary_dir("graph_" + name)), 2);
}
}  // namespace

TEST(LadderGraph, SaysFoundFalseForARoomWithoutALadder) {
  const RunOutcome outcome = run_ladder_graph_on_scene(R"(name: empty
seed: 3
room: {x_m: [-2, 5], y_m: [-3, 3]}
objects:
  - {type: drum, center_m: [2.2, 0.8], radius_m: 0.3, height_m: 0.9}
  - {type: box, center_m: [3, -1, 0.5], size_m: [0.5, 0.6, 1.0]}
  - {type: pipe, from_m: [2, -2, 0.1], to_m: [2, -2, 2.5], radius_m: 0.05}
  - {type: box, center_m: [3.5, 1.5, 1.0], size_m: [0.5, 0.05, 2.0]}
)",
                                                       "empty");
  EXPECT_FALSE(outcome.found) << outcome.reason;
  EXPECT_FALSE(outcome.reason.empty());
}

// Edge on, a ladder shows one rail: upright posts and pipes are what a lone
// rail hypothesis could mistake for it, and verification must refuse them.
TEST(LadderGraph, SaysFoundFalseForUprightPosts) {
  const RunOutcome outcome = run_ladder_graph_on_scene(R"(name: posts
seed: 4
room: {x_m: [-2.5, 6.5], y_m: [-3, 3]}
objects:
  - {type: pipe, from_m: [2.0, 0.1, 0.0], to_m: [2.0, 0.1, 3.0], radius_m: 0.03}
  - {type: pipe, from_m: [3.5, -1.1, 0.0], to_m: [3.6, -1.1, 2.8], radius_m: 0.025}
  - {type: box, center_m: [4.5, 1.5, 1.5], size_m: [0.05, 0.05, 3.0], yaw_deg: 31}
  - {type: box, center_m: [5.0, -0.5, 1.0], size_m: [0.05, 0.1, 2.0], yaw_deg: 11}
)",
                                                       "posts");
  EXPECT_FALSE(outcome.found) << outcome.reason;
}

// A plank as wide and tall as the ladder is flat where the ladder is open:
// face on, the hole test refuses it; near edge on, where the model hides
// its own holes, plane removal and coverage must.
TEST(LadderGraph, SaysFoundFalseForPlanksAtAnyAngle) {
  for (int yaw : {0, 60, 88}) {
    const RunOutcome outcome = run_ladder_graph_on_scene(R"(name: plank
seed: 5
room: {x_m: [-2.5, 7], y_m: [-3, 3]}
objects:
  - {type: box, center_m: [2.5, 0.3, 1.4], size_m: [0.03, 0.5, 2.8], yaw_deg: )" + std::to_string(yaw) + R"(}
  - {type: box, center_m: [4.5, -1.0, 1.5], size_m: [0.03, 0.48, 3.0], yaw_deg: )" + std::to_string(yaw + 5) + R"(}
)",
                                                         "plank_" + std::to_string(yaw));
    EXPECT_FALSE(outcome.found) << "yaw " << yaw << ": " << outcome.reason;
  }
}

TEST(LadderGraph, SamePoseBitForBitForEveryThreadCount) {
  const std::string scan = test::source_dir() + "/data/scans/pattern1.pcd";
  const RunOutcome one = run_ladder_graph(scan, 1), two = run_ladder_graph(scan, 2), four = run_ladder_graph(scan, 4);
  EXPECT_EQ(one.pose, two.pose);
  EXPECT_EQ(one.pose, four.pose);
}

// A user's ladder that differs from the bundled one: narrower, taller, a
// closer pitch and square rungs.
TEST(LadderGraph, WorksWithTheUsersOwnLadderModel) {
  const std::string dir = test::temporary_dir("graph_user_model");
  ASSERT_EQ(test::run_cli("ladder-model " + dir + "/mine.ply --inner-width-m 0.38 --height-m 3.6 --rung-pitch-m 0.25 "
                          "--first-rung-m 0.25 --square-rungs")
                .status,
            0);
  std::ofstream(dir + "/scene.yaml") << R"(name: mine
seed: 2
room: {x_m: [-2, 6], y_m: [-3, 3]}
objects: [{type: drum, center_m: [2.5, 1.2], radius_m: 0.3, height_m: 0.9}]
ladders:
  - {position_m: [3.0, -0.4], yaw_deg: 110, lean_deg: 8,
     model: {inner_width_m: 0.38, height_m: 3.6, rung_pitch_m: 0.25, first_rung_m: 0.25, square_rungs: true}}
)";
  const sim::Scene scene = sim::load_scene(dir + "/scene.yaml");
  const sim::Scan scan = sim::simulate_scan(scene);
  const auto graph = validate_graph(parse_graph_file(test::source_dir() + "/graphs/ladder.yaml"), test::registry(),
                                    {{"scene", write_scan(scan.cloud, dir)}, {"model", dir + "/mine.ply"}});
  Executor executor(graph);
  const RunResult result = executor.run();
  EXPECT_TRUE(result.output(graph, "found").get<bool>()) << result.output(graph, "reason").get<std::string>();
  const auto e = eval::pose_error(result.output(graph, "pose").get<Pose>().matrix, scan.T_sensor_model[0],
                                  result.output(graph, "model").get<Model>().symmetries);
  EXPECT_LT(e.position_m, 0.02);
  EXPECT_LT(e.rotation_deg, 2.0);
  const auto ladder = nlohmann::json::parse(result.output(graph, "ladder").get<std::string>());
  EXPECT_NEAR(ladder["rung_pitch_m"].get<double>(), 0.25, 0.005);
  EXPECT_NEAR(ladder["clear_width_m"].get<double>(), 0.38, 0.01);
  EXPECT_NEAR(ladder["lean_deg"].get<double>(), 8.0, 1.0);
}

// A small subset of the random benchmark set (random-scenes --seed 1,
// scenes 0 to 13; docs/results.md has the whole set): clutter, lean, noise
// and distance vary, scene 13 has no ladder. The bound is looser than the
// whole set's rate: at least 11 of the 13 ladders, and never a wrong pose
// reported as found.
TEST(LadderGraph, RandomBenchmarkSubset) {
  sim::RandomSceneOptions options;
  options.seed = 1;
  int ladders = 0, successes = 0, wrong_found = 0;
  for (int index = 0; index < 14; ++index) {
    const std::string dir = test::temporary_dir("random_subset_" + std::to_string(index));
    std::ofstream(dir + "/scene.yaml") << sim::random_scene_yaml(options, index);
    const sim::Scene scene = sim::load_scene(dir + "/scene.yaml");
    const sim::Scan scan = sim::simulate_scan(scene);
    const auto graph = validate_graph(parse_graph_file(test::source_dir() + "/graphs/ladder.yaml"), test::registry(),
                                      {{"scene", write_scan(scan.cloud, dir)}});
    Executor executor(graph);
    const RunResult result = executor.run();
    const bool found = result.output(graph, "found").get<bool>();
    if (scan.T_sensor_model.empty()) {
      EXPECT_FALSE(found) << "scene " << index << " has no ladder";
      continue;
    }
    ++ladders;
    const auto e = eval::pose_error(result.output(graph, "pose").get<Pose>().matrix, scan.T_sensor_model[0],
                                    result.output(graph, "model").get<Model>().symmetries);
    const bool right = eval::is_success(e);
    successes += found && right;
    wrong_found += found && !right;
  }
  EXPECT_EQ(ladders, 13);
  EXPECT_GE(successes, 11);
  EXPECT_EQ(wrong_found, 0);
}
