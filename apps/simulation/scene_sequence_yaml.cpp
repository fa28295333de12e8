// The scene's `sequence:`: how many scans at what rate, and the walk, the
// turn and the sway that move the sensor between them.
#include <cmath>

#include "scene_yaml.hpp"

namespace ladderflow::sim {

namespace {

// A number that must not be negative, read into `value` when present.
void read_non_negative(const SceneYaml& yaml, const YAML::Node& map, const char* key, double& value) {
  if (!map[key]) return;
  value = yaml.number(map[key], key);
  if (value < 0) yaml.fail(map[key], std::string(key) + " must not be negative");
}

void read_walk(const SceneYaml& yaml, const YAML::Node& node, SequenceSpec& q) {
  yaml.check_keys(node, {"end_m", "speed_m_s", "heading_deg"}, "the walk");
  // Two ways to say where the sensor goes; both at once would contradict.
  if (node["end_m"] && node["speed_m_s"])
    yaml.fail(node["speed_m_s"], "give the walk either end_m or speed_m_s (with heading_deg), not both");
  if (node["heading_deg"] && !node["speed_m_s"])
    yaml.fail(node["heading_deg"], "heading_deg is the direction of speed_m_s: give speed_m_s too");
  if (node["end_m"]) {
    const auto end = yaml.numbers(node["end_m"], 2, "end_m");
    q.walk_to_end = true;
    q.end_x_m = end[0];
    q.end_y_m = end[1];
  }
  read_non_negative(yaml, node, "speed_m_s", q.speed_m_s);
  if (node["heading_deg"]) {
    const double heading = yaml.number(node["heading_deg"], "heading_deg");
    if (std::abs(heading) > 360) yaml.fail(node["heading_deg"], "heading_deg must be from -360 to 360");
    q.heading_deg = heading;
  }
}

void read_turn(const SceneYaml& yaml, const YAML::Node& node, SequenceSpec& q) {
  yaml.check_keys(node, {"yaw_rate_deg_s", "end_yaw_deg", "away_deg", "away_start_s", "away_turn_s", "away_hold_s"},
                  "the turn");
  if (node["yaw_rate_deg_s"] && node["end_yaw_deg"])
    yaml.fail(node["end_yaw_deg"], "give the turn either yaw_rate_deg_s or end_yaw_deg, not both");
  if (node["yaw_rate_deg_s"]) q.yaw_rate_deg_s = yaml.number(node["yaw_rate_deg_s"], "yaw_rate_deg_s");
  if (node["end_yaw_deg"]) q.end_yaw_deg = yaml.number(node["end_yaw_deg"], "end_yaw_deg");
  // The look away's timing means nothing without its angle: a forgotten
  // away_deg would silently leave the sensor looking ahead.
  for (const char* key : {"away_start_s", "away_turn_s", "away_hold_s"})
    if (node[key] && !node["away_deg"]) yaml.fail(node[key], std::string(key) + " times a look away: give away_deg too");
  if (node["away_deg"]) {
    q.away_deg = yaml.number(node["away_deg"], "away_deg");
    if (std::abs(q.away_deg) > 360) yaml.fail(node["away_deg"], "away_deg must be from -360 to 360");
  }
  read_non_negative(yaml, node, "away_start_s", q.away_start_s);
  if (node["away_turn_s"]) q.away_turn_s = yaml.positive(node["away_turn_s"], "away_turn_s");
  read_non_negative(yaml, node, "away_hold_s", q.away_hold_s);
}

void read_sway(const SceneYaml& yaml, const YAML::Node& node, const SensorSpec& sensor, SequenceSpec& q) {
  yaml.check_keys(node, {"pitch_deg", "pitch_hz", "roll_deg", "roll_hz", "bob_m", "bob_hz"}, "the sway");
  struct Wave {
    const char* amplitude;
    const char* frequency;
    double& amplitude_value;
    double& frequency_value;
  };
  for (const Wave& w : {Wave{"pitch_deg", "pitch_hz", q.sway_pitch_deg, q.sway_pitch_hz},
                        Wave{"roll_deg", "roll_hz", q.sway_roll_deg, q.sway_roll_hz},
                        Wave{"bob_m", "bob_hz", q.bob_m, q.bob_hz}}) {
    read_non_negative(yaml, node, w.amplitude, w.amplitude_value);
    read_non_negative(yaml, node, w.frequency, w.frequency_value);
    // An amplitude without its frequency is a sine stuck at zero.
    if (w.amplitude_value > 0 && !(w.frequency_value > 0))
      yaml.fail(node[w.amplitude], std::string(w.amplitude) + " needs " + w.frequency + " (a sway's frequency)");
  }
  if (q.sway_pitch_deg > 45) yaml.fail(node["pitch_deg"], "the sway's pitch_deg must be at most 45");
  if (q.sway_roll_deg > 45) yaml.fail(node["roll_deg"], "the sway's roll_deg must be at most 45");
  // The sensor would bob through the floor.
  if (q.bob_m >= sensor.height_m) yaml.fail(node["bob_m"], "bob_m must be less than the sensor's height_m");
}

}  // namespace

SequenceSpec read_sequence(const SceneYaml& yaml, const YAML::Node& node, const SensorSpec& sensor) {
  yaml.check_keys(node, {"rate_hz", "frames", "walk", "turn", "sway"}, "sequence");
  SequenceSpec q;
  if (node["rate_hz"]) {
    q.rate_hz = yaml.positive(node["rate_hz"], "rate_hz");
    if (q.rate_hz > 1000) yaml.fail(node["rate_hz"], "rate_hz must be at most 1000");
  }
  if (node["frames"]) q.frames = yaml.integer(node["frames"], 1, 10000, "frames");
  if (node["walk"]) read_walk(yaml, node["walk"], q);
  if (node["turn"]) read_turn(yaml, node["turn"], q);
  if (node["sway"]) read_sway(yaml, node["sway"], sensor, q);
  return q;
}

}  // namespace ladderflow::sim
