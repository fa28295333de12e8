// The seeded random benchmark set: ladders from 1 to 6 m at any yaw, lean
// 0 to 20 deg, 0 to 8 clutter objects (some in front of the ladder, for
// partial occlusion), range noise 0.5 to 3 cm, and scenes with no ladder.
#pragma once

#include <cstdint>
#include <string>

namespace ladderflow::sim {

struct RandomSceneOptions {
  std::uint64_t seed = 1;
  double no_ladder_fraction = 0.1;
};

// The YAML text of scene number `index` of the set (same seed and index,
// same text).
std::string random_scene_yaml(const RandomSceneOptions& options, int index);

}  // namespace ladderflow::sim
