#include "scene.hpp"

#include <yaml-cpp/yaml.h>

#include "fixed_ladder.hpp"
#include "scene_yaml.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace ladderflow::sim {

namespace {

double rad(double deg) { return deg * M_PI / 180.0; }

class SceneReader : public SceneYaml {
 public:
  using SceneYaml::SceneYaml;

  Scene read(const std::string& text, const std::string& file) {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      throw std::runtime_error(file + ":" + std::to_string(e.mark.line + 1) + ":" + std::to_string(e.mark.column + 1) +
                               ": YAML syntax error: " + e.msg);
    }
    if (!root.IsMap()) fail(root, "a scene is a YAML map (name, seed, sensor, room, objects, ladders)");
    check_keys(root, {"name", "seed", "sensor", "room", "objects", "ladders", "sequence", "doc"}, "the scene");
    Scene scene;
    scene.name = root["name"] ? SceneYaml::text(root["name"], "name") : "";
    if (root["seed"]) {
      const double seed = number(root["seed"], "seed");
      if (seed < 0 || seed >= 18446744073709551616.0 || seed != std::floor(seed))
        fail(root["seed"], "seed must be a whole number from 0 to 2^64 - 1");
      scene.seed = static_cast<std::uint64_t>(seed);
    }
    if (root["sensor"]) read_sensor(*this, root["sensor"], scene.sensor);
    // After the sensor: the sway's bob is checked against its height.
    if (root["sequence"]) scene.sequence = read_sequence(*this, root["sequence"], scene.sensor);
    if (root["room"]) read_room(root["room"], scene);
    if (root["objects"]) {
      if (!root["objects"].IsSequence()) fail(root["objects"], "'objects' must be a list");
      for (const auto& item : root["objects"]) scene.objects.push_back(read_object(item));
    }
    // After the room and the objects: a fixed ladder is put on their walls.
    if (root["ladders"]) {
      if (!root["ladders"].IsSequence()) fail(root["ladders"], "'ladders' must be a list");
      for (const auto& item : root["ladders"]) scene.ladders.push_back(read_ladder(*this, item, scene.objects));
    }
    return scene;
  }

 private:
  static SceneObject floor() {
    Primitive plane;
    plane.kind = Primitive::Kind::Plane;
    return {"floor", {plane}};
  }

  // The side of a vertical cylinder standing on the floor.
  static Primitive curved_wall(double cx, double cy, double radius, double height) {
    Primitive wall;
    wall.kind = Primitive::Kind::CurvedWall;
    wall.pose.translation() = Eigen::Vector3d(cx, cy, 0.5 * height);
    wall.radius = radius;
    wall.half_length = 0.5 * height;
    return wall;
  }

  void read_room(const YAML::Node& node, Scene& scene) const {
    if (!node.IsMap()) fail(node, "room must be a map");
    const std::string shape = node["shape"] ? word(node["shape"], {"box", "round"}, "room shape") : "box";
    if (shape == "round") {
      // A floor inside a round tower or tank.
      check_keys(node, {"shape", "center_m", "radius_m", "height_m"}, "a round room");
      const auto c = node["center_m"] ? numbers(node["center_m"], 2, "center_m") : std::vector<double>{0, 0};
      if (!node["radius_m"]) fail(node, "a round room needs radius_m");
      const double r = positive(node["radius_m"], "radius_m");
      const double h = node["height_m"] ? positive(node["height_m"], "height_m") : 6.0;
      scene.objects.push_back(floor());
      scene.objects.push_back({"round_wall", {curved_wall(c[0], c[1], r, h)}});
      return;
    }
    // A floor, and four walls around [x_min, x_max] x [y_min, y_max].
    check_keys(node, {"shape", "x_m", "y_m", "wall_height_m", "walls"}, "room");
    const auto x = node["x_m"] ? numbers(node["x_m"], 2, "x_m") : std::vector<double>{-3, 6};
    const auto y = node["y_m"] ? numbers(node["y_m"], 2, "y_m") : std::vector<double>{-4, 4};
    const double h = node["wall_height_m"] ? positive(node["wall_height_m"], "wall_height_m") : 3.0;
    const bool walls = node["walls"] ? boolean(node["walls"], "walls") : true;
    if (x[0] >= x[1] || y[0] >= y[1]) fail(node, "room x_m and y_m must be [min, max] with min < max");
    scene.objects.push_back(floor());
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
    const char* kTypes = "box, wall, drum, pipe, curved_wall";
    if (!node.IsMap() || !node["type"]) fail(node, std::string("an object needs a 'type' (") + kTypes + ")");
    const std::string type = text(node["type"], "an object's type");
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
    } else if (type == "curved_wall") {
      // A tank or tower wall standing on the floor, seen from inside or out.
      check_keys(node, {"type", "center_m", "radius_m", "height_m"}, type);
      if (!node["center_m"] || !node["radius_m"] || !node["height_m"])
        fail(node, "curved_wall needs center_m [x, y], radius_m and height_m");
      const auto c = numbers(node["center_m"], 2, "center_m");
      p = curved_wall(c[0], c[1], positive(node["radius_m"], "radius_m"), positive(node["height_m"], "height_m"));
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
      fail(node["type"], "unknown object type '" + type + "' (expected " + kTypes + ")");
    }
    object.parts.push_back(p);
    return object;
  }
};

}  // namespace

void SceneYaml::fail(const YAML::Node& node, const std::string& message) const {
  const auto mark = node.Mark();
  throw std::runtime_error(file_ + (mark.is_null() ? "" : ":" + std::to_string(mark.line + 1) + ":" +
                                                             std::to_string(mark.column + 1)) +
                           ": " + message);
}

double SceneYaml::number(const YAML::Node& node, const std::string& what) const {
  try {
    if (!node.IsScalar()) fail(node, what + " must be a number");
    const double v = node.as<double>();
    if (!std::isfinite(v)) fail(node, what + " must be a finite number");
    return v;
  } catch (const YAML::Exception&) {
    fail(node, what + " must be a number, not '" + node.Scalar() + "'");
  }
}

std::string SceneYaml::text(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a single value, not a list or a map");
  return node.Scalar();
}

std::vector<double> SceneYaml::numbers(const YAML::Node& node, std::size_t n, const std::string& what) const {
  if (!node.IsSequence() || node.size() != n) fail(node, what + " must be a list of " + std::to_string(n) + " numbers");
  std::vector<double> out;
  for (const auto& item : node) out.push_back(number(item, what));
  return out;
}

double SceneYaml::positive(const YAML::Node& node, const std::string& what) const {
  const double v = number(node, what);
  if (!(v > 0)) fail(node, what + " must be positive");
  return v;
}

int SceneYaml::integer(const YAML::Node& node, int min, int max, const std::string& what) const {
  const double v = number(node, what);
  if (v != std::floor(v) || v < min || v > max)
    fail(node, what + " must be a whole number from " + std::to_string(min) + " to " + std::to_string(max));
  return static_cast<int>(v);
}

std::string SceneYaml::word(const YAML::Node& node, const std::vector<std::string>& allowed, const std::string& what) const {
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  if (!node.IsScalar()) fail(node, what + " must be one of " + list);
  const std::string value = node.Scalar();
  for (const auto& a : allowed)
    if (a == value) return value;
  fail(node, "unknown " + what + " '" + value + "' (expected " + list + ")");
}

bool SceneYaml::boolean(const YAML::Node& node, const std::string& what) const {
  try {
    if (node.IsScalar()) return node.as<bool>();
  } catch (const YAML::Exception&) {
  }
  fail(node, what + " must be true or false");
}

void SceneYaml::check_keys(const YAML::Node& map, const std::vector<std::string>& allowed, const std::string& what) const {
  if (!map.IsMap()) fail(map, what + " must be a map");
  for (const auto& entry : map) {
    const std::string key = text(entry.first, "a key of " + what);
    bool ok = false;
    for (const auto& a : allowed) ok = ok || a == key;
    if (!ok) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(entry.first, "unknown key '" + key + "' in " + what + " (expected " + list + ")");
    }
  }
}

std::string sensor_type_name(SensorType type) {
  return type == SensorType::SpinningLidar ? "spinning_lidar" : "line_scanner";
}
std::string mounting_name(Mounting mounting) { return mounting == Mounting::Fixed ? "fixed" : "free"; }
std::string wall_kind_name(WallKind wall) {
  return wall == WallKind::Flat ? "flat" : wall == WallKind::Round ? "round" : "none";
}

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
  T.translation() = Eigen::Vector3d(sensor.x_m, sensor.y_m, sensor.height_m);
  // With roll and yaw 0 the two extra factors are exact identities, so a
  // level or only pitched sensor casts the same rays, bit for bit, as
  // before they existed.
  // (Matrices, not a quaternion product, for the same reason.)
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(rad(sensor.yaw_deg), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d pitch = Eigen::AngleAxisd(rad(sensor.pitch_deg), Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d roll = Eigen::AngleAxisd(rad(sensor.roll_deg), Eigen::Vector3d::UnitX()).toRotationMatrix();
  T.linear() = yaw * pitch * roll;
  return T;
}

Eigen::Vector3d Scene::gravity_sensor() const {
  return floor_sensor().linear().transpose() * Eigen::Vector3d(0, 0, -1);
}

double Scene::tilt_deg() const {
  const double cosine = std::clamp(-gravity_sensor().z(), -1.0, 1.0);
  return std::acos(cosine) * 180.0 / M_PI;
}

Scene parse_scene(const std::string& yaml_text, const std::string& file) { return SceneReader(file).read(yaml_text, file); }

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
  // After every ladder, so that ladder i stays solid objects.size() + i.
  for (const auto& ladder : scene.ladders)
    for (auto& object : mounting_solids(ladder)) solids.push_back(std::move(object));
  return solids;
}

}  // namespace ladderflow::sim
