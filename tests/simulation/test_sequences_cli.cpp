// Sequences through the CLI: `simulate` writes a scan and a truth a frame
// in time order, the same seed gives the same files, eval scores every
// frame, and `random-scenes --sequences` writes a folder a sequence.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../support/test_support.hpp"

using namespace ladderflow;
namespace fs = std::filesystem;

namespace {

// A coarse line scanner walking 2 m toward a ladder while it turns and sways.
const char* kWalk =
    "name: walk\nseed: 5\n"
    "sensor: {height_m: 1.2, spin_step_deg: 6, beam_step_deg: 1}\n"
    "room: {x_m: [-2, 8], y_m: [-4, 4], wall_height_m: 3.2}\n"
    "objects: [{type: drum, center_m: [3, 1.5], radius_m: 0.3, height_m: 0.9}]\n"
    "ladders: [{position_m: [5, 0.5], yaw_deg: 90}]\n"
    "sequence:\n  rate_hz: 10\n  frames: 12\n  walk: {end_m: [2, 0.2]}\n  turn: {yaw_rate_deg_s: 8}\n"
    "  sway: {pitch_deg: 2, pitch_hz: 1.8, roll_deg: 3, roll_hz: 0.9, bob_m: 0.02, bob_hz: 1.8}\n";

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The folder's files by name, as `eval` and `track` take them.
std::vector<std::string> sorted_files(const std::string& dir, const std::string& ending) {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > ending.size() && name.compare(name.size() - ending.size(), ending.size(), ending) == 0)
      names.push_back(name);
  }
  std::sort(names.begin(), names.end());
  return names;
}

}  // namespace

TEST(SequenceCli, SimulateWritesAScanAndATruthAFrameInTimeOrder) {
  const auto dir = test::temporary_dir("seq_simulate");
  std::ofstream(dir + "/walk.yaml") << kWalk;
  const auto r = test::run_cli("simulate " + dir + "/walk.yaml --out " + dir + "/out");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto truths = sorted_files(dir + "/out", ".truth.json");
  const auto scans = sorted_files(dir + "/out", ".pcd");
  ASSERT_EQ(truths.size(), 12u);
  ASSERT_EQ(scans.size(), 12u);
  EXPECT_FALSE(fs::exists(dir + "/out/walk.truth.json"));
  double previous_time = -1, previous_distance = 1e9;
  for (int k = 0; k < 12; ++k) {
    char name[32];
    std::snprintf(name, sizeof(name), "walk_f%03d", k);
    // Sorted by name is in time order.
    EXPECT_EQ(truths[k], std::string(name) + ".truth.json");
    EXPECT_EQ(scans[k], std::string(name) + ".pcd");
    const auto truth = read_json(dir + "/out/" + truths[k]);
    EXPECT_EQ(truth["name"], name);
    EXPECT_EQ(truth["scan"], std::string(name) + ".pcd");
    EXPECT_EQ(truth["sequence"]["name"], "walk");
    EXPECT_EQ(truth["sequence"]["frame"], k);
    EXPECT_EQ(truth["sequence"]["frames"], 12);
    const double time = truth["sequence"]["time_s"].get<double>();
    EXPECT_NEAR(time, k / 10.0, 1e-12);
    EXPECT_GT(time, previous_time);
    previous_time = time;
    // The sensor walks to [2, 0.2] by the last frame (1.1 s), turning at 8 deg/s.
    const double along = k / 11.0;
    EXPECT_NEAR(truth["T_floor_sensor"][0][3].get<double>(), 2 * along, 1e-12) << k;
    EXPECT_NEAR(truth["T_floor_sensor"][1][3].get<double>(), 0.2 * along, 1e-12) << k;
    EXPECT_NEAR(std::abs(truth["T_floor_sensor"][2][3].get<double>() - 1.2), 0.0, 0.02 + 1e-12) << k;
    EXPECT_NEAR(truth["sensor"]["yaw_deg"].get<double>(), 8 * time, 1e-12) << k;
    EXPECT_LE(std::abs(truth["sensor"]["pitch_deg"].get<double>()), 2 + 1e-12) << k;
    EXPECT_LE(std::abs(truth["sensor"]["roll_deg"].get<double>()), 3 + 1e-12) << k;
    // The ladder's distance is from the walker, who closes in on it.
    const double distance = truth["ladders"][0]["distance_m"].get<double>();
    EXPECT_NEAR(distance, std::hypot(5 - 2 * along, 0.5 - 0.2 * along), 1e-12) << k;
    EXPECT_LT(distance, previous_distance);
    previous_distance = distance;
    EXPECT_GT(truth["ladders"][0]["points_on_ladder"].get<int>(), 20) << k;
  }
}

TEST(SequenceCli, SameSeedSameFilesAndEvalScoresEveryFrame) {
  const auto dir = test::temporary_dir("seq_same_seed");
  std::ofstream(dir + "/walk.yaml") << kWalk;
  ASSERT_EQ(test::run_cli("simulate " + dir + "/walk.yaml --out " + dir + "/a").status, 0);
  ASSERT_EQ(test::run_cli("simulate " + dir + "/walk.yaml --out " + dir + "/b").status, 0);
  ASSERT_EQ(test::run_cli("simulate " + dir + "/walk.yaml --out " + dir + "/c --seed 9").status, 0);
  const auto names = sorted_files(dir + "/a", "");
  ASSERT_EQ(names.size(), 24u);
  for (const auto& name : names) {
    // The truth names its scene file, which is the same one here.
    EXPECT_EQ(read_bytes(dir + "/a/" + name), read_bytes(dir + "/b/" + name)) << name;
    if (name.find(".pcd") != std::string::npos)
      EXPECT_NE(read_bytes(dir + "/a/" + name), read_bytes(dir + "/c/" + name)) << name;
  }

  // `eval` takes the frames as they are: one run a frame, in time order.
  std::ofstream(dir + "/probe.yaml")
      << "graph: probe\nparams:\n  scene: {default: none}\n  model: {default: " << test::source_dir()
      << "/data/models/ladder.stl}\n  seed: {default: 1}\n"
         "nodes:\n  - id: model\n    type: io.read_model\n    params: {path: \"${model}\", points: 100}\n"
         "outputs:\n  model: model.model\n";
  const auto r = test::run_cli("eval " + dir + "/probe.yaml --scenes " + dir + "/a --quiet --output " + dir + "/eval.json");
  ASSERT_EQ(r.status, 0) << r.output;
  const auto runs = read_json(dir + "/eval.json")["runs"];
  ASSERT_EQ(runs.size(), 12u);
  for (int k = 0; k < 12; ++k) {
    char name[32];
    std::snprintf(name, sizeof(name), "walk_f%03d", k);
    EXPECT_EQ(runs[k]["name"], name);
  }
}

TEST(SequenceCli, RandomSequencesWriteAFolderASequenceTheSameForTheSameSeed) {
  const auto dir = test::temporary_dir("seq_random");
  for (const char* out : {"a", "b"}) {
    const auto r = test::run_cli("random-scenes --out " + dir + "/" + out + " --sequences --count 2 --seed 3 --frames 3");
    ASSERT_EQ(r.status, 0) << r.output;
  }
  EXPECT_EQ(sorted_files(dir + "/a", ""), (std::vector<std::string>{"seq_000", "seq_001"}));
  for (const char* sequence : {"seq_000", "seq_001"}) {
    const std::string a = dir + "/a/" + sequence, b = dir + "/b/" + sequence;
    const auto names = sorted_files(a, "");
    ASSERT_EQ(names.size(), 7u) << sequence;  // the scene file and three frames
    EXPECT_EQ(names.front(), std::string(sequence) + ".yaml");
    EXPECT_EQ(names[1], std::string(sequence) + "_f000.pcd");
    for (const auto& name : names) {
      std::string bytes_b = read_bytes(b + "/" + name);
      // The truth names the scene file it came from, which is in its own run's folder.
      if (name.find(".truth.json") != std::string::npos) {
        auto truth_a = read_json(a + "/" + name), truth_b = read_json(b + "/" + name);
        EXPECT_EQ(truth_a["scene"], a + "/" + sequence + ".yaml");
        truth_a.erase("scene");
        truth_b.erase("scene");
        EXPECT_EQ(truth_a, truth_b) << name;
        EXPECT_EQ(truth_a["sequence"]["name"], sequence);
        continue;
      }
      EXPECT_EQ(read_bytes(a + "/" + name), bytes_b) << name;
    }
  }
  // --frames belongs to --sequences; every sequence has its ladder.
  EXPECT_EQ(test::run_cli("random-scenes --out " + dir + "/c --frames 3 --no-scans").status, 2);
  EXPECT_EQ(test::run_cli("random-scenes --out " + dir + "/c --sequences --no-ladder-fraction 0.5").status, 2);
  EXPECT_EQ(test::run_cli("random-scenes --out " + dir + "/c --sequences --frames 1").status, 2);
  // Without --sequences the set is what it was: scene files only.
  ASSERT_EQ(test::run_cli("random-scenes --out " + dir + "/d --count 2 --no-scans").status, 0);
  EXPECT_EQ(sorted_files(dir + "/d", ""), (std::vector<std::string>{"random_000.yaml", "random_001.yaml"}));
}
