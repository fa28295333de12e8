// Sequences of scans for tracking: the sensor's walk, turn and sway from
// frame to frame, the frames' names and seeds, the `sequence:` block's
// errors, and the random sequences (a walk up to a ladder, some looking
// away from it).
#include <gtest/gtest.h>

#include <algorithm>

#include "laser_scanner.hpp"
#include "random_scenes.hpp"
#include "sequence.hpp"

using namespace ladderflow;
using namespace ladderflow::sim;

namespace {

double rad(double deg) { return deg * M_PI / 180.0; }

// A coarse line scanner (a few thousand beams) in a room, a ladder 5 m
// ahead: fast to scan every frame.
const std::string kRoom =
    "name: walk\nseed: 3\n"
    "room: {x_m: [-2, 8], y_m: [-4, 4], wall_height_m: 3.2}\n"
    "ladders: [{position_m: [5, 0.5], yaw_deg: 90}]\n";
const std::string kCoarse = "sensor: {height_m: 1.2, pitch_deg: 4, roll_deg: -2, spin_step_deg: 6, beam_step_deg: 1}\n";

// The pose a frame's sensor must have, written out here from the docs'
// definition rather than taken from the simulator.
Eigen::Isometry3d expected_floor_sensor(double x, double y, double height, double yaw_deg, double pitch_deg,
                                        double roll_deg) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x, y, height);
  T.linear() = (Eigen::AngleAxisd(rad(yaw_deg), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rad(pitch_deg), Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(rad(roll_deg), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

// Points on every solid of the ladder (box corners, points round each
// cylinder's end caps), floor frame.
std::vector<Eigen::Vector3d> ladder_outline(const LadderPlacement& ladder) {
  std::vector<Eigen::Vector3d> points;
  const Eigen::Isometry3d T = ladder.floor_model();
  for (const auto& part : ladder_primitives(ladder.spec)) {
    if (part.kind == Primitive::Kind::Box) {
      for (int c = 0; c < 8; ++c)
        points.push_back(T * part.pose *
                         Eigen::Vector3d((c & 1 ? 1 : -1) * part.half_size.x(), (c & 2 ? 1 : -1) * part.half_size.y(),
                                         (c & 4 ? 1 : -1) * part.half_size.z()));
    } else {
      for (int end : {-1, 1})
        for (int a = 0; a < 8; ++a)
          points.push_back(T * part.pose *
                           Eigen::Vector3d(part.radius * std::cos(a * M_PI / 4), part.radius * std::sin(a * M_PI / 4),
                                           end * part.half_length));
    }
  }
  return points;
}

// Distance from p to the surface of a box or finite cylinder (0 inside).
double distance_to(const Primitive& part, const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = part.pose.inverse() * p;
  if (part.kind == Primitive::Kind::Box) return (q.cwiseAbs() - part.half_size).cwiseMax(0.0).norm();
  const double radial = std::max(0.0, std::hypot(q.x(), q.y()) - part.radius);
  const double along = std::max(0.0, std::abs(q.z()) - part.half_length);
  return std::hypot(radial, along);
}

std::size_t points_on_ladder(const Scan& scan) {
  return static_cast<std::size_t>(std::count(scan.object.begin(), scan.object.end(), scan.ladder_object[0]));
}

}  // namespace

TEST(Sequence, TruthPosesFollowTheWalkToItsEndTheTurnAndTheSway) {
  const Scene scene = parse_scene(kRoom + kCoarse +
                                      "sequence:\n  rate_hz: 10\n  frames: 21\n  walk: {end_m: [3, -0.4]}\n"
                                      "  turn: {end_yaw_deg: 30}\n"
                                      "  sway: {pitch_deg: 2, pitch_hz: 1.8, roll_deg: 3, roll_hz: 0.9, bob_m: 0.02, bob_hz: 1.8}\n",
                                  "walk.yaml");
  ASSERT_TRUE(scene.sequence);
  double pitch_reach = 0, roll_reach = 0, bob_reach = 0;
  for (int k = 0; k < 21; ++k) {
    const Scene frame = sequence_frame(scene, k);
    const double t = k / 10.0, along = t / 2.0;  // the last frame is at 2 s
    const SensorSpec& s = frame.sensor;
    EXPECT_NEAR(s.x_m, 3 * along, 1e-12) << k;
    EXPECT_NEAR(s.y_m, -0.4 * along, 1e-12) << k;
    EXPECT_NEAR(s.yaw_deg, 30 * along, 1e-12) << k;
    // The sway stays within its amplitude about the start's attitude.
    EXPECT_LE(std::abs(s.pitch_deg - 4), 2 + 1e-12) << k;
    EXPECT_LE(std::abs(s.roll_deg + 2), 3 + 1e-12) << k;
    EXPECT_LE(std::abs(s.height_m - 1.2), 0.02 + 1e-12) << k;
    EXPECT_NEAR(s.pitch_deg, 4 + 2 * std::sin(2 * M_PI * 1.8 * t), 1e-12) << k;
    pitch_reach = std::max(pitch_reach, std::abs(s.pitch_deg - 4));
    roll_reach = std::max(roll_reach, std::abs(s.roll_deg + 2));
    bob_reach = std::max(bob_reach, std::abs(s.height_m - 1.2));
    // What the scan's truth says of the ladder follows from that pose.
    const Scan scan = simulate_scan(frame);
    const Eigen::Isometry3d floor_sensor =
        expected_floor_sensor(s.x_m, s.y_m, s.height_m, s.yaw_deg, s.pitch_deg, s.roll_deg);
    const Eigen::Matrix4d truth = (floor_sensor.inverse() * scene.ladders[0].floor_model()).matrix();
    EXPECT_TRUE(scan.T_sensor_model[0].isApprox(truth, 1e-12)) << k;
    EXPECT_GT(points_on_ladder(scan), 20u) << k;
  }
  // ... and uses most of it (sampled at 10 Hz, the sines miss their peaks a little).
  EXPECT_GT(pitch_reach, 0.9 * 2);
  EXPECT_GT(roll_reach, 0.9 * 3);
  EXPECT_GT(bob_reach, 0.9 * 0.02);
  // The last frame is at the walk's end, turned to its end yaw.
  const Scene last = sequence_frame(scene, 20);
  EXPECT_NEAR(last.sensor.x_m, 3, 1e-12);
  EXPECT_NEAR(last.sensor.yaw_deg, 30, 1e-12);
  EXPECT_NEAR(last.floor_sensor().translation().y(), -0.4, 1e-12);
}

TEST(Sequence, SpeedHeadingAndYawRate) {
  const Scene scene = parse_scene(
      kRoom + "sensor: {yaw_deg: 10}\nsequence: {frames: 11, walk: {speed_m_s: 0.8, heading_deg: 30}, "
              "turn: {yaw_rate_deg_s: -20}}\n",
      "speed.yaml");
  for (int k = 0; k < 11; ++k) {
    const double t = k / 10.0;
    const SensorSpec s = sequence_sensor(scene, t);
    EXPECT_NEAR(s.x_m, 0.8 * t * std::cos(rad(30)), 1e-12) << k;
    EXPECT_NEAR(s.y_m, 0.8 * t * std::sin(rad(30)), 1e-12) << k;
    EXPECT_NEAR(s.yaw_deg, 10 - 20 * t, 1e-12) << k;
    EXPECT_EQ(s.pitch_deg, 0.0);
    EXPECT_EQ(s.height_m, 1.2);
  }
  // Without a heading the sensor walks where it looked at the start.
  const Scene ahead = parse_scene(kRoom + "sensor: {yaw_deg: 45}\nsequence: {walk: {speed_m_s: 1}}\n", "ahead.yaml");
  const SensorSpec s = sequence_sensor(ahead, 2.0);
  EXPECT_NEAR(s.x_m, 2 * std::cos(rad(45)), 1e-12);
  EXPECT_NEAR(s.y_m, 2 * std::sin(rad(45)), 1e-12);
  EXPECT_EQ(s.yaw_deg, 45.0);
  EXPECT_EQ(ahead.sequence->frames, 30);  // the defaults: 30 frames at 10 Hz
  EXPECT_EQ(ahead.sequence->rate_hz, 10.0);
}

TEST(Sequence, LookAwayTurnsAwayHoldsAndTurnsBack) {
  const Scene scene = parse_scene(
      kRoom + "sequence: {frames: 40, turn: {away_deg: -170, away_start_s: 0.5, away_turn_s: 0.6, away_hold_s: 0.4}}\n",
      "away.yaml");
  EXPECT_EQ(sequence_sensor(scene, 0.5).yaw_deg, 0.0);
  EXPECT_NEAR(sequence_sensor(scene, 0.8).yaw_deg, -85, 1e-9);  // halfway through the turn away
  for (double t : {1.1, 1.3, 1.5}) EXPECT_EQ(sequence_sensor(scene, t).yaw_deg, -170.0) << t;
  EXPECT_NEAR(sequence_sensor(scene, 1.8).yaw_deg, -85, 1e-9);
  EXPECT_EQ(sequence_sensor(scene, 2.1).yaw_deg, 0.0);
  double previous = 0;
  for (int k = 5; k <= 11; ++k) {  // the turn away never turns back on the way
    const double yaw = sequence_sensor(scene, k / 10.0).yaw_deg;
    EXPECT_LE(yaw, previous) << k;
    previous = yaw;
  }
}

TEST(Sequence, FirstFrameIsTheScenesOwnScanAndEachFrameHasItsOwnNoise) {
  const std::string sequence = "sequence: {frames: 3, walk: {end_m: [0.5, 0]}, sway: {pitch_deg: 2, pitch_hz: 2}}\n";
  const Scene scene = parse_scene(kRoom + kCoarse + sequence, "walk.yaml");
  const Scan alone = simulate_scan(parse_scene(kRoom + kCoarse, "walk.yaml"));
  const Scene first = sequence_frame(scene, 0);
  EXPECT_EQ(first.seed, scene.seed);
  EXPECT_EQ(simulate_scan(first).cloud.points, alone.cloud.points);
  EXPECT_EQ(first.name, "walk_f000");
  EXPECT_FALSE(first.sequence);
  // The same frame twice: the same scan. Another frame, another seed.
  EXPECT_EQ(simulate_scan(sequence_frame(scene, 2)).cloud.points, simulate_scan(sequence_frame(scene, 2)).cloud.points);
  std::vector<std::uint64_t> seeds;
  for (std::uint64_t seed : {1u, 2u, 3u})
    for (int k = 0; k < 50; ++k) seeds.push_back(frame_seed(seed, k));
  std::sort(seeds.begin(), seeds.end());
  EXPECT_EQ(std::unique(seeds.begin(), seeds.end()), seeds.end());
  // A still sensor's frames differ by their noise alone.
  const Scene still = parse_scene(kRoom + kCoarse + "sequence: {frames: 2}\n", "still.yaml");
  const Scan a = simulate_scan(sequence_frame(still, 0)), b = simulate_scan(sequence_frame(still, 1));
  EXPECT_NE(a.cloud.points, b.cloud.points);
  EXPECT_EQ(a.T_sensor_model[0], b.T_sensor_model[0]);
}

TEST(Sequence, FrameNamesSortInTimeOrder) {
  for (int frames : {1, 12, 1000, 1001, 10000}) {
    std::vector<std::string> names;
    for (int k = 0; k < frames; ++k) names.push_back(frame_name("seq", k, frames));
    std::vector<std::string> sorted = names;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(sorted, names) << frames;
    // The same width for every frame of a sequence (3 digits at least).
    EXPECT_EQ(names.front().size(), names.back().size()) << frames;
  }
  EXPECT_EQ(frame_name("walk", 7, 30), "walk_f007");
  EXPECT_EQ(frame_name("walk", 7, 1001), "walk_f0007");
  // File names too: a frame's truth after the one before it.
  EXPECT_LT(frame_name("walk", 9, 30) + ".truth.json", frame_name("walk", 10, 30) + ".truth.json");
}

TEST(Sequence, BadSequenceFieldsNameFileLineAndColumn) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"sequence: [10, 30]\n", "s.yaml:1:11: sequence must be a map"},
      {"sequence: {rate: 10}\n", "s.yaml:1:12: unknown key 'rate' in sequence (expected rate_hz, frames, walk, turn, sway)"},
      {"sequence: {rate_hz: 0}\n", "s.yaml:1:21: rate_hz must be positive"},
      {"sequence: {rate_hz: fast}\n", "s.yaml:1:21: rate_hz must be a number, not 'fast'"},
      {"sequence: {frames: 2.5}\n", "s.yaml:1:20: frames must be a whole number from 1 to 10000"},
      {"sequence:\n  frames: 0\n", "s.yaml:2:11: frames must be a whole number from 1 to 10000"},
      {"sequence: {walk: {end_m: [1, 2, 3]}}\n", "s.yaml:1:26: end_m must be a list of 2 numbers"},
      {"sequence: {walk: {end_m: [1, 2], speed_m_s: 1}}\n",
       "s.yaml:1:45: give the walk either end_m or speed_m_s (with heading_deg), not both"},
      {"sequence: {walk: {heading_deg: 10}}\n", "s.yaml:1:32: heading_deg is the direction of speed_m_s: give speed_m_s too"},
      {"sequence: {walk: {speed_m_s: -1}}\n", "s.yaml:1:30: speed_m_s must not be negative"},
      {"sequence: {walk: {speed: 1}}\n", "s.yaml:1:19: unknown key 'speed' in the walk (expected end_m, speed_m_s, heading_deg)"},
      {"sequence:\n  turn: {yaw_rate_deg_s: 5, end_yaw_deg: 20}\n",
       "s.yaml:2:42: give the turn either yaw_rate_deg_s or end_yaw_deg, not both"},
      {"sequence: {turn: {yaw_rate: 5}}\n", "s.yaml:1:19: unknown key 'yaw_rate' in the turn"},
      {"sequence: {turn: {away_hold_s: 0.5}}\n", "s.yaml:1:32: away_hold_s times a look away: give away_deg too"},
      {"sequence: {turn: {away_deg: 180, away_turn_s: 0}}\n", "s.yaml:1:47: away_turn_s must be positive"},
      {"sequence: {turn: {away_deg: 400}}\n", "s.yaml:1:29: away_deg must be from -360 to 360"},
      {"sequence: {sway: {pitch_deg: 2}}\n", "s.yaml:1:30: pitch_deg needs pitch_hz (a sway's frequency)"},
      {"sequence: {sway: {roll_deg: -1, roll_hz: 1}}\n", "s.yaml:1:29: roll_deg must not be negative"},
      {"sequence: {sway: {pitch_deg: 50, pitch_hz: 1}}\n", "s.yaml:1:30: the sway's pitch_deg must be at most 45"},
      {"sensor: {height_m: 0.5}\nsequence: {sway: {bob_m: 0.5, bob_hz: 2}}\n",
       "s.yaml:2:26: bob_m must be less than the sensor's height_m"},
      {"sequence: {sway: {bob: 0.1}}\n", "s.yaml:1:19: unknown key 'bob' in the sway"},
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

TEST(RandomSequences, SeededWalksUpToTheLadderTurningAndSwaying) {
  for (const SceneVariety variety : {SceneVariety::Default, SceneVariety::Real}) {
    RandomSceneOptions options;
    options.seed = 4;
    options.variety = variety;
    EXPECT_EQ(random_sequence_yaml(options, 3, 60), random_sequence_yaml(options, 3, 60));
    EXPECT_NE(random_sequence_yaml(options, 3, 60), random_sequence_yaml(options, 4, 60));
    RandomSceneOptions other = options;
    other.seed = 5;
    EXPECT_NE(random_sequence_yaml(options, 3, 60), random_sequence_yaml(other, 3, 60));
    int lidars = 0, fixed = 0;
    for (int k = 0; k < 30; ++k) {
      const Scene scene = parse_scene(random_sequence_yaml(options, k, 60), "seq.yaml");
      ASSERT_TRUE(scene.sequence) << k;
      ASSERT_EQ(scene.ladders.size(), 1u) << k;
      const SequenceSpec& q = *scene.sequence;
      EXPECT_EQ(q.frames, 60);
      EXPECT_EQ(q.rate_hz, 10.0);
      const LadderPlacement& l = scene.ladders[0];
      const double start = std::hypot(l.x_m, l.y_m);
      const Scene last = sequence_frame(scene, 59);
      const double end = std::hypot(l.x_m - last.sensor.x_m, l.y_m - last.sensor.y_m);
      EXPECT_GE(start, 2.999) << k;
      EXPECT_LE(start, random_sequence_looks_away(k) ? 9.0 : 8.001) << k;
      EXPECT_GE(end, 0.999) << k;
      EXPECT_LE(end, 1.501) << k;
      // It turns, and ends looking at the ladder within 10 deg.
      const double to_ladder = std::atan2(l.y_m - last.sensor.y_m, l.x_m - last.sensor.x_m);
      EXPECT_LE(std::abs(std::remainder(to_ladder - rad(last.sensor.yaw_deg), 2 * M_PI)), rad(10.01)) << k;
      const double turned = std::abs(last.sensor.yaw_deg - scene.sensor.yaw_deg);
      EXPECT_GE(turned, 9.999) << k;
      EXPECT_LE(turned, 35.001) << k;
      // A head's sway: a few degrees, a few centimetres.
      EXPECT_GE(q.sway_pitch_deg, 1.0);
      EXPECT_LE(q.sway_pitch_deg, 3.5);
      EXPECT_GE(q.sway_roll_deg, 1.0);
      EXPECT_LE(q.sway_roll_deg, 3.5);
      EXPECT_LE(q.bob_m, 0.04);
      EXPECT_EQ(q.away_deg != 0, random_sequence_looks_away(k)) << k;
      lidars += scene.sensor.type == SensorType::SpinningLidar;
      fixed += l.mounting == Mounting::Fixed;
      // The walker keeps clear of every solid (the walls, the clutter, the
      // ladder) all the way.
      double clearance = INFINITY;
      for (int f = 0; f < q.frames; f += 3) {
        const Scene frame = sequence_frame(scene, f);
        const Eigen::Vector3d at = frame.floor_sensor().translation();
        for (const auto& solid : scene_solids(frame))
          for (const auto& part : solid.parts)
            if (part.kind == Primitive::Kind::Box || part.kind == Primitive::Kind::Cylinder)
              clearance = std::min(clearance, distance_to(part, at));
      }
      EXPECT_GT(clearance, 0.3) << k;
    }
    if (variety == SceneVariety::Default) {
      EXPECT_EQ(lidars, 0);
      EXPECT_EQ(fixed, 0);
    } else {
      EXPECT_GT(lidars, 5);
      EXPECT_GT(fixed, 10);
    }
  }
}

TEST(RandomSequences, LookingAwayHidesTheLadderInTheBlindConeForAFewFrames) {
  for (const SceneVariety variety : {SceneVariety::Default, SceneVariety::Real}) {
    RandomSceneOptions options;
    options.seed = 2;
    options.variety = variety;
    for (int k = 2; k < 30; k += 3) {
      const Scene scene = parse_scene(random_sequence_yaml(options, k, 60), "seq.yaml");
      ASSERT_EQ(scene.sensor.type, SensorType::LineScanner) << k;
      const SequenceSpec& q = *scene.sequence;
      const auto outline = ladder_outline(scene.ladders[0]);
      // Every point of the ladder is in the cone on every frame of the hold.
      int hidden = 0, seen_before = 0, seen_after = 0;
      for (int f = 0; f < q.frames; ++f) {
        const double t = f / q.rate_hz;
        const Scene frame = sequence_frame(scene, f);
        const Eigen::Isometry3d sensor_floor = frame.floor_sensor().inverse();
        double nearest_to_axis = 180;
        for (const auto& p : outline) {
          const Eigen::Vector3d d = (sensor_floor * p).normalized();
          nearest_to_axis = std::min(nearest_to_axis, 180.0 - std::acos(std::clamp(d.x(), -1.0, 1.0)) * 180 / M_PI);
        }
        double farthest_from_axis = 0;
        for (const auto& p : outline) {
          const Eigen::Vector3d d = (sensor_floor * p).normalized();
          farthest_from_axis =
              std::max(farthest_from_axis, 180.0 - std::acos(std::clamp(d.x(), -1.0, 1.0)) * 180 / M_PI);
        }
        const double hold_from = q.away_start_s + q.away_turn_s, hold_to = hold_from + q.away_hold_s;
        if (t >= hold_from && t <= hold_to) {
          EXPECT_LT(farthest_from_axis, kLineScannerBlindConeDeg - 1) << k << " frame " << f;
          ++hidden;
        }
        if (t < q.away_start_s) seen_before += nearest_to_axis > kLineScannerBlindConeDeg;
        if (t > hold_to + q.away_turn_s) seen_after += nearest_to_axis > kLineScannerBlindConeDeg;
      }
      EXPECT_GE(hidden, 3) << k;
      EXPECT_LE(hidden, 7) << k;
      EXPECT_GE(seen_before, 3) << k;
      EXPECT_GT(seen_after, 30) << k;
    }
  }
  // And the scan agrees: no point on the ladder in the middle of the hold,
  // many at the start (a coarser scanner, for speed).
  RandomSceneOptions options;
  options.seed = 1;
  Scene scene = parse_scene(random_sequence_yaml(options, 2, 60), "seq.yaml");
  scene.sensor.spin_step_deg = 2.4;
  const SequenceSpec& q = *scene.sequence;
  const int middle = static_cast<int>(std::round((q.away_start_s + q.away_turn_s + 0.5 * q.away_hold_s) * q.rate_hz));
  EXPECT_EQ(points_on_ladder(simulate_scan(sequence_frame(scene, middle))), 0u);
  EXPECT_GT(points_on_ladder(simulate_scan(sequence_frame(scene, 0))), 20u);
}
