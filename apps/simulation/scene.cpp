#include "scene.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ladderflow::sim {

namespace {

double rad(double deg) { return deg * M_PI / 180.0; }

class SceneReader {
 public:
  explicit SceneReader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& message) const {
    const auto mark = node.Mark();
    throw std::runtime_error(file_ + (mark.is_null() ? "" : ":" + std::to_string(mark.line + 1) + ":" +
                                                               std::to_string(mark.column + 1)) +
                             ": " + message);
  }

  double number(const YAML::Node& node, const std::string& what) const {
    try {
      if (!node.IsScalar()) fail(node, what + " must be a number");
      return node.as<double>();
    } catch (const YAML::Exception&) {
      fail(node, what + " must be a number, not '" + node.Scalar() + "'");
    }
  }

  std::vector<double> numbers(const YAML::Node& node, std::size_t n, const std::string& what) const {
    if (!node.IsSequence() || node.size() != n) fail(node, what + " must be a list of " + std::to_string(n) + " numbers");
    std::vector<double> out;
    for (const auto& item : node) out.push_back(number(item, what));
    return out;
  }

  double positive(const YAML::Node& node, const std::string& what) const {
    const double v = number(node, what);
    if (!(v > 0)) fail(node, what + " must be positive");
    return v;
  }

  void check_keys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& what) const {
    if (!map.IsMap()) fail(map, what + " must be a map");
    for (const auto& entry : map) {
      const std::string key = entry.first.as<std::string>();
      bool ok = false;
      for (const auto& a : allowed) ok = ok || a == key;
      if (!ok) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(entry.first, "unknown key '" + key + "' in " + what + " (expected " + list + ")");
      }
    }
  }

  Scene read(const std::string& text) {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      throw std::runtime_error(file_ + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                               ": YAML syntax error: " + e.msg);
    }
    if (!root.IsMap()) fail(root, "a scene is a YAML map (name, seed, sensor, room, objects, ladders)");
    check_keys(root, {"name", "seed", "sensor", "room", "objects", "ladders", "doc"}, "the scene");
    Scene scene;
    scene.name = root["name"] ? root["name"].as<std::string>() : "";
    if (root["seed"]) scene.seed = static_cast<std::uint64_t>(number(root["seed"], "seed"));
    if (root["sensor"]) read_sensor(root["sensor"], scene.sensor);
    if (root["room"]) read_room(root["room"], scene);
    if (root["objects"]) {
      if (!root["objects"].IsSequence()) fail(root["objects"], "'objects' must be a list");
      for (const auto& item : root["objects"]) scene.objects.push_back(read_object(item));
    }
    if (root["ladders"]) {
      if (!root["ladders"].IsSequence()) fail(root["ladders"], "'ladders' must be a list");
      for (const auto& item : root["ladders"]) scene.ladders.push_back(read_ladder(item));
    }
    return scene;
  }

 private:
  void read_sensor(const YAML::Node& node, SensorSpec& s) const {
    check_keys(node, {"height_m", "pitch_deg", "fov_deg", "beam_step_deg", "spin_range_deg", "spin_step_deg",
                      "range_min_m", "range_max_m", "noise_sigma_m", "mixed_pixel_probability", "mixed_pixel_jump_m"},
               "sensor");
    auto get = [&](const char* key, double& value, bool must_be_positive) {
      if (!node[key]) return;
      value = must_be_positive ? positive(node[key], key) : number(node[key], key);
    };
    get("height_m", s.height_m, true);
    get("pitch_deg", s.pitch_deg, false);
    get("fov_deg", s.fov_deg, true);
    get("beam_step_deg", s.beam_step_deg, true);
    get("spin_range_deg", s.spin_range_deg, true);
    get("spin_step_deg", s.spin_step_deg, true);
    get("range_min_m", s.range_min_m, false);
    get("range_max_m", s.range_max_m, true);
    get("noise_sigma_m", s.noise_sigma_m, false);
    get("mixed_pixel_probability", s.mixed_pixel_probability, false);
    get("mixed_pixel_jump_m", s.mixed_pixel_jump_m, true);
    if (s.noise_sigma_m < 0) fail(node["noise_sigma_m"], "noise_sigma_m must not be negative");
    if (s.mixed_pixel_probability < 0 || s.mixed_pixel_probability > 1)
      fail(node["mixed_pixel_probability"], "mixed_pixel_probability must be from 0 to 1");
    if (s.fov_deg > 360) fail(node["fov_deg"], "fov_deg must be at most 360");
    const double lines = s.spin_range_deg / s.spin_step_deg, beams = s.fov_deg / s.beam_step_deg;
    if (lines * beams > 2e7) fail(node, "the sensor would cast more than 20 million rays; use larger steps");
  }

  void read_room(const YAML::Node& node, Scene& scene) const {
    // A floor, and four walls around [x_min, x_max] x [y_min, y_max].
    check_keys(node, {"x_m", "y_m", "wall_height_m", "walls"}, "room");
    const auto x = node["x_m"] ? numbers(node["x_m"], 2, "x_m") : std::vector<double>{-3, 6};
    const auto y = node["y_m"] ? numbers(node["y_m"], 2, "y_m") : std::vector<double>{-4, 4};
    const double h = node["wall_height_m"] ? positive(node["wall_height_m"], "wall_height_m") : 3.0;
    const bool walls = node["walls"] ? node["walls"].as<bool>() : true;
    if (x[0] >= x[1] || y[0] >= y[1]) fail(node, "room x_m and y_m must be [min, max] with min < max");
    SceneObject floor{"floor", {}};
    Primitive plane;
    plane.kind = Primitive::Kind::Plane;
    floor.parts.push_back(plane);
    scene.objects.push_back(floor);
    if (!walls) return;
    const double t = 0.1;
    auto wall = [&](double cx, double cy, double sx, double sy) {
      Primitive box;
      box.pose.translation() = Eigen::Vector3d(cx, cy, 0.5 * h);
      box.half_size = Eigen::Vector3d(0.5 * sx, 0.5 * sy, 0.5 * h);
      scene.objects.push_back({"wall", {box}});
    };
    wall(x[1] + 0.5 * t, 0.5 * (y[0] + y[1]), t, y[1] - y[0] + 2 * t);
    wall(x[0] - 0.5 * t, 0.5 * (y[0] + y[1]), t, y[1] - y[0] + 2 * t);
    wall(0.5 * (x[0] + x[1]), y[1] + 0.5 * t, x[1] - x[0], t);
    wall(0.5 * (x[0] + x[1]), y[0] - 0.5 * t, x[1] - x[0], t);
  }

  SceneObject read_object(const YAML::Node& node) const {
    if (!node.IsMap() || !node["type"]) fail(node, "an object needs a 'type' (box, wall, drum, pipe)");
    const std::string type = node["type"].as<std::string>();
    SceneObject object{type, {}};
    Primitive p;
    if (type == "box" || type == "wall") {
      check_keys(node, {"type", "center_m", "size_m", "yaw_deg"}, type);
      if (!node["center_m"] || !node["size_m"]) fail(node, type + " needs center_m [x, y, z] and size_m [x, y, z]");
      const auto c = numbers(node["center_m"], 3, "center_m");
      const auto s = numbers(node["size_m"], 3, "size_m");
      for (double v : s)
        if (!(v > 0)) fail(node["size_m"], "size_m must be positive");
      p.pose.translation() = Eigen::Vector3d(c[0], c[1], c[2]);
      p.pose.linear() = Eigen::AngleAxisd(rad(node["yaw_deg"] ? number(node["yaw_deg"], "yaw_deg") : 0), Eigen::Vector3d::UnitZ()).toRotationMatrix();
      p.half_size = 0.5 * Eigen::Vector3d(s[0], s[1], s[2]);
    } else if (type == "drum") {
      check_keys(node, {"type", "center_m", "radius_m", "height_m"}, type);
      if (!node["center_m"] || !node["radius_m"] || !node["height_m"]) fail(node, "drum needs center_m [x, y], radius_m and height_m");
      const auto c = numbers(node["center_m"], 2, "center_m");
      p.kind = Primitive::Kind::Cylinder;
      p.radius = positive(node["radius_m"], "radius_m");
      p.half_length = 0.5 * positive(node["height_m"], "height_m");
      p.pose.translation() = Eigen::Vector3d(c[0], c[1], p.half_length);
    } else if (type == "pipe") {
      check_keys(node, {"type", "from_m", "to_m", "radius_m"}, type);
      if (!node["from_m"] || !node["to_m"] || !node["radius_m"]) fail(node, "pipe needs from_m, to_m and radius_m");
      const auto a = numbers(node["from_m"], 3, "from_m");
      const auto b = numbers(node["to_m"], 3, "to_m");
      const Eigen::Vector3d pa(a[0], a[1], a[2]), pb(b[0], b[1], b[2]);
      if ((pb - pa).norm() < 1e-6) fail(node, "pipe from_m and to_m must differ");
      p.kind = Primitive::Kind::Cylinder;
      p.radius = positive(node["radius_m"], "radius_m");
      p.half_length = 0.5 * (pb - pa).norm();
      p.pose.translation() = 0.5 * (pa + pb);
      p.pose.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), pb - pa).toRotationMatrix();
    } else {
      fail(node["type"], "unknown object type '" + type + "' (expected box, wall, drum, pipe)");
    }
    object.parts.push_back(p);
    return object;
  }

  LadderPlacement read_ladder(const YAML::Node& node) const {
    check_keys(node, {"position_m", "yaw_deg", "lean_deg", "model"}, "ladder");
    LadderPlacement ladder;
    if (node["position_m"]) {
      const auto p = numbers(node["position_m"], 2, "position_m");
      ladder.x_m = p[0];
      ladder.y_m = p[1];
    }
    if (node["yaw_deg"]) ladder.yaw_deg = number(node["yaw_deg"], "yaw_deg");
    if (node["lean_deg"]) ladder.lean_deg = number(node["lean_deg"], "lean_deg");
    if (ladder.lean_deg < 0 || ladder.lean_deg > 45) fail(node["lean_deg"], "lean_deg must be from 0 to 45");
    if (const auto m = node["model"]) {
      check_keys(m, {"inner_width_m", "height_m", "rail_depth_m", "rail_width_m", "rung_pitch_m", "first_rung_m",
                     "rung_diameter_m", "square_rungs"},
                 "ladder model");
      auto get = [&](const char* key, double& value) {
        if (m[key]) value = positive(m[key], key);
      };
      LadderSpec& s = ladder.spec;
      get("inner_width_m", s.inner_width_m);
      get("height_m", s.height_m);
      get("rail_depth_m", s.rail_depth_m);
      get("rail_width_m", s.rail_width_m);
      get("rung_pitch_m", s.rung_pitch_m);
      get("first_rung_m", s.first_rung_m);
      get("rung_diameter_m", s.rung_diameter_m);
      if (m["square_rungs"]) s.square_rungs = m["square_rungs"].as<bool>();
      if (s.rung_diameter_m >= s.rung_pitch_m) fail(m, "rung_diameter_m must be smaller than rung_pitch_m");
    }
    return ladder;
  }

  std::string file_;
};

}  // namespace

Eigen::Isometry3d LadderPlacement::floor_model() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(x_m, y_m, 0.0);
  // Yaw turns the model about the vertical; lean tilts it about its own x
  // axis so the top moves to -y, away from the climbing face.
  T.linear() = (Eigen::AngleAxisd(rad(yaw_deg), Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(rad(lean_deg), Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return T;
}

Eigen::Isometry3d Scene::floor_sensor() const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(0, 0, sensor.height_m);
  T.linear() = Eigen::AngleAxisd(rad(sensor.pitch_deg), Eigen::Vector3d::UnitY()).toRotationMatrix();
  return T;
}

Scene parse_scene(const std::string& yaml_text, const std::string& file) { return SceneReader(file).read(yaml_text); }

Scene load_scene(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read scene file");
  std::ostringstream text;
  text << in.rdbuf();
  Scene scene = parse_scene(text.str(), path);
  if (scene.name.empty()) {
    const auto slash = path.find_last_of('/');
    std::string base = path.substr(slash == std::string::npos ? 0 : slash + 1);
    scene.name = base.substr(0, base.find('.'));
  }
  return scene;
}

std::vector<SceneObject> scene_solids(const Scene& scene) {
  std::vector<SceneObject> solids = scene.objects;
  for (const auto& ladder : scene.ladders) {
    SceneObject object{"ladder", ladder_primitives(ladder.spec)};
    const Eigen::Isometry3d T = ladder.floor_model();
    for (auto& part : object.parts) part.pose = T * part.pose;
    solids.push_back(std::move(object));
  }
  return solids;
}

}  // namespace ladderflow::sim
