// A scene's `ladders:` entries: where each stands, how it is mounted, and
// its model's dimensions.
#include <cmath>
#include <limits>

#include "fixed_ladder.hpp"
#include "scene_yaml.hpp"

namespace ladderflow::sim {

namespace {

void read_model(const SceneYaml& yaml, const YAML::Node& m, LadderSpec& s) {
  yaml.check_keys(m, {"inner_width_m", "height_m", "rail_depth_m", "rail_width_m", "rung_pitch_m", "first_rung_m",
                      "rung_diameter_m", "square_rungs"},
                  "ladder model");
  auto get = [&](const char* key, double& value) {
    if (m[key]) value = yaml.positive(m[key], key);
  };
  get("inner_width_m", s.inner_width_m);
  get("height_m", s.height_m);
  get("rail_depth_m", s.rail_depth_m);
  get("rail_width_m", s.rail_width_m);
  get("rung_pitch_m", s.rung_pitch_m);
  get("first_rung_m", s.first_rung_m);
  get("rung_diameter_m", s.rung_diameter_m);
  if (m["square_rungs"]) s.square_rungs = yaml.boolean(m["square_rungs"], "square_rungs");
  if (s.rung_diameter_m >= s.rung_pitch_m) yaml.fail(m, "rung_diameter_m must be smaller than rung_pitch_m");
  if (s.height_m > 30) yaml.fail(m["height_m"], "height_m must be at most 30");
}

// The round wall (a round room or a curved_wall) whose surface is nearest
// the ladder's given position, or null.
const Primitive* nearest_round_wall(const LadderPlacement& ladder, const std::vector<SceneObject>& objects) {
  const Primitive* best = nullptr;
  double best_gap = std::numeric_limits<double>::infinity();
  for (const auto& object : objects)
    for (const auto& part : object.parts) {
      if (part.kind != Primitive::Kind::CurvedWall) continue;
      const Eigen::Vector3d c = part.pose.translation();
      const double gap = std::abs(std::hypot(ladder.x_m - c.x(), ladder.y_m - c.y()) - part.radius);
      if (gap < best_gap) best_gap = gap, best = &part;
    }
  return best;
}

}  // namespace

LadderPlacement read_ladder(const SceneYaml& yaml, const YAML::Node& node, const std::vector<SceneObject>& objects) {
  yaml.check_keys(node, {"position_m", "yaw_deg", "lean_deg", "model", "mounting", "wall", "standoff_m", "wall_width_m"},
                  "ladder");
  LadderPlacement ladder;
  if (node["position_m"]) {
    const auto p = yaml.numbers(node["position_m"], 2, "position_m");
    ladder.x_m = p[0];
    ladder.y_m = p[1];
  }
  if (node["yaw_deg"]) ladder.yaw_deg = yaml.number(node["yaw_deg"], "yaw_deg");
  if (node["lean_deg"]) ladder.lean_deg = yaml.number(node["lean_deg"], "lean_deg");
  if (ladder.lean_deg < 0 || ladder.lean_deg > 45) yaml.fail(node["lean_deg"], "lean_deg must be from 0 to 45");
  if (const auto m = node["model"]) read_model(yaml, m, ladder.spec);
  if (node["mounting"])
    ladder.mounting = yaml.word(node["mounting"], {"free", "fixed"}, "mounting") == "fixed" ? Mounting::Fixed : Mounting::Free;

  if (ladder.mounting == Mounting::Free) {
    for (const char* key : {"wall", "standoff_m", "wall_width_m"})
      if (node[key]) yaml.fail(node[key], std::string(key) + " is for a ladder with mounting: fixed");
    return ladder;
  }
  if (ladder.lean_deg != 0) yaml.fail(node["lean_deg"], "a fixed ladder stands upright: lean_deg must be 0");
  if (node["standoff_m"]) ladder.standoff_m = yaml.positive(node["standoff_m"], "standoff_m");
  if (ladder.standoff_m > 1) yaml.fail(node["standoff_m"], "standoff_m must be at most 1 (0.15 to 0.2 is usual)");
  const std::string wall = node["wall"] ? yaml.word(node["wall"], {"flat", "round"}, "wall") : "flat";
  if (wall == "flat") {
    ladder.wall = WallKind::Flat;
    if (node["wall_width_m"]) ladder.wall_width_m = yaml.positive(node["wall_width_m"], "wall_width_m");
    if (ladder.wall_width_m < 2 * rail_outer_x(ladder.spec))
      yaml.fail(node["wall_width_m"], "wall_width_m must be at least the ladder's width");
    return ladder;
  }
  if (node["yaw_deg"])
    yaml.fail(node["yaw_deg"], "a ladder on a round wall faces the wall's axis: leave yaw_deg out");
  if (node["wall_width_m"]) yaml.fail(node["wall_width_m"], "wall_width_m is for a flat wall");
  const Primitive* round = nearest_round_wall(ladder, objects);
  if (!round) yaml.fail(node["wall"], "wall: round needs a round room or a curved_wall object in the scene");
  const Eigen::Vector3d c = round->pose.translation();
  if (!mount_on_round_wall(ladder, c.x(), c.y(), round->radius))
    yaml.fail(node, "the ladder does not fit inside its round wall (radius " + std::to_string(round->radius) +
                        " m), or position_m is on the wall's axis and gives no bearing");
  if (ladder.spec.height_m > 2 * round->half_length)
    yaml.fail(node, "the ladder is taller than its round wall");
  return ladder;
}

}  // namespace ladderflow::sim
