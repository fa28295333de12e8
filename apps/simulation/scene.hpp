// A simulated scene: room, clutter and ladders in the floor frame (origin
// on the floor below the sensor, x forward, y left, z up), and the sensor
// that scans it. Read from and written to YAML (scenes/*.yaml,
// docs/simulation.md).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ladder_geometry.hpp"

namespace ladderflow::sim {

enum class SensorType {
  LineScanner,    // MultiSense SL-like: a 2D line scanner turned about its forward axis
  SpinningLidar,  // Ouster/Velodyne-like: rings of beams turned a full revolution about its z
};

// "line_scanner" or "spinning_lidar", as in the scene and truth files.
std::string sensor_type_name(SensorType type);

struct SensorSpec {
  SensorType type = SensorType::LineScanner;
  // Pose on the robot: `height_m` above the floor, then the attitude of
  // the sensor's own REP-103 frame as yaw about the vertical, pitch about
  // the turned y, roll about the turned x (R = Rz(yaw) Ry(pitch) Rx(roll)).
  double height_m = 1.2;
  double roll_deg = 0.0;   // left side up is positive; 180 is upside down
  double pitch_deg = 0.0;  // nose down is positive
  double yaw_deg = 0.0;    // nose left is positive
  // Where on the floor. Not in the scene's `sensor:`, whose floor frame
  // has its origin below the sensor: a sequence's frames move the sensor
  // away from that origin (sequence.hpp).
  double x_m = 0.0;
  double y_m = 0.0;

  // Line scanner: a 2D line (270 deg at 0.25 deg, 1081 beams) turned about x.
  double fov_deg = 270.0;         // of one line
  double beam_step_deg = 0.25;    // between beams of a line
  double spin_range_deg = 180.0;  // a half turn covers the sphere
  double spin_step_deg = 0.6;     // between lines

  // Spinning lidar: `rings` beams evenly over `vertical_fov_deg`, centred
  // on the sensor's horizon (its x-y plane), fired at `columns` azimuths of
  // one full turn about the sensor's z (a 10 Hz scan).
  int rings = 64;
  double vertical_fov_deg = 45.0;
  int columns = 1024;

  double range_min_m = 0.1;
  double range_max_m = 30.0;      // nothing is returned past it
  double noise_sigma_m = 0.01;    // Gaussian range noise
  double mixed_pixel_probability = 0.3;  // per depth edge
  double mixed_pixel_jump_m = 0.1;       // range step that makes an edge
};

struct SceneObject {
  std::string kind;  // floor, wall, round_wall, box, drum, pipe, ladder, bracket
  std::vector<Primitive> parts;  // floor frame
};

enum class Mounting {
  Free,   // standing on the floor, leaning or not (a portable or free-standing ladder)
  Fixed,  // upright, bolted to a wall by brackets, its back `standoff_m` off the wall
};
enum class WallKind { None, Flat, Round };

std::string mounting_name(Mounting mounting);  // "free", "fixed"
std::string wall_kind_name(WallKind wall);     // "none", "flat", "round"

struct LadderPlacement {
  LadderSpec spec;
  double x_m = 2.0, y_m = 0.0;  // foot point (model origin) on the floor
  double yaw_deg = 90.0;        // heading of the model x axis (90: facing the sensor)
  double lean_deg = 0.0;        // top tilted back, away from the climbing face

  Mounting mounting = Mounting::Free;
  WallKind wall = WallKind::None;
  // Fixed ladders: the shortest distance from the rails' rear faces to the
  // wall (the clearance behind the ladder).
  double standoff_m = 0.175;
  double wall_width_m = 3.0;     // a flat wall: the panel built behind the ladder
  double wall_center_x_m = 0.0;  // a round wall: its axis and radius
  double wall_center_y_m = 0.0;
  double wall_radius_m = 0.0;

  Eigen::Isometry3d floor_model() const;
};

// A scene's `sequence:`: scans of the same world at `rate_hz` from a
// sensor that walks, turns and sways, starting from the scene's `sensor:`
// pose (docs/simulation.md). Angles in degrees, as in the YAML.
struct SequenceSpec {
  double rate_hz = 10.0;
  int frames = 30;  // frame k is taken at k / rate_hz seconds

  // The walk, in a straight line from the floor origin: to `end_m`,
  // reached at the last frame, or at `speed_m_s` along `heading_deg`
  // (the sensor's starting yaw when not given).
  bool walk_to_end = false;
  double end_x_m = 0.0, end_y_m = 0.0;
  double speed_m_s = 0.0;
  std::optional<double> heading_deg;

  // The turn about the vertical: at `yaw_rate_deg_s`, or evenly to
  // `end_yaw_deg` at the last frame; and on top of it a look away, by
  // `away_deg` from `away_start_s`, turning for `away_turn_s`, holding for
  // `away_hold_s`, turning back for `away_turn_s`.
  double yaw_rate_deg_s = 0.0;
  std::optional<double> end_yaw_deg;
  double away_deg = 0.0, away_start_s = 0.0, away_turn_s = 0.5, away_hold_s = 0.0;

  // A head's sway: sines of these amplitudes (peak) and frequencies, zero
  // at the first frame, added to the pitch, the roll and the height.
  double sway_pitch_deg = 0.0, sway_pitch_hz = 0.0;
  double sway_roll_deg = 0.0, sway_roll_hz = 0.0;
  double bob_m = 0.0, bob_hz = 0.0;
};

struct Scene {
  std::string name;
  std::uint64_t seed = 1;
  SensorSpec sensor;
  std::vector<SceneObject> objects;  // without the ladders and what holds them
  std::vector<LadderPlacement> ladders;
  std::optional<SequenceSpec> sequence;  // a sequence of scans rather than one

  Eigen::Isometry3d floor_sensor() const;  // sensor pose in the floor frame
  // The unit direction of gravity in the sensor frame.
  Eigen::Vector3d gravity_sensor() const;
  // The angle between gravity and the sensor's -z (0: level, 180: upside down).
  double tilt_deg() const;
};

// Throws std::runtime_error "file:line:column: message" on bad input.
Scene load_scene(const std::string& path);
Scene parse_scene(const std::string& yaml_text, const std::string& file);

// Every solid of the scene with the object each came from: the objects,
// then one per ladder (in scene order), then the brackets and flat walls
// that hold the fixed ladders.
std::vector<SceneObject> scene_solids(const Scene& scene);

}  // namespace ladderflow::sim
