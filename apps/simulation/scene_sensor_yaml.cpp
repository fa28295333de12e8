// The scene's `sensor:`: its kind, pose and beam pattern.
#include <cmath>

#include "scene_yaml.hpp"

namespace ladderflow::sim {

namespace {

const std::vector<std::string> kLineScannerKeys{"fov_deg", "beam_step_deg", "spin_range_deg", "spin_step_deg"};
const std::vector<std::string> kSpinningLidarKeys{"rings", "vertical_fov_deg", "columns"};

}  // namespace

void read_sensor(const SceneYaml& yaml, const YAML::Node& node, SensorSpec& s) {
  std::vector<std::string> keys{"type", "height_m", "roll_deg", "pitch_deg", "yaw_deg", "range_min_m", "range_max_m",
                                "noise_sigma_m", "mixed_pixel_probability", "mixed_pixel_jump_m"};
  keys.insert(keys.end(), kLineScannerKeys.begin(), kLineScannerKeys.end());
  keys.insert(keys.end(), kSpinningLidarKeys.begin(), kSpinningLidarKeys.end());
  yaml.check_keys(node, keys, "sensor");
  if (node["type"])
    s.type = yaml.word(node["type"], {"line_scanner", "spinning_lidar"}, "sensor type") == "spinning_lidar"
                 ? SensorType::SpinningLidar
                 : SensorType::LineScanner;
  // A key of the other kind of sensor would be silently ignored: say so.
  const auto& foreign = s.type == SensorType::SpinningLidar ? kLineScannerKeys : kSpinningLidarKeys;
  for (const auto& key : foreign)
    if (node[key])
      yaml.fail(node[key], key + " belongs to a " +
                               sensor_type_name(s.type == SensorType::SpinningLidar ? SensorType::LineScanner
                                                                                    : SensorType::SpinningLidar) +
                               "; this sensor is a " + sensor_type_name(s.type));

  auto get = [&](const char* key, double& value, bool must_be_positive) {
    if (!node[key]) return;
    value = must_be_positive ? yaml.positive(node[key], key) : yaml.number(node[key], key);
  };
  get("height_m", s.height_m, true);
  get("roll_deg", s.roll_deg, false);
  get("pitch_deg", s.pitch_deg, false);
  get("yaw_deg", s.yaw_deg, false);
  get("fov_deg", s.fov_deg, true);
  get("beam_step_deg", s.beam_step_deg, true);
  get("spin_range_deg", s.spin_range_deg, true);
  get("spin_step_deg", s.spin_step_deg, true);
  get("vertical_fov_deg", s.vertical_fov_deg, true);
  if (node["rings"]) s.rings = yaml.integer(node["rings"], 1, 1024, "rings");
  if (node["columns"]) s.columns = yaml.integer(node["columns"], 1, 65536, "columns");
  get("range_min_m", s.range_min_m, false);
  get("range_max_m", s.range_max_m, true);
  get("noise_sigma_m", s.noise_sigma_m, false);
  get("mixed_pixel_probability", s.mixed_pixel_probability, false);
  get("mixed_pixel_jump_m", s.mixed_pixel_jump_m, true);
  for (const char* angle : {"roll_deg", "pitch_deg", "yaw_deg"})
    if (node[angle] && std::abs(yaml.number(node[angle], angle)) > 360)
      yaml.fail(node[angle], std::string(angle) + " must be from -360 to 360");
  if (s.noise_sigma_m < 0) yaml.fail(node["noise_sigma_m"], "noise_sigma_m must not be negative");
  if (s.mixed_pixel_probability < 0 || s.mixed_pixel_probability > 1)
    yaml.fail(node["mixed_pixel_probability"], "mixed_pixel_probability must be from 0 to 1");
  if (s.fov_deg > 360) yaml.fail(node["fov_deg"], "fov_deg must be at most 360");
  if (s.vertical_fov_deg > 180) yaml.fail(node["vertical_fov_deg"], "vertical_fov_deg must be at most 180");
  const double rays = s.type == SensorType::SpinningLidar
                          ? static_cast<double>(s.rings) * s.columns
                          : (s.spin_range_deg / s.spin_step_deg) * (s.fov_deg / s.beam_step_deg);
  if (rays > 2e7) yaml.fail(node, "the sensor would cast more than 20 million rays; use larger steps");
}

}  // namespace ladderflow::sim
