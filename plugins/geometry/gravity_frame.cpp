// geometry.gravity_frame: turns a scan from the sensor's frame into a level
// one, so that nothing after it assumes the sensor is level. The level
// frame keeps the sensor at its origin (a rotation only, so range and
// bearing stay what the sensor saw); its z is against gravity and its x is
// the sensor's x laid level. `gravity` is the direction of gravity in the
// sensor frame, as an IMU or a TF tree gives it (`[x, y, z]`, any length),
// or `auto`: estimated from the scan (the floor, else the walls, else the
// sensor's z; plugins/common/gravity_estimate.hpp). A given gravity is
// still snapped to the floor when a floor plane lies within
// `floor_snap_deg` of it: the ladder stands on the floor, and a slightly
// sloped floor or an IMU a degree off must not put its foot in the air.
// `json` says which was used and how sure it is (the result's `gravity`);
// `floor_z_m` is the floor's height when gravity came from the floor (a
// tracked scan needs nothing else of the planes), and NaN when returns lie
// under that plane: the tops of drums and boxes in a tower whose floor is
// out of view give up, but a ladder does not stand on them. With
// `sensor_height` given (a robot's TF tree has the sensor's height above
// the floor it stands on), the floor is that far under the sensor when the
// scan shows none. `lowest_z_m` is as low as the scan's returns reach: the
// floor is no higher. Tracking a sequence, the last scan's level frame and
// floor (`prior_level`, `prior_floor_z`, carried by edges across scans)
// let `auto` follow the floor from where it was, refitted on the returns
// near it, instead of searching the scan's planes; where nothing like it
// is in view any more, the scan is estimated from scratch.
//
//   - id: level
//     type: geometry.gravity_frame
//     params: {gravity: "${gravity}", seed: "${seed}"}
//   edges: [scan.out -> level.in]      # level.out, level.sensor_from_level, level.floor_z_m
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "../common/gravity_estimate.hpp"
#include "../common/json_text.hpp"
#include "../common/parallel.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

// "auto", or three numbers, with or without brackets and commas.
bool parse_gravity(const std::string& text, Eigen::Vector3d& g) {
  std::string t = text;
  for (char& c : t)
    if (c == '[' || c == ']' || c == ',') c = ' ';
  std::istringstream in(t);
  double v[3];
  if (!(in >> v[0] >> v[1] >> v[2])) return false;
  std::string rest;
  if (in >> rest) return false;
  g = Eigen::Vector3d(v[0], v[1], v[2]);
  return g.allFinite() && g.norm() > 1e-9;
}

std::string vec(const Eigen::Vector3d& v) { return json_vector(v, 6); }

class GravityFrame : public Node {
 public:
  static Contract contract() {
    Contract c("geometry.gravity_frame", "Turns a scan into a level frame: gravity given, or estimated from the floor and walls.");
    c.input("in", PortType::Cloud, "the scan, sensor frame");
    c.optional_input("prior_level", PortType::Pose,
                     "auto, tracking: the last scan's level_from_sensor; with prior_floor_z, the floor is followed from it");
    c.optional_input("prior_floor_z", PortType::Scalar, "auto, tracking: the last scan's floor_z_m (NaN: no floor to follow)");
    c.output("out", PortType::Cloud, "the scan in the level frame (sensor at the origin, z against gravity)");
    c.output("level_from_sensor", PortType::Pose, "T_level_sensor (a rotation)");
    c.output("sensor_from_level", PortType::Pose, "T_sensor_level, to bring level-frame poses back to the sensor frame");
    c.output("json", PortType::String, "the gravity used: source, direction in the sensor frame, confidence");
    c.output("lowest_z_m", PortType::Scalar,
             "the height of the scan's lowest returns in the level frame (the tenth lowest: one stray return does not "
             "count), NaN for fewer points: the floor, seen or not, is no higher");
    c.output("floor_z_m", PortType::Scalar,
             "the floor's height in the level frame when gravity came from it (auto, or given and snapped), else minus "
             "the given sensor height; NaN otherwise");
    c.string("gravity", std::string("auto"), "gravity in the sensor frame, [x, y, z] (only its direction counts), or auto");
    c.string("sensor_height", std::string("auto"),
             "the sensor's height above the floor in metres, or auto: the floor's height when the scan shows no floor");
    c.real("max_tilt_deg", 50, "auto: the floor is looked for within this angle of the sensor's z").range(0, 90).with_unit("deg");
    c.real("floor_snap_deg", 5, "a given gravity is replaced by the floor's normal when one lies this close (0: never)")
        .range(0, 45).with_unit("deg");
    c.boolean("clutter_tie_break", false,
              "auto: when a wall scores about as well as the floor (a sensor tilted about 45 deg in a box room), take "
              "the one with more points standing up to 1.5 m above it (drums, boxes, a ladder's foot stand on the floor)");
    c.integer("seed", 1, "seed of the plane fits").range(0, 4294967295.0);
    return c;
  }

  void configure(const Params& p) override {
    const std::string text = p.string("gravity");
    given_ = text != "auto";
    if (given_ && !parse_gravity(text, gravity_))
      throw std::invalid_argument("gravity must be auto or a direction [x, y, z] (not all zero), not '" + text + "'");
    const std::string height = p.string("sensor_height");
    sensor_height_ = std::nan("");
    if (height != "auto") {
      char* end = nullptr;
      const double value = std::strtod(height.c_str(), &end);
      if (height.empty() || *end != '\0' || !std::isfinite(value) || value <= 0 || value > 100)
        throw std::invalid_argument("sensor_height must be auto or a height above the floor in metres (0 to 100), not '" +
                                    height + "'");
      sensor_height_ = value;
    }
    options_.max_tilt_rad = p.real("max_tilt_deg") * M_PI / 180;
    snap_ = p.real("floor_snap_deg") * M_PI / 180;
    options_.seed = static_cast<std::uint64_t>(p.integer("seed"));
    options_.clutter_tie_break = p.boolean("clutter_tie_break");
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    GravityEstimate estimate;
    std::string source;
    if (given_) {
      const Eigen::Vector3d up = -gravity_.normalized();
      estimate.up = up;
      source = "given";
      if (snap_ > 0) {
        GravityOptions snap = options_;
        snap.max_tilt_rad = snap_;
        const GravityEstimate floor = estimate_gravity(cloud.points, up, snap);
        if (floor.source == "floor") {
          estimate = floor;
          char text[80];
          std::snprintf(text, sizeof(text), "given, snapped to the floor %.2f deg from it",
                        std::acos(std::clamp(floor.up.dot(up), -1.0, 1.0)) * 180 / M_PI);
          source = text;
        }
      }
      if (source == "given") estimate.confidence = 1;
    } else {
      std::optional<GravityEstimate> followed;
      if (context.has_input("prior_level") && context.has_input("prior_floor_z")) {
        const Eigen::Vector3d prior_up = context.input<Pose>("prior_level").matrix.block<1, 3>(2, 0).transpose();
        followed = follow_floor(cloud.points, prior_up, -context.input<double>("prior_floor_z"), options_);
      }
      if (followed) {
        estimate = *followed;
        source = "floor, followed from the last scan";
      } else {
        estimate = estimate_gravity(cloud.points, Eigen::Vector3d::UnitZ(), options_);
        source = estimate.source;
      }
    }
    const Eigen::Matrix3d R = level_from_sensor(estimate.up);
    Pose level, sensor;
    level.matrix.topLeftCorner<3, 3>() = R;
    sensor.matrix.topLeftCorner<3, 3>() = R.transpose();
    const Eigen::Matrix3f Rf = R.cast<float>();
    PointCloud out;
    out.points.resize(cloud.size());
    if (cloud.has_normals()) out.normals.resize(cloud.size());
    parallel_ranges(cloud.size(), worker_threads(context), [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) out.points[i] = Rf * cloud.points[i];
      if (cloud.has_normals())
        for (std::size_t i = begin; i < end; ++i) out.normals[i] = Rf * cloud.normals[i];
    });

    const double tilt = std::acos(std::clamp(estimate.up.z(), -1.0, 1.0)) * 180 / M_PI;
    char line[200];
    std::snprintf(line, sizeof(line), "gravity %s: %s, tilt %.1f deg from the sensor's z, confidence %.2f", vec(-estimate.up).c_str(),
                  source.c_str(), tilt, estimate.confidence);
    context.note(line);
    std::ostringstream json;
    json << "{\"source\": \"" << source << "\", \"direction_sensor\": " << vec(-estimate.up) << ", \"tilt_deg\": " << tilt
         << ", \"confidence\": " << estimate.confidence << ", \"planes\": " << estimate.planes;
    if (estimate.source == "floor" && std::isfinite(estimate.floor_area_m2)) json << ", \"floor_area_m2\": " << estimate.floor_area_m2;
    if (estimate.source == "floor" && std::isfinite(estimate.floor_height_m))
      json << ", \"sensor_above_floor_m\": " << estimate.floor_height_m;
    else if (estimate.source == "floor")
      json << ", \"returns_under_plane\": " << estimate.under_floor;
    if (estimate.source == "floor" && !std::isfinite(estimate.floor_height_m))
      context.note(std::to_string(estimate.under_floor) + " returns lie under the level plane: it is not the floor (floor height unknown)");
    // The floor seen wins over the one given: it is where this ladder stands.
    double floor_z = estimate.source == "floor" ? -estimate.floor_height_m : std::nan("");  // NaN stays NaN
    if (!std::isfinite(floor_z) && std::isfinite(sensor_height_)) {
      floor_z = -sensor_height_;
      json << ", \"floor_from\": \"sensor_height\"";
      context.note("no floor seen: the floor is the given sensor height under the sensor");
    }
    json << "}";
    context.output("lowest_z_m", lowest_z(out.points));
    context.output("out", std::move(out));
    context.output("level_from_sensor", level);
    context.output("sensor_from_level", sensor);
    context.output("json", json.str());
    // The floor fitted to every point within 3 cm (level by construction: up
    // is its normal), else the one the given sensor height puts there.
    context.output("floor_z_m", floor_z);
  }

 private:
  // The tenth lowest z, in one pass: the ten lowest so far, kept sorted.
  static double lowest_z(const std::vector<Eigen::Vector3f>& points) {
    constexpr std::size_t kRank = 10;
    std::array<float, kRank> lowest;
    lowest.fill(std::numeric_limits<float>::infinity());
    for (const auto& p : points)
      if (p.z() < lowest.back()) {
        std::size_t k = kRank - 1;
        for (; k > 0 && lowest[k - 1] > p.z(); --k) lowest[k] = lowest[k - 1];
        lowest[k] = p.z();
      }
    return std::isfinite(lowest.back()) ? lowest.back() : std::nan("");
  }

  bool given_ = false;
  Eigen::Vector3d gravity_ = -Eigen::Vector3d::UnitZ();
  GravityOptions options_;
  double snap_ = 5 * M_PI / 180;
  double sensor_height_ = std::nan("");
};

}  // namespace
LADDERFLOW_REGISTER_NODE(GravityFrame)
}  // namespace ladderflow
