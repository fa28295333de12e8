#include "random_scenes.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <random>

namespace ladderflow::sim {

namespace {

YAML::Node list(std::initializer_list<double> values) {
  YAML::Node node(YAML::NodeType::Sequence);
  for (double v : values) node.push_back(std::round(v * 1000.0) / 1000.0);
  node.SetStyle(YAML::EmitterStyle::Flow);
  return node;
}

double round3(double v) { return std::round(v * 1000.0) / 1000.0; }

}  // namespace

std::string random_scene_yaml(const RandomSceneOptions& options, int index) {
  if (options.variety == SceneVariety::Real) return random_real_scene_yaml(options, index);
  // One generator per scene, so scene k does not depend on how many came before.
  std::mt19937_64 rng(options.seed * 1000003ULL + static_cast<std::uint64_t>(index));
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  auto integer = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };

  YAML::Node scene;
  char name[64];
  std::snprintf(name, sizeof(name), "random_%03d", index);
  scene["name"] = name;
  scene["seed"] = options.seed * 7919ULL + static_cast<std::uint64_t>(index);
  YAML::Node sensor;
  sensor["height_m"] = round3(uniform(1.0, 1.4));
  sensor["noise_sigma_m"] = round3(uniform(0.005, 0.03));
  scene["sensor"] = sensor;

  const bool has_ladder = uniform(0, 1) >= options.no_ladder_fraction;
  const double distance = uniform(1.0, 6.0);
  const double bearing = uniform(-0.5, 0.5);  // radians off the optical axis
  const double lx = distance * std::cos(bearing), ly = distance * std::sin(bearing);

  YAML::Node room;
  room["x_m"] = list({-uniform(1.5, 3.0), std::max(lx, 1.0) + uniform(1.5, 4.0)});
  room["y_m"] = list({-uniform(3.0, 6.0), uniform(3.0, 6.0)});
  room["wall_height_m"] = round3(uniform(2.8, 4.0));
  scene["room"] = room;

  YAML::Node objects(YAML::NodeType::Sequence);
  const int clutter = integer(0, 8);
  for (int i = 0; i < clutter; ++i) {
    YAML::Node object;
    // Half the clutter stands near the ladder's line of sight.
    const bool near = has_ladder && i % 2 == 0;
    double x, y;
    int tries = 0;
    do {
      x = near ? lx * uniform(0.3, 1.3) : uniform(0.5, lx + 3.0);
      y = near ? ly * uniform(0.3, 1.3) + uniform(-1.5, 1.5) : uniform(-4.0, 4.0);
    } while (has_ladder && std::hypot(x - lx, y - ly) < 0.7 && ++tries < 50);
    if (has_ladder && std::hypot(x - lx, y - ly) < 0.7) continue;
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
        object["type"] = "pipe";
        object["from_m"] = list({x - 0.5 * len * std::cos(a), y - 0.5 * len * std::sin(a), z});
        object["to_m"] = list({x + 0.5 * len * std::cos(a), y + 0.5 * len * std::sin(a), z});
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
    ladder["yaw_deg"] = round3(uniform(-180, 180));
    ladder["lean_deg"] = round3(uniform(0, 20));
    ladders.push_back(ladder);
  }
  scene["ladders"] = ladders;

  YAML::Emitter out;
  out << scene;
  return std::string("# Random benchmark scene (ladderflow random-scenes)\n") + out.c_str() + "\n";
}

}  // namespace ladderflow::sim
