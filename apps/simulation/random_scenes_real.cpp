// The real variety of the random set: sensors at any attitude a tilted
// robot gives them (tilt bins 0, 10, 20, 30, 45 deg in turn, any yaw), the
// line scanner or a 32/64/128-ring spinning lidar, and ladders free-standing
// 1 to 6 m away or fixed 0.5 to 1 m away to a flat wall or inside a round
// tower, 3 to 6 m tall so the scan shows only part of them.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "fixed_ladder.hpp"
#include "random_scenes.hpp"

namespace ladderflow::sim {

namespace {

double deg(double rad) { return rad * 180.0 / M_PI; }

// Rounded to the mm (or mdeg) and written as such: a node holding the
// double itself would print all 17 digits of its binary value.
std::string round3(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.10g", std::round(v * 1000.0) / 1000.0);
  return text;
}

YAML::Node list(std::initializer_list<double> values) {
  YAML::Node node(YAML::NodeType::Sequence);
  for (double v : values) node.push_back(round3(v));
  node.SetStyle(YAML::EmitterStyle::Flow);
  return node;
}

// Shortest distance from p to the segment a-b.
double segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

enum class Placement { Free, FlatWall, RoundWall };

}  // namespace

std::string random_real_scene_yaml(const RandomSceneOptions& options, int index) {
  // One generator per scene, on a stream of its own (not the default
  // variety's), so scene k depends only on the seed and k.
  std::mt19937_64 rng(options.seed * 1000003ULL + static_cast<std::uint64_t>(index) + (0x5ca1eULL << 32));
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto integer = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };

  YAML::Node scene;
  char name[64];
  std::snprintf(name, sizeof(name), "random_%03d", index);
  scene["name"] = name;
  scene["seed"] = options.seed * 7919ULL + static_cast<std::uint64_t>(index);

  // The attitude: the sensor's z leans `tilt` from the vertical toward the
  // horizontal direction `toward` (before the yaw). With R = Ry(pitch)
  // Rx(roll), R e_z = (cos roll sin pitch, -sin roll, cos roll cos pitch),
  // so these roll and pitch give exactly that z, and cos(tilt) =
  // cos(roll) cos(pitch).
  const double bin = kTiltBins[index % 5];
  const double tilt = (bin == 0 ? uniform(0.0, 2.5) : bin + uniform(-2.5, 2.5)) * M_PI / 180.0;
  const double toward = uniform(-M_PI, M_PI);
  const double yaw = uniform(-M_PI, M_PI);
  const double roll = std::asin(-std::sin(tilt) * std::sin(toward));
  const double pitch = std::atan2(std::sin(tilt) * std::cos(toward), std::cos(tilt));
  const double height = uniform(0.4, 1.6);
  const bool lidar = uniform(0, 1) < 0.5;
  YAML::Node sensor;
  sensor["type"] = lidar ? "spinning_lidar" : "line_scanner";
  sensor["height_m"] = round3(height);
  sensor["roll_deg"] = round3(deg(roll));
  sensor["pitch_deg"] = round3(deg(pitch));
  sensor["yaw_deg"] = round3(deg(yaw));
  sensor["noise_sigma_m"] = round3(uniform(0.005, 0.03));
  if (lidar) {
    const int rings[] = {32, 64, 128};
    sensor["rings"] = rings[integer(0, 2)];
    sensor["vertical_fov_deg"] = integer(0, 1) ? 90 : 45;
    sensor["columns"] = integer(0, 1) ? 2048 : 1024;
  }
  scene["sensor"] = sensor;

  const bool has_ladder = uniform(0, 1) >= options.no_ladder_fraction;
  const Placement placement = static_cast<Placement>(integer(0, 2));
  // The lidar sees all around; the line scanner's spin leaves a cone
  // behind it, so its ladder stays in front as in the default variety.
  const double bearing = lidar ? uniform(-M_PI, M_PI) : yaw + uniform(-0.5, 0.5);
  const double distance = placement == Placement::Free ? uniform(1.0, 6.0) : uniform(0.5, 1.0);
  const double lx = distance * std::cos(bearing), ly = distance * std::sin(bearing);
  // A fixed ladder's face looks back toward the sensor, up to 40 deg off.
  const double face = bearing + M_PI + uniform(-40.0, 40.0) * M_PI / 180.0;
  const double nx = std::cos(face), ny = std::sin(face);
  LadderSpec spec;
  // Rounded as written, so the ladder drawn is the ladder read.
  if (placement != Placement::Free) spec.height_m = std::round(uniform(3.0, 6.0) * 1000.0) / 1000.0;
  const double standoff = std::round(uniform(0.15, 0.20) * 1000.0) / 1000.0;

  // The room: a round tower around a ladder fixed inside one, a box room
  // around the sensor and the ladder otherwise.
  double cx = 0, cy = 0, radius = 0, x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  YAML::Node room;
  if (placement == Placement::RoundWall) {
    radius = uniform(1.5, 4.0);
    if (has_ladder) {
      const double edge = rail_outer_x(spec), clear = radius - standoff;
      const double foot_to_axis = std::sqrt(clear * clear - edge * edge) - 0.5 * spec.rail_depth_m;
      cx = lx + foot_to_axis * nx;
      cy = ly + foot_to_axis * ny;
    } else {
      const double off = uniform(0, radius - 0.5), a = uniform(-M_PI, M_PI);
      cx = off * std::cos(a);
      cy = off * std::sin(a);
    }
    room["shape"] = "round";
    room["center_m"] = list({cx, cy});
    room["radius_m"] = round3(radius);
    room["height_m"] = round3(std::max(spec.height_m + 1.0, uniform(4.0, 8.0)));
  } else {
    x0 = std::min(0.0, lx) - uniform(1.5, 3.0);
    x1 = std::max(0.0, lx) + uniform(1.5, 4.0);
    y0 = std::min(0.0, ly) - uniform(1.5, 4.0);
    y1 = std::max(0.0, ly) + uniform(1.5, 4.0);
    room["x_m"] = list({x0, x1});
    room["y_m"] = list({y0, y1});
    room["wall_height_m"] = round3(std::max(spec.height_m + 0.5, uniform(2.8, 4.0)));
  }
  scene["room"] = room;

  // Clutter anywhere in the room, half of it near a free ladder's line of
  // sight (partial occlusion); none on the sensor or the ladder.
  YAML::Node objects(YAML::NodeType::Sequence);
  const Eigen::Vector3d sensor_point(0, 0, height);
  const int clutter = integer(0, 6);
  for (int i = 0; i < clutter; ++i) {
    const bool near = has_ladder && placement == Placement::Free && i % 2 == 0;
    double x = 0, y = 0;
    bool ok = false;
    for (int tries = 0; tries < 50 && !ok; ++tries) {
      if (near) {
        const double t = uniform(0.3, 0.9), side = uniform(-1.0, 1.0);
        x = t * lx - side * std::sin(bearing);
        y = t * ly + side * std::cos(bearing);
      } else if (placement == Placement::RoundWall) {
        const double r = (radius - 0.5) * std::sqrt(uniform(0, 1)), a = uniform(-M_PI, M_PI);
        x = cx + r * std::cos(a);
        y = cy + r * std::sin(a);
      } else {
        x = uniform(x0 + 0.3, x1 - 0.3);
        y = uniform(y0 + 0.3, y1 - 0.3);
      }
      ok = std::hypot(x, y) > 1.0 && (!has_ladder || std::hypot(x - lx, y - ly) > 0.9);
    }
    if (!ok) continue;
    YAML::Node object;
    switch (integer(0, 2)) {
      case 0: {
        const double h = uniform(0.3, 1.2);
        object["type"] = "box";
        object["center_m"] = list({x, y, 0.5 * h});
        object["size_m"] = list({uniform(0.2, 1.0), uniform(0.2, 1.0), h});
        object["yaw_deg"] = round3(uniform(0, 180));
        break;
      }
      case 1:
        object["type"] = "drum";
        object["center_m"] = list({x, y});
        object["radius_m"] = round3(uniform(0.2, 0.35));
        object["height_m"] = round3(uniform(0.6, 1.0));
        break;
      default: {
        const double z = uniform(0.1, 2.5), a = uniform(0, M_PI), len = uniform(1.0, 3.0);
        const Eigen::Vector3d from(x - 0.5 * len * std::cos(a), y - 0.5 * len * std::sin(a), z);
        const Eigen::Vector3d to(x + 0.5 * len * std::cos(a), y + 0.5 * len * std::sin(a), z);
        if (segment_distance(sensor_point, from, to) < 0.5) continue;  // the sensor would sit in it
        object["type"] = "pipe";
        object["from_m"] = list({from.x(), from.y(), z});
        object["to_m"] = list({to.x(), to.y(), z});
        object["radius_m"] = round3(uniform(0.03, 0.1));
        break;
      }
    }
    objects.push_back(object);
  }
  scene["objects"] = objects;

  YAML::Node ladders(YAML::NodeType::Sequence);
  if (has_ladder) {
    YAML::Node ladder;
    ladder["position_m"] = list({lx, ly});
    if (placement == Placement::Free) {
      ladder["yaw_deg"] = round3(uniform(-180, 180));
      ladder["lean_deg"] = round3(uniform(0, 20));
    } else {
      ladder["mounting"] = "fixed";
      ladder["wall"] = placement == Placement::FlatWall ? "flat" : "round";
      ladder["standoff_m"] = round3(standoff);
      // Model x = y cross z, with y the face normal (nx, ny).
      if (placement == Placement::FlatWall) {
        ladder["yaw_deg"] = round3(deg(std::atan2(-nx, ny)));
        ladder["wall_width_m"] = round3(uniform(2.0, 4.0));
      }
      YAML::Node model;
      model["height_m"] = round3(spec.height_m);
      ladder["model"] = model;
    }
    ladders.push_back(ladder);
  }
  scene["ladders"] = ladders;

  YAML::Emitter out;
  out << scene;
  return std::string("# Random benchmark scene, real variety (ladderflow random-scenes --variety real)\n") + out.c_str() +
         "\n";
}

}  // namespace ladderflow::sim
