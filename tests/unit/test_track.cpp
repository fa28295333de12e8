// Tracking with graphs/ladder.yaml over a short walk toward a ladder: the
// first scan is detected from scratch, each later one starts from the last
// confirmed pose without the global search, a scan without the ladder
// loses the track, and the next scan with it finds it again. Poses are
// checked against the simulator's truth.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/test_support.hpp"
#include "pose_metrics.hpp"
#include "result_json.hpp"
#include "session.hpp"

namespace fs = std::filesystem;
using namespace ladderflow;
using ladderflow::test::run_cli;

namespace {

// Frame k of a walk: the sensor 0.15 m nearer and turned 1.5 deg further
// each frame (the simulator keeps the sensor at the origin, so the room
// moves), with a sway of 2 deg in pitch.
std::string frame_yaml(int k, bool ladder) {
  std::string yaml = "name: walk_" + std::to_string(k) + "\nseed: " + std::to_string(10 + k) +
                     "\nsensor: {height_m: 1.2, noise_sigma_m: 0.01, yaw_deg: " + std::to_string(1.5 * k) +
                     ", pitch_deg: " + std::to_string(k % 2 ? 2.0 : -1.0) +
                     "}\nroom: {x_m: [-2.5, 4.5], y_m: [-3.0, 3.0], wall_height_m: 3.2}\n"
                     "objects:\n  - {type: drum, center_m: [2.6, 1.3], radius_m: 0.29, height_m: 0.88}\n"
                     "  - {type: box, center_m: [3.9, 0.1, 0.6], size_m: [0.8, 1.2, 1.2]}\n";
  if (ladder)
    yaml += "ladders:\n  - {position_m: [" + std::to_string(2.9 - 0.15 * k) + ", " + std::to_string(0.04 * k) +
            "], yaw_deg: 90, lean_deg: 0}\n";
  return yaml;
}

// frame_0 ... frame_{n-1}; the frames in `empty` have no ladder.
std::string make_walk(const std::string& name, int n, const std::set<int>& empty = {}) {
  const std::string dir = ladderflow::test::temporary_dir(name);
  std::string files;
  for (int k = 0; k < n; ++k) {
    const std::string path = dir + "/frame_" + std::to_string(k) + ".yaml";
    std::ofstream(path) << frame_yaml(k, !empty.count(k));
    files += " " + path;
  }
  const auto r = run_cli("simulate" + files + " --out " + dir);
  EXPECT_EQ(r.status, 0) << r.output;
  return dir;
}

eval::PoseError error_against_truth(const nlohmann::json& result, const std::string& truth_path) {
  std::ifstream in(truth_path);
  const auto truth = nlohmann::json::parse(in);
  Eigen::Matrix4d half = Eigen::Matrix4d::Identity();
  half(0, 0) = half(1, 1) = -1;
  return eval::pose_error(matrix_from_json(result["T_sensor_model"]), matrix_from_json(truth["ladders"][0]["T_sensor_model"]),
                          {Eigen::Matrix4d::Identity(), half});
}

std::string ladder_graph() { return ladderflow::test::source_dir() + "/graphs/ladder.yaml"; }

}  // namespace

TEST(Tracking, ConfirmedPriorsSkipTheGlobalSearchAndStayRight) {
  const std::string dir = make_walk("track_walk", 4);
  Session session(ladder_graph(), {}, {{}, 1, {}});
  ASSERT_TRUE(session.graph().tracks());
  for (int k = 0; k < 4; ++k) {
    const std::string frame = dir + "/walk_" + std::to_string(k);
    const ScanOutcome outcome = session.track({{"scene", frame + ".pcd"}});
    const auto& track = outcome.json["track"];
    ASSERT_TRUE(outcome.json["found"].get<bool>()) << "frame " << k << ": " << outcome.json["outputs"]["reason"];
    const auto error = error_against_truth(outcome.json, frame + ".truth.json");
    EXPECT_TRUE(eval::is_success(error)) << "frame " << k << ": " << error.position_m << " m, " << error.rotation_deg << " deg";
    EXPECT_EQ(track["prior"].get<bool>(), k > 0) << k;
    EXPECT_EQ(track["confirmed"].get<bool>(), k > 0) << k;
    EXPECT_FALSE(track["redetected"].get<bool>());
    const std::size_t hypotheses = outcome.graph->node_index("hypotheses");
    if (k > 0) {
      EXPECT_EQ(outcome.result.passes.size(), 1u);
      EXPECT_TRUE(outcome.result.passes[0].runs[hypotheses].skipped);
      // The level frame follows the last scan's floor.
      EXPECT_EQ(outcome.json["gravity"]["source"], "floor, followed from the last scan") << outcome.json["gravity"].dump();
    } else {
      EXPECT_EQ(outcome.result.passes.size(), 2u);
      EXPECT_FALSE(outcome.result.passes[0].runs[hypotheses].skipped);
      EXPECT_EQ(outcome.json["gravity"]["source"], "floor") << outcome.json["gravity"].dump();
    }
  }
}

TEST(Tracking, ALostTrackIsDetectedAgainOnTheNextScanWithTheLadder) {
  const std::string dir = make_walk("track_lost", 4, {2});
  Session session(ladder_graph(), {}, {{}, 1, {}});
  std::vector<nlohmann::json> results;
  for (int k = 0; k < 4; ++k) results.push_back(session.track({{"scene", dir + "/walk_" + std::to_string(k) + ".pcd"}}).json);
  EXPECT_TRUE(results[1]["track"]["confirmed"].get<bool>());
  // No ladder in frame 2: the prior is not confirmed, the scan is searched
  // from scratch, and nothing is found.
  EXPECT_TRUE(results[2]["track"]["prior"].get<bool>());
  EXPECT_FALSE(results[2]["track"]["confirmed"].get<bool>());
  EXPECT_TRUE(results[2]["track"]["redetected"].get<bool>());
  EXPECT_FALSE(results[2]["found"].get<bool>());
  // Frame 3 starts without a prior and finds the ladder again.
  EXPECT_FALSE(results[3]["track"]["prior"].get<bool>());
  ASSERT_TRUE(results[3]["found"].get<bool>());
  EXPECT_TRUE(eval::is_success(error_against_truth(results[3], dir + "/walk_3.truth.json")));
}

TEST(Tracking, TheTrackCommandWritesALinePerScanAsItGoes) {
  const std::string dir = make_walk("track_cli", 3);
  const std::string out = dir + "/track.jsonl";
  auto r = run_cli("track " + ladder_graph() + " --scenes " + dir + " --threads 1 --output " + out);
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream in(out);
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(lines[k]["scene"], dir + "/walk_" + std::to_string(k) + ".pcd");
    ASSERT_TRUE(lines[k]["found"].get<bool>());
    EXPECT_TRUE(eval::is_success(error_against_truth(lines[k], dir + "/walk_" + std::to_string(k) + ".truth.json")));
  }
  EXPECT_TRUE(lines[2]["track"]["confirmed"].get<bool>());

  // Files in the order given; a missing one gets its line with the error,
  // the next starts afresh, and the status says a scan failed.
  r = run_cli("track " + ladder_graph() + " --scenes " + dir + "/walk_1.pcd " + dir + "/gone.pcd " + dir +
              "/walk_0.pcd --output " + out);
  EXPECT_EQ(r.status, 1) << r.output;
  std::ifstream again(out);
  lines.clear();
  for (std::string line; std::getline(again, line);) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_NE(lines[1]["error"].get<std::string>().find(dir + "/gone.pcd"), std::string::npos) << lines[1];
  EXPECT_FALSE(lines[2]["track"]["prior"].get<bool>());
  EXPECT_TRUE(lines[2]["found"].get<bool>());

  r = run_cli("track " + ladder_graph() + " --scenes " + dir);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("track needs --output OUT.jsonl"), std::string::npos) << r.output;
  r = run_cli("track " + ladder_graph() + " --scenes " + dir + "/none --output " + out);
  EXPECT_EQ(r.status, 1);
  const std::string empty = ladderflow::test::temporary_dir("track_cli_empty");
  r = run_cli("track " + ladder_graph() + " --scenes " + empty + " --output " + out);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(empty + ": no .pcd or .ply scans in this folder"), std::string::npos) << r.output;
}

namespace {

// A fixed ladder on a flat wall 17 cm behind its face, from a 128-ring
// lidar walking toward it from 4.4 m, swaying 3 deg: the sensor moves under
// 10 cm between scans. Simulated once for the tests below.
std::string wall_walk() {
  static const std::string dir = [] {
    // ctest runs each case in a process of its own, at once: a folder each.
    const std::string d = ladderflow::test::temporary_dir("track_wall_" + std::to_string(::getpid()));
    std::ofstream(d + "/wall.yaml")
        << "name: wall\nseed: 87109\n"
           "sensor: {type: spinning_lidar, height_m: 0.493, roll_deg: -0.834, pitch_deg: 0.513, yaw_deg: 15.124, "
           "noise_sigma_m: 0.006, rings: 128, vertical_fov_deg: 45, columns: 1024}\n"
           "room: {x_m: [-2.579, 6.889], y_m: [-2.005, 3.384], wall_height_m: 4.172}\n"
           "objects:\n"
           "  - {type: box, center_m: [2.264, -0.609, 0.171], size_m: [0.748, 0.876, 0.341], yaw_deg: 27.94}\n"
           "  - {type: drum, center_m: [2.413, -0.596], radius_m: 0.264, height_m: 0.991}\n"
           "  - {type: drum, center_m: [3.016, -0.514], radius_m: 0.34, height_m: 0.607}\n"
           "  - {type: box, center_m: [5.14, 2.744, 0.357], size_m: [0.777, 0.756, 0.715], yaw_deg: 5.093}\n"
           "  - {type: drum, center_m: [2.381, -1.044], radius_m: 0.318, height_m: 0.852}\n"
           "  - {type: drum, center_m: [1.582, 2.943], radius_m: 0.333, height_m: 0.817}\n"
           "ladders:\n  - {position_m: [4.322, 0.667], mounting: fixed, wall: flat, standoff_m: 0.169, yaw_deg: 52.17, "
           "wall_width_m: 2.312, model: {height_m: 3.672}}\n"
           "sequence: {rate_hz: 10, frames: 40, walk: {end_m: [3.202, 0.863]}, turn: {end_yaw_deg: -2.439}, "
           "sway: {pitch_deg: 2.783, pitch_hz: 1.841, roll_deg: 2.831, roll_hz: 0.92, bob_m: 0.031, bob_hz: 1.841}}\n";
    const auto r = run_cli("simulate " + d + "/wall.yaml --out " + d);
    EXPECT_EQ(r.status, 0) << r.output;
    return d;
  }();
  return dir;
}

std::string wall_frame(int k) {
  char name[32];
  std::snprintf(name, sizeof(name), "/wall_f%03d", k);
  return wall_walk() + name;
}

}  // namespace

// A first ICP step reaching 25 cm took the wall in, and turned the tracked
// ladder 24 to 28 deg off (10 cm), confirmed on its rails, in 9 of the
// first 15 scans; reaching 12 cm, under a bracket's standoff, every
// tracked scan stays right.
TEST(Tracking, AFixedLadderIsNotTurnedOntoItsWall) {
  Session session(ladder_graph(), {}, {{}, 1, {}});
  int tracked = 0;
  for (int k = 0; k < 15; ++k) {
    const std::string frame = wall_frame(k);
    const ScanOutcome outcome = session.track({{"scene", frame + ".pcd"}, {"model", wall_walk() + "/wall.model.stl"}});
    ASSERT_TRUE(outcome.json["found"].get<bool>()) << "frame " << k << ": " << outcome.json["outputs"]["reason"];
    const auto error = error_against_truth(outcome.json, frame + ".truth.json");
    EXPECT_TRUE(eval::is_success(error)) << "frame " << k << ": " << error.position_m << " m, " << error.rotation_deg << " deg";
    tracked += outcome.json["track"]["confirmed"].get<bool>();
  }
  EXPECT_GE(tracked, 10);
}

// Detected from scratch, scan 10 of that walk shows the ladder's face (a
// whole-ladder hypothesis) and, split from it, one rail. Read as a ladder
// seen edge on, the rail put the face 45 deg off the real one, which ICP
// left 27 deg off with one rail on the wall, confirmed at 80%. A rail in a
// face that made a hypothesis is that face's.
TEST(Tracking, ARailInAFaceIsNotALadderSeenEdgeOn) {
  Session session(ladder_graph(), {}, {{}, 1, {}});
  const std::string frame = wall_frame(10);
  const ScanOutcome outcome = session.run({{"scene", frame + ".pcd"}, {"model", wall_walk() + "/wall.model.stl"}});
  ASSERT_TRUE(outcome.json["found"].get<bool>()) << outcome.json["outputs"]["reason"];
  const auto error = error_against_truth(outcome.json, frame + ".truth.json");
  EXPECT_TRUE(eval::is_success(error)) << error.position_m << " m, " << error.rotation_deg << " deg";
}
