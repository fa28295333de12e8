// eval --report's writer (pictures and report.md) and the scene facts its
// plots break the runs down by.
#include <cairo.h>
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../support/test_support.hpp"
#include "eval_report.hpp"
#include "eval_scene_facts.hpp"
#include "ladderflow/errors.hpp"

namespace fs = std::filesystem;
using ladderflow::cli::scene_facts;
using ladderflow::cli::write_eval_report;

namespace {

// A summary as eval writes it, for `graph`: 20 runs with a ladder (from 1
// to 5.75 m, view angles 0 to 85.5 deg, noise 10 or 20 mm) of which the
// first `found` succeed, and 4 without.
nlohmann::json fake_summary(const std::string& graph, int found, double ms) {
  nlohmann::json runs = nlohmann::json::array();
  for (int i = 0; i < 24; ++i) {
    const bool ladder = i < 20;
    nlohmann::json r{{"name", "random_" + std::to_string(i)}, {"repeat", 0},     {"has_ladder", ladder},
                     {"found", ladder ? i < found + 1 : i == 23}, {"time_ms", ms + i}, {"noise_m", i % 2 ? 0.02 : 0.01}};
    r["success"] = ladder ? i < found : i != 23;
    if (ladder) {
      r["distance_m"] = 1.0 + 0.25 * i;
      r["view_angle_deg"] = 4.5 * i;
      if (i <= found) {  // the one after the successes is found but wrong
        r["position_error_m"] = i < found ? 0.002 * (i + 1) : 0.4;
        r["rotation_error_deg"] = i < found ? 0.1 * (i + 1) : 12.0;
      }
    }
    runs.push_back(r);
  }
  return {{"graph", graph},
          {"scenes", "bench/"},
          {"repeat", 1},
          {"success_rate", found / 20.0},
          {"rejection_rate", 0.75},
          {"median_position_error_m", 0.0123},
          {"median_rotation_error_deg", 0.456},
          {"median_time_ms", ms},
          {"mean_node_ms", {{"read", 0.3 * ms}, {"icp", 0.5 * ms}, {"verify", 0.2 * ms}}},
          {"runs", runs}};
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void expect_png(const std::string& path) {
  ASSERT_TRUE(fs::exists(path)) << path;
  cairo_surface_t* image = cairo_image_surface_create_from_png(path.c_str());
  EXPECT_EQ(cairo_surface_status(image), CAIRO_STATUS_SUCCESS) << path;
  EXPECT_EQ(cairo_image_surface_get_width(image), 800) << path;
  EXPECT_EQ(cairo_image_surface_get_height(image), 500) << path;
  cairo_surface_destroy(image);
}

}  // namespace

TEST(EvalReport, WritesEveryPictureAndTheTable) {
  const std::string dir = ladderflow::test::temporary_dir("eval_report") + "/made/here";  // parents made too
  // As read back from eval's --output file: NaN is written as null.
  nlohmann::json second = nlohmann::json::parse(fake_summary("graphs/baseline_fpfh.yaml", 5, 400).dump());
  second["median_position_error_m"] = nullptr;
  write_eval_report(dir, {fake_summary("graphs/ladder.yaml", 15, 100), second},
                    "ladderflow eval graphs/ladder.yaml graphs/baseline_fpfh.yaml --scenes bench/ --report " + dir);
  for (const auto& picture : ladderflow::cli::eval_report_pictures()) expect_png(dir + "/" + picture);

  const std::string md = read_text(dir + "/report.md");
  for (const auto& picture : ladderflow::cli::eval_report_pictures())
    EXPECT_NE(md.find("](" + picture + ")"), std::string::npos) << picture;
  EXPECT_NE(md.find("ladderflow eval graphs/ladder.yaml graphs/baseline_fpfh.yaml --scenes bench/"), std::string::npos);
  // ladder.yaml: 15 of 20 found, 1 wrong, 3 of 4 rejected, medians, the reference time.
  EXPECT_NE(md.find("| `ladder.yaml` | 75.0% (15/20) | 1 | 75.0% (3/4) | 12.3 mm | 0.46 deg | 100 ms | 1.00 |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("| `baseline_fpfh.yaml` | 25.0% (5/20) | 1 | 75.0% (3/4) | n/a | 0.46 deg | 400 ms | 4.00 |"),
            std::string::npos) << md;
  // Distance bins of 0.5 m: 1.0-1.5 m holds runs 0 and 1, both found by ladder.yaml.
  EXPECT_NE(md.find("| 1.0-1.5 | 100.0% (2/2) | 100.0% (2/2) |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 75-90 |"), std::string::npos) << md;  // view angle bins of 15 deg
  EXPECT_NE(md.find("| 10 | "), std::string::npos) << md;     // noise: the set's two values, in mm
  EXPECT_NE(md.find("| 20 | "), std::string::npos) << md;

  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    ++files;
    EXPECT_NE(entry.path().filename().string()[0], '.') << "temporary left: " << entry.path();
  }
  EXPECT_EQ(files, ladderflow::cli::eval_report_pictures().size() + 1);
}

TEST(EvalReport, OneGraphWithoutSceneFactsOrFinds) {
  const std::string dir = ladderflow::test::temporary_dir("eval_report_one");
  nlohmann::json summary = fake_summary("ladder.yaml", 0, 50);
  for (auto& r : summary["runs"]) {
    r.erase("distance_m");
    r["view_angle_deg"] = NAN;
    r["noise_m"] = nullptr;
    r["found"] = false;
  }
  summary["mean_node_ms"] = nlohmann::json::object();
  write_eval_report(dir, {summary}, "ladderflow eval ladder.yaml --scenes bench/ --report " + dir);
  for (const auto& picture : ladderflow::cli::eval_report_pictures()) expect_png(dir + "/" + picture);
  const std::string md = read_text(dir + "/report.md");
  EXPECT_NE(md.find("20 of the 20 runs with a ladder have no `distance_m`"), std::string::npos) << md;
  EXPECT_NE(md.find("| `ladder.yaml` | 0.0% (0/20) | 0 |"), std::string::npos) << md;
}

TEST(EvalReport, AFolderThatCannotBeMadeIsNamed) {
  const std::string base = ladderflow::test::temporary_dir("eval_report_bad");
  std::ofstream(base + "/file") << "not a folder\n";
  const std::string dir = base + "/file/report";  // even root cannot make a folder in a file
  try {
    write_eval_report(dir, {fake_summary("ladder.yaml", 10, 100)}, "ladderflow eval ...");
    FAIL() << "no error";
  } catch (const ladderflow::Error& e) {
    EXPECT_NE(std::string(e.what()).find(dir), std::string::npos) << e.what();
  }
  EXPECT_THROW(ladderflow::cli::check_report_dir(dir), ladderflow::UsageError);
  EXPECT_THROW(write_eval_report(base + "/ok", {}, "ladderflow eval ..."), ladderflow::UsageError);
}

namespace {

// A truth file for a ladder whose foot is `foot` (floor frame, the sensor
// 1.2 m above the origin) with its model x at heading `yaw_deg`, seen by a
// sensor pitched `pitch_deg` nose down.
nlohmann::json truth_for(const Eigen::Vector2d& foot, double yaw_deg, double pitch_deg, bool record_distance) {
  Eigen::Isometry3d floor_sensor = Eigen::Isometry3d::Identity();
  floor_sensor.translation() = Eigen::Vector3d(0, 0, 1.2);
  floor_sensor.linear() = Eigen::AngleAxisd(pitch_deg * M_PI / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  Eigen::Isometry3d floor_model = Eigen::Isometry3d::Identity();
  floor_model.translation() = Eigen::Vector3d(foot.x(), foot.y(), 0);
  floor_model.linear() = Eigen::AngleAxisd(yaw_deg * M_PI / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix4d T = (floor_sensor.inverse() * floor_model).matrix();
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 4; ++i) rows.push_back({T(i, 0), T(i, 1), T(i, 2), T(i, 3)});
  const Eigen::Vector3d gravity = floor_sensor.linear().transpose() * Eigen::Vector3d(0, 0, -1);
  nlohmann::json ladder{{"T_sensor_model", rows}, {"model", {{"height_m", 3.0}}}};
  if (record_distance) ladder["distance_m"] = foot.norm();
  return {{"name", "hand_made"},
          {"sensor", {{"noise_sigma_m", 0.015}, {"pitch_deg", pitch_deg}}},
          {"gravity_sensor", {gravity.x(), gravity.y(), gravity.z()}},
          {"ladders", {ladder}}};
}

}  // namespace

TEST(EvalSceneFacts, DistanceViewAngleAndNoiseOfAHandMadeTruth) {
  // 3 m ahead and 4 m left: 5 m along the floor (5.14 m from the sensor).
  // Heading 90 deg faces a ladder straight ahead; toward one at atan2(4, 3)
  // = 53.13 deg, heading 143.13 deg faces it, 173.13 deg is 30 deg off.
  const double bearing = std::atan2(4.0, 3.0) * 180 / M_PI;
  for (double pitch : {0.0, 30.0}) {
    for (bool recorded : {false, true}) {
      SCOPED_TRACE(testing::Message() << "pitch " << pitch << ", distance recorded " << recorded);
      auto facts = scene_facts(truth_for({3, 4}, 90 + bearing + 30, pitch, recorded));
      EXPECT_NEAR(facts.at("distance_m").get<double>(), 5.0, 1e-9);
      EXPECT_NEAR(facts.at("view_angle_deg").get<double>(), 30.0, 1e-9);
      EXPECT_DOUBLE_EQ(facts.at("noise_m").get<double>(), 0.015);
      // Seen from behind at 30 deg off the back: folded to 30 too.
      facts = scene_facts(truth_for({3, 4}, 90 + bearing + 180 - 30, pitch, recorded));
      EXPECT_NEAR(facts.at("view_angle_deg").get<double>(), 30.0, 1e-9);
      facts = scene_facts(truth_for({3, 4}, bearing, pitch, recorded));  // the face's normal across the line of sight
      EXPECT_NEAR(facts.at("view_angle_deg").get<double>(), 90.0, 1e-9);
    }
  }
  // The truth's own distance_m is taken as it is.
  auto truth = truth_for({2, 0}, 90, 0, true);
  truth["ladders"][0]["distance_m"] = 2.5;
  EXPECT_DOUBLE_EQ(scene_facts(truth).at("distance_m").get<double>(), 2.5);
  EXPECT_NEAR(scene_facts(truth).at("view_angle_deg").get<double>(), 0.0, 1e-6);  // face on
}

TEST(EvalSceneFacts, NoLadderGivesOnlyTheNoise) {
  auto truth = truth_for({2, 0}, 90, 0, true);
  truth["ladders"] = nlohmann::json::array();
  const auto facts = scene_facts(truth);
  EXPECT_FALSE(facts.contains("distance_m"));
  EXPECT_FALSE(facts.contains("view_angle_deg"));
  EXPECT_DOUBLE_EQ(facts.at("noise_m").get<double>(), 0.015);
  EXPECT_TRUE(scene_facts(nlohmann::json::object()).empty());
  EXPECT_TRUE(scene_facts(nlohmann::json::parse(R"({"ladders": [{"T_sensor_model": "bad"}]})")).empty());
}

TEST(EvalSceneFacts, TheBundledPatternOneTruth) {
  // Written before gravity_sensor: a level sensor, the ladder 2 m ahead facing it.
  std::ifstream in(ladderflow::test::source_dir() + "/data/scans/pattern1.truth.json");
  const auto facts = scene_facts(nlohmann::json::parse(in));
  EXPECT_NEAR(facts.at("distance_m").get<double>(), 2.0, 1e-9);
  EXPECT_NEAR(facts.at("view_angle_deg").get<double>(), 0.0, 1e-6);
  EXPECT_DOUBLE_EQ(facts.at("noise_m").get<double>(), 0.01);
}
