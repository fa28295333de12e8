// Simulated scans through the CLI: what simulate writes for a tall fixed
// ladder, and what eval passes to the graphs from the truth.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/test_support.hpp"
#include "ladder_geometry.hpp"

using namespace ladderflow;
using namespace ladderflow::sim;

namespace {

// A graph that reads the model it is given and fails, if asked to, with
// the gravity it is given as its message: eval's inputs made visible.
std::string probe_graph(bool declares_gravity, bool fail_with_gravity) {
  std::string yaml = "graph: probe\nparams:\n  scene: {default: none}\n  model: {default: /nonexistent/ladder.stl}\n"
                     "  seed: {default: 1}\n";
  if (declares_gravity) yaml += "  gravity: {default: auto}\n";
  yaml += "nodes:\n  - id: model\n    type: io.read_model\n    params: {path: \"${model}\", points: 100}\n";
  if (fail_with_gravity)
    yaml += "  - id: fail\n    type: testing.fail\n    params: {message: \"gravity ${gravity}\"}\n";
  return yaml + "outputs:\n  model: model.model\n";
}

// A pitched sensor before a 4.5 m ladder on a flat wall: not the default model.
std::string simulate_fixed_ladder_scene(const std::string& dir) {
  std::ofstream(dir + "/wall.yaml") << "sensor: {pitch_deg: 5, spin_step_deg: 4}\n"
                                       "ladders: [{position_m: [1.5, 0], yaw_deg: 90, mounting: fixed, model: {height_m: 4.5}}]\n";
  return test::run_cli("simulate " + dir + "/wall.yaml --out " + dir).output;
}

// `ladderflow ARGS` is a usage error (exit status 2) whose message holds `text`.
void expect_usage_error(const std::string& args, const std::string& text) {
  const auto r = test::run_cli(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.output;
  EXPECT_NE(r.output.find(text), std::string::npos) << args << "\n" << r.output;
}

}  // namespace

// A tall fixed ladder close by: the truth says the scan shows only its
// lower part, and its own model is written beside the scan.
TEST(FixedLadder, TruthSaysHowMuchOfATallLadderIsInView) {
  const auto dir = test::temporary_dir("sim_fixed_tall");
  std::ofstream(dir + "/tall.yaml") << "sensor: {type: spinning_lidar, rings: 64, vertical_fov_deg: 45, pitch_deg: -5}\n"
                                       "room: {shape: round, center_m: [2.36, 0], radius_m: 3, height_m: 8}\n"
                                       "ladders: [{position_m: [-0.4, 0], mounting: fixed, wall: round, standoff_m: 0.2,"
                                       " model: {height_m: 6}}]\n";
  const auto r = test::run_cli("simulate " + dir + "/tall.yaml --out " + dir);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir + "/tall.truth.json");
  const auto truth = nlohmann::json::parse(in);
  EXPECT_EQ(truth["sensor"]["type"], "spinning_lidar");
  EXPECT_EQ(truth["sensor"]["rings"], 64);
  EXPECT_NEAR(truth["tilt_deg"].get<double>(), 5.0, 1e-9);
  EXPECT_NEAR(truth["gravity_sensor"][0].get<double>(), -std::sin(5 * M_PI / 180), 1e-12);
  const auto& ladder = truth["ladders"][0];
  EXPECT_EQ(ladder["mounting"], "fixed");
  EXPECT_EQ(ladder["wall"], "round");
  EXPECT_NEAR(ladder["standoff_m"].get<double>(), 0.2, 1e-12);
  EXPECT_NEAR(ladder["distance_m"].get<double>(), 0.4, 0.01);
  EXPECT_GT(ladder["points_on_ladder"].get<int>(), 200);
  // 0.4 m away at 1.2 m, the top ring (22.5 + 5 deg up) reaches about 1.4 m.
  EXPECT_LT(ladder["model_z_seen_m"][1].get<double>(), 1.6);
  EXPECT_GT(ladder["model_z_seen_m"][1].get<double>(), 1.2);
  ASSERT_EQ(ladder["model_file"], "tall.model.stl");
  const auto triangles = triangulate(ladder_primitives(LadderSpec{0.45, 6.0})).triangles.size();
  EXPECT_EQ(std::filesystem::file_size(dir + "/tall.model.stl"), 84 + 50 * triangles);
}

TEST(SimulatedEval, PassesTheScansOwnModelAndRecordsWhatTheScanIs) {
  const auto dir = test::temporary_dir("sim_eval_model");
  simulate_fixed_ladder_scene(dir);
  ASSERT_TRUE(std::filesystem::exists(dir + "/wall.pcd"));
  ASSERT_TRUE(std::filesystem::exists(dir + "/wall.model.stl"));
  std::ofstream(dir + "/probe.yaml") << probe_graph(false, false);
  // The graph's default model does not exist: the run works only with the scan's own.
  const auto r = test::run_cli("eval " + dir + "/probe.yaml --scenes " + dir + " --quiet --output " + dir + "/eval.json");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(dir + "/eval.json");
  const auto run = nlohmann::json::parse(in)["runs"][0];
  EXPECT_NEAR(run["tilt_deg"].get<double>(), 5.0, 1e-9);
  EXPECT_EQ(run["sensor_type"], "line_scanner");
  EXPECT_EQ(run["mounting"], "fixed");
  EXPECT_EQ(run["wall"], "flat");
}

TEST(SimulatedEval, GravityTruthSetsTheGraphsGravityOnlyWhenAsked) {
  const auto dir = test::temporary_dir("sim_eval_gravity");
  simulate_fixed_ladder_scene(dir);
  std::ofstream(dir + "/fails.yaml") << probe_graph(true, true);
  std::ofstream(dir + "/plain.yaml") << probe_graph(false, false);
  // Nose down 5 deg: gravity comes forward.
  auto r = test::run_cli("eval " + dir + "/fails.yaml --scenes " + dir + " --gravity truth");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find("gravity [0.0871557427, 0, -0.996194698]"), std::string::npos) << r.output;
  r = test::run_cli("eval " + dir + "/fails.yaml --scenes " + dir);
  EXPECT_NE(r.output.find("gravity auto"), std::string::npos) << r.output;
  // A graph without a gravity parameter: not passed unless asked, and a usage error when asked.
  EXPECT_EQ(test::run_cli("eval " + dir + "/plain.yaml --scenes " + dir + " --quiet").status, 0);
  expect_usage_error("eval " + dir + "/plain.yaml --scenes " + dir + " --gravity truth", "gravity");
  expect_usage_error("eval " + dir + "/plain.yaml --scenes " + dir + " --gravity imu", "--gravity takes 'truth'");
}

// --sensor-height truth: the truth's sensor height above the floor, as the
// graph parameter `sensor_height`, which ladder.yaml declares.
TEST(SimulatedEval, SensorHeightTruthSetsTheGraphsSensorHeight) {
  const auto dir = test::temporary_dir("sim_eval_height");
  simulate_fixed_ladder_scene(dir);
  std::ofstream(dir + "/height.yaml") << "graph: probe\nparams:\n  scene: {default: none}\n  model: {default: none}\n"
                                         "  seed: {default: 1}\n  sensor_height: {default: auto}\n"
                                         "nodes:\n  - id: fail\n    type: testing.fail\n"
                                         "    params: {message: \"sensor_height ${sensor_height}\"}\n";
  std::ifstream truth_file(dir + "/wall.truth.json");
  const double height = nlohmann::json::parse(truth_file)["T_floor_sensor"][2][3].get<double>();
  char expected[64];
  std::snprintf(expected, sizeof(expected), "sensor_height %.9g", height);
  auto r = test::run_cli("eval " + dir + "/height.yaml --scenes " + dir + " --sensor-height truth");
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(expected), std::string::npos) << expected << "\n" << r.output;
  r = test::run_cli("eval " + dir + "/height.yaml --scenes " + dir);
  EXPECT_NE(r.output.find("sensor_height auto"), std::string::npos) << r.output;
  const std::string graph = test::source_dir() + "/graphs/ladder.yaml";
  expect_usage_error("eval '" + graph + "' --scenes " + dir + " --sensor-height 1.5", "--sensor-height takes 'truth'");
  expect_usage_error("eval '" + graph + "' --scenes " + dir + " --sensor-height truth --param sensor_height=1.5", "not both");
  std::ofstream(dir + "/plain.yaml") << probe_graph(false, false);  // no sensor_height parameter: a usage error when asked
  expect_usage_error("eval " + dir + "/plain.yaml --scenes " + dir + " --sensor-height truth", "sensor_height");
}
