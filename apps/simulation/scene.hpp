// A simulated scene: room, clutter and ladders in the floor frame (origin
// on the floor below the sensor, x forward, y left, z up), and the spinning
// laser that scans it. Read from and written to YAML (scenes/*.yaml,
// docs/simulation.md).
#pragma once

#include <string>
#include <vector>

#include "ladder_geometry.hpp"

namespace ladderflow::sim {

// A MultiSense SL-like spinning laser: a 2D line scanner (270 deg at 0.25
// deg, 1081 beams a line) turned about the forward (x) axis.
struct SensorSpec {
  double height_m = 1.2;          // above the floor
  double pitch_deg = 0.0;         // nose down is positive
  double fov_deg = 270.0;         // of one line
  double beam_step_deg = 0.25;    // between beams of a line
  double spin_range_deg = 180.0;  // a half turn covers the sphere
  double spin_step_deg = 0.6;     // between lines
  double range_min_m = 0.1;
  double range_max_m = 30.0;      // nothing is returned past it
  double noise_sigma_m = 0.01;    // Gaussian range noise
  double mixed_pixel_probability = 0.3;  // per depth edge
  double mixed_pixel_jump_m = 0.1;       // range step that makes an edge
};

struct SceneObject {
  std::string kind;  // floor, wall, box, drum, pipe, ladder
  std::vector<Primitive> parts;  // floor frame
};

struct LadderPlacement {
  LadderSpec spec;
  double x_m = 2.0, y_m = 0.0;  // foot point (model origin) on the floor
  double yaw_deg = 90.0;        // heading of the model x axis (90: facing the sensor)
  double lean_deg = 0.0;        // top tilted back, away from the climbing face
  Eigen::Isometry3d floor_model() const;
};

struct Scene {
  std::string name;
  std::uint64_t seed = 1;
  SensorSpec sensor;
  std::vector<SceneObject> objects;  // without the ladders
  std::vector<LadderPlacement> ladders;

  Eigen::Isometry3d floor_sensor() const;  // sensor pose in the floor frame
};

// Throws std::runtime_error "file:line:column: message" on bad input.
Scene load_scene(const std::string& path);
Scene parse_scene(const std::string& yaml_text, const std::string& file);

// Every solid of the scene, ladders included, with the object each came from.
std::vector<SceneObject> scene_solids(const Scene& scene);

}  // namespace ladderflow::sim
