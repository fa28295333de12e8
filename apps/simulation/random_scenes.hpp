// The seeded random benchmark set. The default variety: a level line
// scanner, ladders from 1 to 6 m at any yaw, lean 0 to 20 deg, 0 to 8
// clutter objects (some in front of the ladder, for partial occlusion),
// range noise 0.5 to 3 cm, and scenes with no ladder. The real variety
// (random_scenes_real.cpp) adds sensor attitudes, the spinning lidar and
// ladders fixed to flat and round walls.
#pragma once

#include <cstdint>
#include <string>

namespace ladderflow::sim {

enum class SceneVariety {
  Default,  // today's draw, unchanged: the set results.md measures
  Real,     // tilted sensors, both sensor kinds, free and fixed ladders
};

struct RandomSceneOptions {
  std::uint64_t seed = 1;
  double no_ladder_fraction = 0.1;
  SceneVariety variety = SceneVariety::Default;
};

// The tilt bins of the real variety (deg): scene k's sensor is tilted
// within 2.5 deg of kTiltBins[k % 5] (0 to 2.5 deg for the first).
inline constexpr double kTiltBins[] = {0, 10, 20, 30, 45};

// The YAML text of scene number `index` of the set (same seed and index,
// same text).
std::string random_scene_yaml(const RandomSceneOptions& options, int index);

// The real variety's scene (random_scene_yaml calls it for that variety).
std::string random_real_scene_yaml(const RandomSceneOptions& options, int index);

}  // namespace ladderflow::sim
