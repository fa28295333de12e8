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

// The YAML text of sequence number `index` of the random sequences
// (random-scenes --sequences; random_sequences.cpp): a scene with a ladder
// and a `sequence:` of `frames` scans at 10 Hz, the sensor walking from 3
// to 8 m toward the ladder to 1 to 1.5 m from it, turning and swaying.
// `no_ladder_fraction` does not apply: every sequence has its ladder. The
// variety chooses the sensor, the ladder and the room as for one scan.
// Same options, index and frames, same text; its own random stream, so the
// scene sets are not changed by it.
std::string random_sequence_yaml(const RandomSceneOptions& options, int index, int frames);

// Every third sequence (index 2, 5, 8, ...) looks away from its ladder
// and back early in the walk, with the line scanner, long enough that the
// ladder is out of view for a few frames: what a tracker must survive.
inline bool random_sequence_looks_away(int index) { return index % 3 == 2; }

// The line scanner sees nothing within this angle of its -x (its spin
// leaves a cone behind it): a look away hides the ladder in it.
inline constexpr double kLineScannerBlindConeDeg = 45.0;

}  // namespace ladderflow::sim
