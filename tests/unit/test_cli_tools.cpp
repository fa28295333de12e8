// The simulator, evaluation, rendering and model commands, end to end.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/test_support.hpp"

namespace fs = std::filesystem;
using ladderflow::test::run_cli;

TEST(CliTools, SimulateWritesScanAndTruth) {
  const auto dir = ladderflow::test::temporary_dir("cli_simulate");
  const auto r = run_cli("simulate " + ladderflow::test::source_dir() + "/scenes/pattern2.yaml --out " + dir);
  ASSERT_EQ(r.status, 0) << r.output;
  ASSERT_TRUE(fs::exists(dir + "/pattern2.pcd"));
  std::ifstream in(dir + "/pattern2.truth.json");
  const auto truth = nlohmann::json::parse(in);
  ASSERT_EQ(truth["ladders"].size(), 1u);
  const auto& T = truth["ladders"][0]["T_sensor_model"];
  // Turned 60 deg clockwise from facing the sensor: model x at yaw 30 deg.
  EXPECT_NEAR(T[0][0].get<double>(), std::cos(M_PI / 6), 1e-9);
  EXPECT_NEAR(T[1][0].get<double>(), std::sin(M_PI / 6), 1e-9);
  EXPECT_NEAR(T[0][3].get<double>(), 2.0, 1e-9);
  EXPECT_NEAR(T[2][3].get<double>(), -1.2, 1e-9);  // the floor, 1.2 m below the sensor
  EXPECT_GT(truth["ladders"][0]["points_on_ladder"].get<int>(), 1000);
}

TEST(CliTools, SimulateRejectsABadSceneWithItsPosition) {
  const auto dir = ladderflow::test::temporary_dir("cli_simulate_bad");
  std::ofstream(dir + "/bad.yaml") << "objects:\n  - {type: drum, center_m: [1, 1]}\n";
  const auto r = run_cli("simulate " + dir + "/bad.yaml --out " + dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(dir + "/bad.yaml:2:5: drum needs center_m [x, y], radius_m and height_m"), std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir + "/bad.pcd"));
}

TEST(CliTools, EvalScoresLadderAndEmptyScenes) {
  const auto dir = ladderflow::test::temporary_dir("cli_eval");
  std::ofstream(dir + "/empty_room.yaml") << "name: empty_room\nroom: {x_m: [-2, 4], y_m: [-3, 3]}\n"
                                             "objects: [{type: drum, center_m: [2, 1], radius_m: 0.3, height_m: 0.9}]\n";
  ASSERT_EQ(run_cli("simulate " + ladderflow::test::source_dir() + "/scenes/pattern1.yaml " + dir + "/empty_room.yaml --out " + dir).status, 0);
  const auto r = run_cli("eval " + ladderflow::test::source_dir() + "/graphs/ladder_paper.yaml --scenes " + dir +
                         " --paper-table --output " + dir + "/eval.json");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("success rate (5 cm, 5 deg):"), std::string::npos);
  EXPECT_NE(r.output.find("error lateral (paper x) m"), std::string::npos);
  std::ifstream in(dir + "/eval.json");
  const auto json = nlohmann::json::parse(in);
  ASSERT_EQ(json["runs"].size(), 2u);
  EXPECT_EQ(json["runs"][0]["name"], "empty_room");
  EXPECT_FALSE(json["runs"][0]["has_ladder"].get<bool>());
  EXPECT_TRUE(json["runs"][1]["has_ladder"].get<bool>());
  EXPECT_LT(json["runs"][1]["rotation_error_deg"].get<double>(), 5.0);
  for (const char* key : {"success_rate", "rejection_rate", "median_position_error_m", "median_rotation_error_deg", "median_time_ms"})
    EXPECT_TRUE(json.contains(key)) << key;
}

TEST(CliTools, RenderDrawsAPng) {
  const auto dir = ladderflow::test::temporary_dir("cli_render");
  const std::string scans = ladderflow::test::source_dir() + "/data/scans/";
  auto r = run_cli("render " + scans + "pattern1.pcd --truth " + scans + "pattern1.truth.json --out " + dir + "/p.png --size 200");
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream png(dir + "/p.png", std::ios::binary);
  char signature[8];
  png.read(signature, 8);
  EXPECT_EQ(std::string(signature + 1, 3), "PNG");
  r = run_cli("render " + dir + "/missing.pcd --out " + dir + "/q.png");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(dir + "/missing.pcd: no such file"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/q.png"));
}

TEST(CliTools, LadderModelAndRandomScenes) {
  const auto dir = ladderflow::test::temporary_dir("cli_model");
  auto r = run_cli("ladder-model " + dir + "/l.step");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("the model is written as .stl, .ply or .obj"), std::string::npos);
  r = run_cli("ladder-model " + dir + "/l.stl --rung-pitch-m -1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--rung-pitch-m takes a length in metres"), std::string::npos);
  r = run_cli("random-scenes --out " + dir + "/set --count 3 --seed 9 --no-scans");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(dir + "/set/random_002.yaml"));
  EXPECT_FALSE(fs::exists(dir + "/set/random_000.pcd"));
}

TEST(CliTools, EvalComparesSeveralGraphsInOneRun) {
  const auto dir = ladderflow::test::temporary_dir("cli_eval_compare");
  ASSERT_EQ(run_cli("simulate " + ladderflow::test::source_dir() + "/scenes/pattern1.yaml --out " + dir).status, 0);
  const std::string graphs = ladderflow::test::source_dir() + "/graphs/";
  const auto r = run_cli("eval " + graphs + "ladder.yaml " + graphs + "ladder_paper.yaml --scenes " + dir + " --quiet --output " +
                         dir + "/compare.json");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("Comparison on the same scans, in this one run"), std::string::npos) << r.output;
  std::ifstream in(dir + "/compare.json");
  const auto json = nlohmann::json::parse(in);
  ASSERT_EQ(json["graphs"].size(), 2u);
  EXPECT_EQ(json["graphs"][0]["success_rate"].get<double>(), 1.0);  // the default graph finds pattern 1
  EXPECT_EQ(json["graphs"][1]["runs"].size(), 1u);
}

TEST(CliTools, BadTruthAndResultFilesAreNamed) {
  const auto dir = ladderflow::test::temporary_dir("cli_bad_json");
  std::ofstream(dir + "/broken.truth.json") << "{\"name\": \"broken\", \"scan\": ";
  auto r = run_cli("eval " + ladderflow::test::source_dir() + "/graphs/ladder.yaml --scenes " + dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(dir + "/broken.truth.json: cannot read the truth file"), std::string::npos) << r.output;
  fs::remove(dir + "/broken.truth.json");
  std::ofstream(dir + "/partial.truth.json") << "{\"name\": \"partial\", \"scan\": \"p.pcd\"}";
  r = run_cli("eval " + ladderflow::test::source_dir() + "/graphs/ladder.yaml --scenes " + dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find(dir + "/partial.truth.json: cannot read the truth file"), std::string::npos) << r.output;
  r = run_cli("eval " + ladderflow::test::source_dir() + "/graphs/ladder.yaml --scenes " + dir + "/none");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(dir + "/none: no such scene folder"), std::string::npos) << r.output;
  std::ofstream(dir + "/result.json") << "not json";
  r = run_cli("render " + ladderflow::test::source_dir() + "/data/scans/pattern1.pcd --result " + dir + "/result.json --out " +
              dir + "/p.png");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(dir + "/result.json: not valid JSON"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir + "/p.png"));
}
