// The random sequences (random-scenes --sequences): a sensor carried
// toward a ladder at 10 Hz, as a person or a legged robot walks up to
// climb it. It starts 3 to 8 m away and walks straight to 1 to 1.5 m in
// front of it (up to 20 deg to the side of the ladder's line from the
// start), turning by 10 to 35 deg to end looking at it, with a head's
// sway: pitch and roll of 1 to 3.5 deg at the step frequency (1.6 to
// 2.2 Hz) and half of it, and a bob of 1 to 4 cm. Every third sequence
// looks back over its shoulder early in the walk and holds there for 3 to
// 6 frames, while the ladder hides in the line scanner's blind cone.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "fixed_ladder.hpp"
#include "random_scenes.hpp"

namespace ladderflow::sim {

namespace {

constexpr double kRateHz = 10.0;

double deg(double rad) { return rad * 180.0 / M_PI; }
double rad(double deg) { return deg * M_PI / 180.0; }

// Rounded to the mm (or mdeg) and written as such: a node holding the
// double itself would print all 17 digits of its binary value.
std::string round3(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.10g", std::round(v * 1000.0) / 1000.0 + 0.0);
  return text;
}

YAML::Node list(std::initializer_list<double> values) {
  YAML::Node node(YAML::NodeType::Sequence);
  for (double v : values) node.push_back(round3(v));
  node.SetStyle(YAML::EmitterStyle::Flow);
  return node;
}

YAML::Node flow_map() {
  YAML::Node node(YAML::NodeType::Map);
  node.SetStyle(YAML::EmitterStyle::Flow);
  return node;
}

// Shortest distance from p to the segment a-b.
double segment_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double t = ab.squaredNorm() > 0 ? std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

// The shortest distance between two segments, closely enough: the sensor
// must not walk through a pipe.
double segments_distance(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                         const Eigen::Vector3d& d) {
  double best = INFINITY;
  for (int i = 0; i <= 100; ++i) best = std::min(best, segment_distance(a + (b - a) * (i / 100.0), c, d));
  return best;
}

enum class Placement { Free, FlatWall, RoundWall };

}  // namespace

std::string random_sequence_yaml(const RandomSceneOptions& options, int index, int frames) {
  const bool real = options.variety == SceneVariety::Real;
  // One generator per sequence, on streams of their own (not the scene
  // sets'), so sequence k depends only on the seed, the variety and k.
  std::mt19937_64 rng(options.seed * 1000003ULL + static_cast<std::uint64_t>(index) +
                      ((real ? 0x5e9ea1ULL : 0x5e9ULL) << 32));
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto integer = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
  const bool looks_away = random_sequence_looks_away(index);
  const double duration = (frames - 1) / kRateHz;

  YAML::Node scene;
  char name[64];
  std::snprintf(name, sizeof(name), "seq_%03d", index);
  scene["name"] = name;
  scene["seed"] = options.seed * 7919ULL + static_cast<std::uint64_t>(index);

  // The sensor at the start. The real variety tilts it as its single scans
  // do, but for a look away: the blind cone behind a tilted scanner points
  // up or down, past the ladder.
  YAML::Node sensor;
  const bool lidar = real && !looks_away && uniform(0, 1) < 0.5;
  const double yaw0 = real ? uniform(-M_PI, M_PI) : 0.0;
  const double height = real ? uniform(0.4, 1.6) : uniform(1.0, 1.4);
  sensor["type"] = lidar ? "spinning_lidar" : "line_scanner";
  sensor["height_m"] = round3(height);
  if (real) {
    // As random_scenes_real.cpp: z leans `tilt` toward `toward`.
    const double bin = looks_away ? 0 : kTiltBins[index % 5];
    const double tilt = rad(bin == 0 ? uniform(0.0, 2.5) : bin + uniform(-2.5, 2.5));
    const double toward = uniform(-M_PI, M_PI);
    sensor["roll_deg"] = round3(deg(std::asin(-std::sin(tilt) * std::sin(toward))));
    sensor["pitch_deg"] = round3(deg(std::atan2(std::sin(tilt) * std::cos(toward), std::cos(tilt))));
    sensor["yaw_deg"] = round3(deg(yaw0));
  }
  sensor["noise_sigma_m"] = round3(uniform(0.005, 0.03));
  if (lidar) {
    const int rings[] = {32, 64, 128};
    sensor["rings"] = rings[integer(0, 2)];
    sensor["vertical_fov_deg"] = integer(0, 1) ? 90 : 45;
    sensor["columns"] = integer(0, 1) ? 2048 : 1024;
  }
  scene["sensor"] = sensor;

  // The ladder: the default model free-standing, or (the real variety, a
  // third each) fixed to a flat wall or inside a round tower, 3 to 6 m
  // tall (4 m at most when the sensor looks away: it must fit in the cone).
  const Placement placement = real ? static_cast<Placement>(integer(0, 2)) : Placement::Free;
  LadderSpec spec;
  if (placement != Placement::Free)
    spec.height_m = std::round(uniform(3.0, looks_away ? 4.0 : 6.0) * 1000.0) / 1000.0;
  // Where it goes: to `end_distance` in front of the ladder, `side` off
  // the line from the start to the ladder, turning by `turn_by` (10 to 35 deg
  // either way) to end looking at it within 10 deg (`aim`). The ladder's
  // bearing follows: from the end the ladder is on bearing + side.
  const double turn_by = rad(uniform(10.0, 35.0)) * (integer(0, 1) ? 1 : -1);
  const double end_distance = uniform(1.0, 1.5);
  const double side = rad(uniform(-20.0, 20.0));
  const double aim = rad(uniform(-10.0, 10.0));
  const double bearing = yaw0 + turn_by - side - aim;

  // The look away: from 0.3 s, turning for 0.5 to 0.8 s, held for 0.3 to
  // 0.6 s, then back. At the end of its hold the ladder must still be far
  // enough to fit in the blind cone: its foot and its top within 35 deg of
  // the cone's axis, which leaves 10 deg for the tilt (2.5 deg), the
  // sway's pitch (3.5 deg), the ladder's width and the walk's own turn.
  const double away_start = 0.3, away_turn = uniform(0.5, 0.8), away_hold = uniform(0.3, 0.6);
  double distance = uniform(3.0, 8.0);
  if (looks_away) {
    const double rise = std::max(spec.height_m - (height - 0.04), height + 0.04);
    const double needed = rise / std::tan(rad(kLineScannerBlindConeDeg - 10.0)) + 0.3;
    const double share = std::min(0.9, (away_start + away_turn + away_hold) / std::max(duration, 1e-9));
    // The distance falls about evenly from the start's to the end's.
    distance = std::max(distance, (needed - end_distance * share) / (1 - share));
  }
  const Eigen::Vector2d ladder_at = distance * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
  const Eigen::Vector2d end = ladder_at - end_distance * Eigen::Vector2d(std::cos(bearing + side), std::sin(bearing + side));
  // The ladder's face looks toward the end of the walk, up to 40 deg off.
  const double face = bearing + side + M_PI + rad(uniform(-40.0, 40.0));
  const Eigen::Vector2d normal(std::cos(face), std::sin(face));
  const double standoff = std::round(uniform(0.15, 0.20) * 1000.0) / 1000.0;

  // The room: a box around the start, the walk and the ladder, or a round
  // tower wide enough that the walk starts inside it.
  YAML::Node room;
  double cx = 0, cy = 0, radius = 0, x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  if (placement == Placement::RoundWall) {
    radius = uniform(3.0, 6.0);
    for (;; radius += 0.25) {
      const double edge = rail_outer_x(spec), clear = radius - standoff;
      const double foot_to_axis = std::sqrt(clear * clear - edge * edge) - 0.5 * spec.rail_depth_m;
      cx = ladder_at.x() + foot_to_axis * normal.x();
      cy = ladder_at.y() + foot_to_axis * normal.y();
      if (std::hypot(cx, cy) < radius - 1.0) break;
    }
    room["shape"] = "round";
    room["center_m"] = list({cx, cy});
    room["radius_m"] = round3(radius);
    room["height_m"] = round3(std::max(spec.height_m + 1.0, uniform(4.0, 8.0)));
  } else {
    x0 = std::min(0.0, ladder_at.x()) - uniform(1.5, 3.0);
    x1 = std::max(0.0, ladder_at.x()) + uniform(1.5, 4.0);
    y0 = std::min(0.0, ladder_at.y()) - uniform(1.5, 4.0);
    y1 = std::max(0.0, ladder_at.y()) + uniform(1.5, 4.0);
    room["x_m"] = list({x0, x1});
    room["y_m"] = list({y0, y1});
    room["wall_height_m"] = round3(std::max(spec.height_m + 0.5, uniform(2.8, 4.0)));
  }
  scene["room"] = room;

  // Clutter: half of it beside the line of sight from the walk to the
  // ladder (it hides part of the ladder from some frames), none on the
  // ladder or in the walker's way.
  YAML::Node objects(YAML::NodeType::Sequence);
  const Eigen::Vector3d walk_from(0, 0, height), walk_to(end.x(), end.y(), height);
  const int clutter = integer(0, real ? 6 : 8);
  for (int i = 0; i < clutter; ++i) {
    const int type = integer(0, 2);
    const double size_x = uniform(0.2, 1.0), size_y = uniform(0.2, 1.0);
    // Room for the object around its centre (the drum's or box's reach).
    const double reach = type == 0 ? 0.5 * std::hypot(size_x, size_y) : type == 1 ? 0.35 : 0.0;
    double x = 0, y = 0;
    bool ok = false;
    for (int tries = 0; tries < 50 && !ok; ++tries) {
      if (i % 2 == 0) {
        const double t = uniform(0.25, 0.85), lateral = uniform(0.6, 1.5) * (integer(0, 1) ? 1 : -1);
        x = t * ladder_at.x() - lateral * std::sin(bearing);
        y = t * ladder_at.y() + lateral * std::cos(bearing);
      } else if (placement == Placement::RoundWall) {
        const double r = (radius - 0.5) * std::sqrt(uniform(0, 1)), a = uniform(-M_PI, M_PI);
        x = cx + r * std::cos(a);
        y = cy + r * std::sin(a);
      } else {
        x = uniform(x0 + 0.3, x1 - 0.3);
        y = uniform(y0 + 0.3, y1 - 0.3);
      }
      const Eigen::Vector3d at(x, y, height);
      const bool inside = placement == Placement::RoundWall ? std::hypot(x - cx, y - cy) < radius - 0.5 - reach
                                                            : x - reach > x0 && x + reach < x1 && y - reach > y0 &&
                                                                  y + reach < y1;
      ok = inside && (at.head<2>() - ladder_at).norm() > 0.9 + reach &&
           segment_distance(at, walk_from, walk_to) > 0.6 + reach;
    }
    if (!ok) continue;
    YAML::Node object;
    if (type == 0) {
      const double h = uniform(0.3, 1.2);
      object["type"] = "box";
      object["center_m"] = list({x, y, 0.5 * h});
      object["size_m"] = list({size_x, size_y, h});
      object["yaw_deg"] = round3(uniform(0, 180));
    } else if (type == 1) {
      object["type"] = "drum";
      object["center_m"] = list({x, y});
      object["radius_m"] = round3(uniform(0.2, 0.35));
      object["height_m"] = round3(uniform(0.6, 1.0));
    } else {
      const double z = uniform(0.1, 2.5), a = uniform(0, M_PI), len = uniform(1.0, 3.0);
      const Eigen::Vector3d from(x - 0.5 * len * std::cos(a), y - 0.5 * len * std::sin(a), z);
      const Eigen::Vector3d to(x + 0.5 * len * std::cos(a), y + 0.5 * len * std::sin(a), z);
      if (segments_distance(walk_from, walk_to, from, to) < 0.5) continue;  // across the walker's way
      object["type"] = "pipe";
      object["from_m"] = list({from.x(), from.y(), z});
      object["to_m"] = list({to.x(), to.y(), z});
      object["radius_m"] = round3(uniform(0.03, 0.1));
    }
    objects.push_back(object);
  }
  scene["objects"] = objects;

  YAML::Node ladder;
  ladder["position_m"] = list({ladder_at.x(), ladder_at.y()});
  if (placement == Placement::Free) {
    // Model x = y cross z, with y the face normal.
    ladder["yaw_deg"] = round3(deg(std::atan2(-normal.x(), normal.y())));
    ladder["lean_deg"] = round3(uniform(0, 20));
  } else {
    ladder["mounting"] = "fixed";
    ladder["wall"] = placement == Placement::FlatWall ? "flat" : "round";
    ladder["standoff_m"] = round3(standoff);
    if (placement == Placement::FlatWall) {
      ladder["yaw_deg"] = round3(deg(std::atan2(-normal.x(), normal.y())));
      ladder["wall_width_m"] = round3(uniform(2.0, 4.0));
    }
    YAML::Node model;
    model["height_m"] = round3(spec.height_m);
    ladder["model"] = model;
  }
  YAML::Node ladders(YAML::NodeType::Sequence);
  ladders.push_back(ladder);
  scene["ladders"] = ladders;

  // The sequence: the walk to `end`, the turn, the sway, the look away.
  const double end_yaw = yaw0 + turn_by;
  const double step_hz = uniform(1.6, 2.2);
  YAML::Node sequence;
  sequence["rate_hz"] = kRateHz;
  sequence["frames"] = frames;
  YAML::Node walk = flow_map();
  walk["end_m"] = list({end.x(), end.y()});
  sequence["walk"] = walk;
  YAML::Node turn = flow_map();
  turn["end_yaw_deg"] = round3(deg(end_yaw));
  if (looks_away) {
    // Aimed so that the cone's axis (the sensor's -x) points at the ladder
    // in the middle of the hold, from where the walk has got to by then.
    const double middle = away_start + away_turn + 0.5 * away_hold;
    const double along = duration > 0 ? std::min(1.0, middle / duration) : 0.0;
    const Eigen::Vector2d at = end * along;
    const double yaw_then = yaw0 + (end_yaw - yaw0) * along;
    const double toward = std::atan2(ladder_at.y() - at.y(), ladder_at.x() - at.x());
    turn["away_deg"] = round3(deg(std::remainder(toward + M_PI - yaw_then, 2 * M_PI)));
    turn["away_start_s"] = round3(away_start);
    turn["away_turn_s"] = round3(away_turn);
    turn["away_hold_s"] = round3(away_hold);
  }
  sequence["turn"] = turn;
  YAML::Node sway = flow_map();
  sway["pitch_deg"] = round3(uniform(1.0, 3.5));
  sway["pitch_hz"] = round3(step_hz);
  sway["roll_deg"] = round3(uniform(1.0, 3.5));
  sway["roll_hz"] = round3(0.5 * step_hz);
  sway["bob_m"] = round3(uniform(0.01, 0.04));
  sway["bob_hz"] = round3(step_hz);
  sequence["sway"] = sway;
  scene["sequence"] = sequence;

  char doc[160];
  std::snprintf(doc, sizeof(doc), "walks from %.2f m to %.2f m of the ladder in %.1f s%s", distance, end_distance,
                duration, looks_away ? ", looking away and back early on" : "");
  scene["doc"] = doc;

  YAML::Emitter out;
  out << scene;
  return std::string(real ? "# Random sequence, real variety (ladderflow random-scenes --sequences --variety real)\n"
                          : "# Random sequence (ladderflow random-scenes --sequences)\n") +
         out.c_str() + "\n";
}

}  // namespace ladderflow::sim
