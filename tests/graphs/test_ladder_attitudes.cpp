// graphs/ladder.yaml on the scans a real robot makes: a tilted sensor (no
// gravity given), a 360 deg lidar with the ladder behind it, a sensor
// mounted upside down with gravity given, a ladder half behind a drum, and
// tall fixed ladders seen close up, inside a round tower and on a flat wall
// (cut short by the field of view; box tops taken for no floor), and a free
// ladder seen by a sparse 64-ring lidar, one found only by the rough
// search's runner-up, and one whose floor only the sensor's given height
// shows. Poses are checked
// against the simulator's truth; a wrong pose must never be reported found.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/test_support.hpp"
#include "ladder_geometry.hpp"
#include "laser_scanner.hpp"
#include "ladderflow/single_node.hpp"
#include "pose_metrics.hpp"

using namespace ladderflow;

namespace {

struct Outcome {
  bool found = false;
  eval::PoseError error;
  std::string reason;
  nlohmann::json gravity, origin;
  std::size_t passes = 0;
};

// Simulates `scene_yaml`, writes its scan (and its ladder's model when the
// scene gives one), and runs ladder.yaml on it with `params`.
Outcome run_on_scene(const std::string& scene_yaml, const std::string& name, std::map<std::string, std::string> params = {}) {
  const std::string dir = test::temporary_dir("attitude_" + name);
  std::ofstream(dir + "/scene.yaml") << scene_yaml;
  const sim::Scene scene = sim::load_scene(dir + "/scene.yaml");
  const sim::Scan scan = sim::simulate_scan(scene);
  Params write;
  write.set("path", dir + "/scan.pcd");
  run_single_node(test::registry(), "io.write_cloud", write, {{"in", Value::of(scan.cloud)}});
  params["scene"] = dir + "/scan.pcd";
  if (!scene.ladders.empty()) {
    sim::write_binary_stl(dir + "/model.stl", sim::triangulate(sim::ladder_primitives(scene.ladders[0].spec)));
    params["model"] = dir + "/model.stl";
  }
  const auto graph = validate_graph(parse_graph_file(test::source_dir() + "/graphs/ladder.yaml"), test::registry(), params);
  Executor executor(graph);
  const RunResult result = executor.run();
  Outcome o;
  o.found = result.output(graph, "found").get<bool>();
  o.passes = result.passes.size();
  o.reason = result.output(graph, "reason").get<std::string>();
  o.gravity = nlohmann::json::parse(result.output(graph, "gravity").get<std::string>());
  o.origin = nlohmann::json::parse(result.output(graph, "origin").get<std::string>());
  if (!scan.T_sensor_model.empty())
    o.error = eval::pose_error(result.output(graph, "pose").get<Pose>().matrix, scan.T_sensor_model[0],
                               result.output(graph, "model").get<Model>().symmetries);
  return o;
}

std::string room_with_ladder(const std::string& sensor, const std::string& extra = "") {
  return "name: attitude\nseed: 3\nsensor: " + sensor +
         "\nroom: {x_m: [-3, 5], y_m: [-3, 3], wall_height_m: 3.2}\nobjects:\n"
         "  - {type: drum, center_m: [2.2, 1.6], radius_m: 0.3, height_m: 0.9}\n"
         "  - {type: box, center_m: [3.5, -1.5, 0.4], size_m: [0.6, 0.8, 0.8], yaw_deg: 20}\n" +
         extra + "ladders:\n  - {position_m: [2.5, 0.3], yaw_deg: 100, lean_deg: 5}\n";
}

void expect_right_pose(const Outcome& o, const std::string& what) {
  EXPECT_TRUE(o.found) << what << ": " << o.reason;
  EXPECT_LT(o.error.position_m, 0.05) << what << ": " << o.reason;
  EXPECT_LT(o.error.rotation_deg, 5.0) << what << ": " << o.reason;
}

}  // namespace

// Pitch and roll together, no gravity given: gravity comes from the floor.
TEST(LadderAttitude, EachTiltBinWithGravityEstimated) {
  for (double tilt : {0.0, 10.0, 20.0, 30.0, 40.0}) {
    const double pitch = tilt * 0.8, roll = -tilt * 0.6;  // about `tilt` from level
    char sensor[160];
    std::snprintf(sensor, sizeof(sensor), "{height_m: 1.1, pitch_deg: %.1f, roll_deg: %.1f, yaw_deg: 15}", pitch, roll);
    const Outcome o = run_on_scene(room_with_ladder(sensor), "tilt_" + std::to_string(static_cast<int>(tilt)));
    expect_right_pose(o, "tilt " + std::to_string(tilt));
    EXPECT_EQ(o.gravity["source"], "floor") << o.gravity.dump();
  }
}

// A 360 deg lidar: the ladder is behind the sensor.
TEST(LadderAttitude, LadderBehindASpinningLidar) {
  const Outcome o = run_on_scene(
      "name: behind\nseed: 4\nsensor: {type: spinning_lidar, rings: 128, vertical_fov_deg: 90, columns: 2048, height_m: 1.0}\n"
      "room: {x_m: [-5, 3], y_m: [-3, 3], wall_height_m: 3.2}\nobjects: []\n"
      "ladders:\n  - {position_m: [-2.2, -0.4], yaw_deg: -80, lean_deg: 10}\n",
      "behind");
  expect_right_pose(o, "behind");
}

// Mounted upside down (roll 180): with gravity given, any attitude.
TEST(LadderAttitude, UpsideDownWithGravityGiven) {
  const Outcome o = run_on_scene(room_with_ladder("{height_m: 1.3, roll_deg: 180}"), "upside_down", {{"gravity", "[0, 0, 1]"}});
  expect_right_pose(o, "upside down");
  EXPECT_EQ(o.gravity["source"].get<std::string>().rfind("given", 0), 0u) << o.gravity.dump();
}

// A drum in front hides the lower part of the ladder: judged on the rest.
TEST(LadderAttitude, LadderHalfBehindADrum) {
  const Outcome o = run_on_scene(room_with_ladder("{height_m: 1.2}", "  - {type: drum, center_m: [1.6, 0.2], radius_m: 0.35, height_m: 1.2}\n"),
                                 "occluded");
  expect_right_pose(o, "behind a drum");
  EXPECT_NE(o.reason.find("behind nearer returns"), std::string::npos) << o.reason;
}

// A 6 m fixed ladder on the curved wall of a tower, 0.8 m away: the lidar
// sees its lower 2.2 m.
TEST(LadderAttitude, FixedLadderOnACurvedWallSeenInPart) {
  const Outcome o = run_on_scene(
      "name: tower\nseed: 5\nsensor: {type: spinning_lidar, rings: 64, vertical_fov_deg: 90, columns: 2048, height_m: 1.0, pitch_deg: 8}\n"
      "room: {shape: round, radius_m: 1.8, height_m: 8}\nobjects: []\n"
      "ladders:\n  - {position_m: [1.0, 0.2], mounting: fixed, wall: round, standoff_m: 0.17, model: {height_m: 6.0}}\n",
      "tower");
  expect_right_pose(o, "tower");
}

// The same tower, the lidar's field of view 45 deg and the ladder 0.7 m
// away: 1.3 m of it is in view, neither end of the rails and no floor.
// The round wall is taken away and the ladder found, its rails and rungs
// where they are; the origin along the rails is said to be ambiguous by the
// rung pitch, its foot put under the scan's lowest returns, and it is off
// by whole pitches only.
TEST(LadderAttitude, FixedLadderCloseUpInATowerWithNoFloorInView) {
  const Outcome o = run_on_scene(
      "name: tower45\nseed: 6\nsensor: {type: spinning_lidar, rings: 128, vertical_fov_deg: 45, columns: 2048, height_m: 1.2}\n"
      "room: {shape: round, radius_m: 1.8, height_m: 8}\nobjects: []\n"
      "ladders:\n  - {position_m: [0.9, 0.2], mounting: fixed, wall: round, standoff_m: 0.17, model: {height_m: 6.0}}\n",
      "tower45");
  ASSERT_TRUE(o.found) << o.reason;
  EXPECT_LT(o.error.rotation_deg, 5.0) << o.reason;
  EXPECT_EQ(o.origin["along_rails"], "ambiguous") << o.origin.dump();
  EXPECT_EQ(o.origin["origin_from"], "lowest returns") << o.origin.dump();
  const double step = o.origin["step_m"].get<double>();
  EXPECT_NEAR(step, 0.3, 0.01);
  // The fixed ladder is upright: the error along the rails is the sensor's z part.
  const double along = o.error.position_xyz_m.z();
  EXPECT_NEAR(along, step * std::round(along / step), 0.03) << along;
  EXPECT_LT(std::hypot(o.error.position_xyz_m.x(), o.error.position_xyz_m.y()), 0.03);
}

// 0.7 m from a fixed ladder on a flat wall, a 45 deg field of view shows
// 0.7 m of it; the floor is in view farther off: the ladder stands on it.
TEST(LadderAttitude, FixedLadderCloseUpOnAFlatWallStandsOnTheFloor) {
  const Outcome o = run_on_scene(
      "name: flat45\nseed: 7\nsensor: {type: spinning_lidar, rings: 64, vertical_fov_deg: 45, columns: 2048, height_m: 1.2, yaw_deg: 90}\n"
      "room: {x_m: [-3, 3.5], y_m: [-2.5, 4.5], wall_height_m: 5.0}\n"
      "objects:\n  - {type: drum, center_m: [1.5, 3.0], radius_m: 0.25, height_m: 0.9}\n"
      "ladders:\n  - {position_m: [-0.1, 0.7], mounting: fixed, wall: flat, standoff_m: 0.18, yaw_deg: -150, wall_width_m: 2.0, "
      "model: {height_m: 4.5}}\n",
      "flat45");
  expect_right_pose(o, "flat wall, 45 deg");
  EXPECT_EQ(o.origin["along_rails"], "ambiguous") << o.origin.dump();
  EXPECT_EQ(o.origin["origin_from"], "floor") << o.origin.dump();
}

// A gravity in the graph file itself: a list default travels as the text
// the node reads, as --param gravity=[...] would give it.
TEST(LadderAttitude, GravityAsAListDefaultInTheGraph) {
  const std::string dir = test::temporary_dir("attitude_list_default");
  std::ifstream in(test::source_dir() + "/graphs/ladder.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string from = "gravity: {default: auto,";
  ASSERT_NE(text.find(from), std::string::npos);
  text.replace(text.find(from), from.size(), "gravity: {default: [0, 0, -9.81],");
  const std::size_t at = text.find("${graph_dir}");
  for (std::size_t p; (p = text.find("${graph_dir}")) != std::string::npos;) text.replace(p, 12, test::source_dir() + "/graphs");
  ASSERT_NE(at, std::string::npos);
  std::ofstream(dir + "/imu.yaml") << text;
  const auto graph = validate_graph(parse_graph_file(dir + "/imu.yaml"), test::registry(), {});
  EXPECT_EQ(graph.params.at("gravity"), "[0, 0, -9.81]");
  Executor executor(graph);
  const RunResult result = executor.run();
  const auto gravity = nlohmann::json::parse(result.output(graph, "gravity").get<std::string>());
  EXPECT_EQ(gravity["source"].get<std::string>().rfind("given", 0), 0u) << gravity.dump();
  EXPECT_TRUE(result.output(graph, "found").get<bool>()) << result.output(graph, "reason").get<std::string>();
}

TEST(LadderAttitude, AGravityThatIsNoDirectionIsAGraphError) {
  const auto result = test::run_cli("run '" + test::source_dir() + "/graphs/ladder.yaml' --param gravity=0,0,0");
  EXPECT_EQ(result.status, 2) << result.output;
  EXPECT_NE(result.output.find("ladder.yaml:"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("node 'level': gravity must be auto or a direction [x, y, z] (not all zero), not '0,0,0'"),
            std::string::npos)
      << result.output;
}

// 0.9 m from a fixed ladder, a 45 deg lidar 0.55 m up sees 0.75 m of it:
// shorter than any ladder, but cut by the field of view, so a candidate
// still; the floor is in view and the foot stands on it.
TEST(LadderAttitude, AFixedLadderCutShortByTheFieldOfViewIsFound) {
  const Outcome o = run_on_scene(
      "name: cut\nseed: 11\nsensor: {type: spinning_lidar, rings: 128, vertical_fov_deg: 45, columns: 2048, height_m: 0.55, yaw_deg: -150,"
      " noise_sigma_m: 0.01}\nroom: {x_m: [-2.4, 1.9], y_m: [-2.5, 2.7], wall_height_m: 6.0}\nobjects:\n"
      "  - {type: drum, center_m: [0.08, 1.9], radius_m: 0.3, height_m: 0.6}\n"
      "  - {type: box, center_m: [0.77, -1.87, 0.52], size_m: [0.8, 0.97, 1.04], yaw_deg: 14}\n"
      "ladders:\n  - {position_m: [0.0, -0.92], mounting: fixed, wall: flat, standoff_m: 0.19, yaw_deg: 22.5, wall_width_m: 2.8,"
      " model: {height_m: 5.5}}\n",
      "cut");
  expect_right_pose(o, "cut by the field of view");
  EXPECT_EQ(o.origin["fit_down"], "under the floor") << o.origin.dump();
}

// In a tower whose floor is out of view, the tops of boxes and drums are
// level planes with the wall's lower returns under them: not the floor,
// so the ladder is not stood on them (it was, 0.8 m up, reported found).
TEST(LadderAttitude, BoxTopsInATowerAreNotItsFloor) {
  const Outcome o = run_on_scene(
      "name: tops\nseed: 12\nsensor: {type: spinning_lidar, rings: 128, vertical_fov_deg: 45, columns: 2048, height_m: 1.15, yaw_deg: 44,"
      " noise_sigma_m: 0.006}\nroom: {shape: round, center_m: [-0.68, 0.73], radius_m: 2.07, height_m: 7.7}\nobjects:\n"
      "  - {type: box, center_m: [-0.38, 1.67, 0.28], size_m: [0.86, 0.93, 0.57], yaw_deg: 17}\n"
      "  - {type: drum, center_m: [-1.76, 0.88], radius_m: 0.34, height_m: 0.84}\n"
      "  - {type: drum, center_m: [-1.49, 1.34], radius_m: 0.25, height_m: 0.77}\n"
      "  - {type: box, center_m: [-0.02, 2.11, 0.25], size_m: [0.93, 0.49, 0.49], yaw_deg: 73}\n"
      "ladders:\n  - {position_m: [0.34, -0.85], mounting: fixed, wall: round, standoff_m: 0.15, model: {height_m: 4.26}}\n",
      "tops");
  EXPECT_FALSE(o.gravity.contains("sensor_above_floor_m")) << o.gravity.dump();
  if (o.found) {  // found, it must be right but for whole pitches, and say so
    EXPECT_LT(o.error.rotation_deg, 5.0) << o.reason;
    EXPECT_EQ(o.origin["along_rails"], "ambiguous") << o.origin.dump();
    const double pitches = o.error.position_m / 0.3;
    EXPECT_LT(std::abs(pitches - std::round(pitches)), 0.17) << o.reason;
  }
}

// A 64-ring lidar with a 90 deg field of view has its rings 1.4 deg apart:
// 7 cm at 3 m, where a free-standing ladder is a few hundred points, one
// row of them per ring. The candidate filters must keep its rows together.
TEST(LadderAttitude, AFreeLadderThreeMetresFromASparseLidar) {
  const Outcome o = run_on_scene(
      "name: sparse\nseed: 11\nsensor: {type: spinning_lidar, rings: 64, vertical_fov_deg: 90, columns: 2048, height_m: 1.1, yaw_deg: 10}\n"
      "room: {x_m: [-4, 7], y_m: [-4, 4], wall_height_m: 3.5}\n"
      "objects:\n  - {type: drum, center_m: [2.0, -1.5], radius_m: 0.3, height_m: 0.9}\n"
      "ladders:\n  - {position_m: [3.0, 0.6], yaw_deg: 95, lean_deg: 8}\n",
      "sparse");
  expect_right_pose(o, "64 rings, 3 m");
}

// A fixed ladder on a flat wall 1 m away, from a 64-ring lidar pitched 30
// deg down and rolled 12 deg: the rough search's best hypothesis (2.8 m
// away) is not confirmed, and pass 3 finds the ladder from the runner-up.
TEST(LadderAttitude, ALadderFoundFromTheRunnerUpHypothesis) {
  const Outcome o = run_on_scene(
      "name: runner_up\nseed: 815860\n"
      "sensor: {type: spinning_lidar, height_m: 0.519, roll_deg: -11.832, pitch_deg: -30.309, yaw_deg: 9.906, "
      "noise_sigma_m: 0.013, rings: 64, vertical_fov_deg: 90, columns: 1024}\n"
      "room: {x_m: [-2.836, 2.96], y_m: [-1.86, 2.52], wall_height_m: 5.728}\n"
      "objects:\n"
      "  - {type: drum, center_m: [-1.452, 2.1], radius_m: 0.259, height_m: 0.679}\n"
      "  - {type: pipe, from_m: [-1.127, 0.016, 2.168], to_m: [0.141, 2.426, 2.168], radius_m: 0.072}\n"
      "  - {type: pipe, from_m: [1.95, -0.964, 2.12], to_m: [2.226, 0.62, 2.12], radius_m: 0.057}\n"
      "ladders:\n  - {position_m: [-0.992, 0.103], mounting: fixed, wall: flat, standoff_m: 0.173, yaw_deg: -127.569, "
      "wall_width_m: 3.79, model: {height_m: 5.228}}\n",
      "runner_up");
  expect_right_pose(o, "runner-up");
  EXPECT_EQ(o.passes, 3u) << "found before the runner-up was tried: the test no longer shows it";
}

// No ladder: a drum 2 m away, seen by a 128-ring lidar pitched 25 deg and
// rolled 18 deg, with 1.4 cm of range noise. A plane through the drum
// (whose cluster is too thick for a ladder and is split along its planes)
// leaves a strip of its front that looks like a short view of a ladder's
// face, with the rest of the drum bulging in front of it. It must not be
// reported found.
TEST(LadderAttitude, ADrumIsNoLadderToANoisyTiltedLidar) {
  const Outcome o = run_on_scene(
      "name: drum\nseed: 823654\n"
      "sensor: {type: spinning_lidar, height_m: 0.908, roll_deg: 18.265, pitch_deg: 25.173, yaw_deg: -0.802, "
      "noise_sigma_m: 0.014, rings: 128, vertical_fov_deg: 45, columns: 2048}\n"
      "room: {x_m: [-2.71, 3.496], y_m: [-1.516, 2.497], wall_height_m: 5.431}\n"
      "objects:\n"
      "  - {type: box, center_m: [-0.493, 1.005, 0.409], size_m: [0.569, 0.659, 0.819], yaw_deg: 137.405}\n"
      "  - {type: pipe, from_m: [3.255, -0.845, 1.069], to_m: [3.024, 0.501, 1.069], radius_m: 0.095}\n"
      "  - {type: box, center_m: [2.634, 1.211, 0.157], size_m: [0.472, 0.315, 0.314], yaw_deg: 155.434}\n"
      "  - {type: drum, center_m: [1.978, -0.437], radius_m: 0.26, height_m: 0.695}\n"
      "ladders: []\n",
      "drum");
  EXPECT_FALSE(o.found) << o.reason;
}

// A free ladder 3 m away, leaning 18 deg, from a 64-ring lidar with a
// 90 deg field of view and 2.6 cm of range noise: its rings 7.5 cm apart
// there. The pose is right, and a third of the model lies 3 to 5 cm from
// every beam; counted as expected, those left it at 43% of the 50% it
// needs. Judged on where beams passed within 3 cm, it is confirmed.
TEST(LadderAttitude, AFreeLadderBetweenASparseLidarsRingsIsConfirmed) {
  const Outcome o = run_on_scene(
      "name: rings\nseed: 815713\n"
      "sensor: {type: spinning_lidar, height_m: 0.525, roll_deg: 0.138, pitch_deg: 8.135, yaw_deg: 59.376, "
      "noise_sigma_m: 0.026, rings: 64, vertical_fov_deg: 90, columns: 2048}\n"
      "room: {x_m: [-1.668, 4.619], y_m: [-4.965, 2.486], wall_height_m: 3.801}\n"
      "objects:\n"
      "  - {type: drum, center_m: [1.11, -2.184], radius_m: 0.314, height_m: 0.832}\n"
      "  - {type: drum, center_m: [0.611, 1.832], radius_m: 0.29, height_m: 0.639}\n"
      "  - {type: drum, center_m: [0.925, -1.376], radius_m: 0.231, height_m: 0.906}\n"
      "  - {type: pipe, from_m: [1.563, -1.98, 1.052], to_m: [-0.788, -1.612, 1.052], radius_m: 0.091}\n"
      "  - {type: pipe, from_m: [1.763, -1.954, 1.941], to_m: [0.908, 0.116, 1.941], radius_m: 0.056}\n"
      "  - {type: drum, center_m: [-1.132, -3.5], radius_m: 0.253, height_m: 0.813}\n"
      "ladders:\n  - {position_m: [2.095, -2.214], yaw_deg: 87.24, lean_deg: 17.941}\n",
      "rings");
  expect_right_pose(o, "between the rings");
}

// A fixed ladder 0.9 m away on a flat wall, from a 64-ring lidar rolled
// 29 deg, with 2.6 cm of range noise: ICP leaves the lean of its short
// view 1.3 deg off, and the origin on the floor 1.7 m below the view moved
// with it (4.2 cm off). By the wall behind it the ladder stands upright,
// and the level frame's up is better than that lean.
TEST(LadderAttitude, AFixedLadderSeenCloseStandsUprightByItsWall) {
  const Outcome o = run_on_scene(
      "name: upright\nseed: 823684\n"
      "sensor: {type: spinning_lidar, height_m: 1.561, roll_deg: 29.245, pitch_deg: -8.715, yaw_deg: -10.745, "
      "noise_sigma_m: 0.026, rings: 64, vertical_fov_deg: 45, columns: 1024}\n"
      "room: {x_m: [-2.459, 2.229], y_m: [-2.152, 3.414], wall_height_m: 3.616}\n"
      "objects: []\n"
      "ladders:\n  - {position_m: [0.479, 0.805], mounting: fixed, wall: flat, standoff_m: 0.177, yaw_deg: 131.685, "
      "wall_width_m: 3.651, model: {height_m: 3.116}}\n",
      "upright");
  expect_right_pose(o, "by its wall");
  EXPECT_LT(o.error.position_m, 0.015) << o.reason;
}

// A fixed ladder on a tower's wall 0.8 m away, from a 32-ring lidar 1.4 m
// up, its field of view ending 0.8 m above the floor: nothing in the scan
// says which rung is which. With gravity given the pose is one pitch too
// high, and the result says its origin along the rails is ambiguous; with
// the sensor's height given too (a TF tree has it), the floor decides.
TEST(LadderAttitude, AGivenSensorHeightPutsAFixedLadderOnTheFloorOutOfView) {
  const std::string scene =
      "name: height\nseed: 815674\n"
      "sensor: {type: spinning_lidar, height_m: 1.403, roll_deg: -16.062, pitch_deg: -7.714, yaw_deg: 86.207, "
      "noise_sigma_m: 0.005, rings: 32, vertical_fov_deg: 45, columns: 1024}\n"
      "room: {shape: round, center_m: [1.784, 0.293], radius_m: 2.714, height_m: 5.174}\n"
      "objects:\n"
      "  - {type: box, center_m: [2.44, 1.713, 0.301], size_m: [0.727, 0.374, 0.602], yaw_deg: 80.249}\n"
      "  - {type: box, center_m: [1.873, -1.502, 0.484], size_m: [0.578, 0.601, 0.968], yaw_deg: 132.145}\n"
      "  - {type: pipe, from_m: [0.504, -0.256, 0.671], to_m: [1.045, 1.581, 0.671], radius_m: 0.089}\n"
      "ladders:\n  - {position_m: [-0.722, 0.314], mounting: fixed, wall: round, standoff_m: 0.171, model: {height_m: 3.303}}\n";
  const std::string gravity = "[-0.134228324, 0.274173568, -0.952266565]";  // the scene's, in the sensor frame
  const Outcome unsure = run_on_scene(scene, "height_unknown", {{"gravity", gravity}});
  if (unsure.found && unsure.error.position_m >= 0.05) {
    EXPECT_EQ(unsure.origin["along_rails"], "ambiguous") << unsure.origin.dump();
  }
  const Outcome sure = run_on_scene(scene, "height_given", {{"gravity", gravity}, {"sensor_height", "1.403"}});
  expect_right_pose(sure, "sensor height given");
  EXPECT_EQ(sure.origin["origin_from"], "floor") << sure.origin.dump();
  EXPECT_EQ(sure.gravity["floor_from"], "sensor_height") << sure.gravity.dump();
}

// A fixed ladder 5.3 m tall on a flat wall 0.95 m away, from a 32-ring
// lidar with a 45 deg field of view: 0.9 m of it in view, the floor out
// of view. With no floor known the fine fit first slides along the rails
// into the rungs' phase; judged on the whole visible model, how the rings
// crossed the rails put it 10 cm off the rungs and the holes filled
// (refused, 1.0 m off). Judged on the rungs alone it is found, its rungs
// where they are, and its origin along the rails said to be ambiguous.
TEST(LadderAttitude, ATallFixedLadderSeenCloseFindsItsRungsPhase) {
  const Outcome o = run_on_scene(
      "name: phase\nseed: 815907\n"
      "sensor: {type: spinning_lidar, height_m: 1.433, roll_deg: -0.666, pitch_deg: 0.736, yaw_deg: 178.281, "
      "noise_sigma_m: 0.008, rings: 32, vertical_fov_deg: 45, columns: 1024}\n"
      "room: {x_m: [-2.395, 1.981], y_m: [-2.798, 3.029], wall_height_m: 5.816}\n"
      "objects:\n"
      "  - {type: pipe, from_m: [0.786, 0.303, 2.03], to_m: [1.32, 2.187, 2.03], radius_m: 0.056}\n"
      "  - {type: drum, center_m: [-0.239, 1.258], radius_m: 0.241, height_m: 0.864}\n"
      "  - {type: pipe, from_m: [-0.999, -1.913, 0.743], to_m: [-2.128, -1.085, 0.743], radius_m: 0.078}\n"
      "  - {type: drum, center_m: [0.793, 2.421], radius_m: 0.343, height_m: 0.938}\n"
      "  - {type: drum, center_m: [-1.811, -2.466], radius_m: 0.342, height_m: 0.796}\n"
      "ladders:\n  - {position_m: [-0.247, -0.915], mounting: fixed, wall: flat, standoff_m: 0.178, yaw_deg: -46.654, "
      "wall_width_m: 2.763, model: {height_m: 5.316}}\n",
      "phase");
  expect_right_pose(o, "in the rungs' phase");
  EXPECT_EQ(o.origin["along_rails"], "ambiguous") << o.origin.dump();
}
