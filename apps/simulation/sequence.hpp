// A sequence of scans for tracking: the scene's world seen from a sensor
// that walks, turns and sways (the scene's `sequence:`), one scan a frame.
// Frame k is taken at k / rate_hz seconds; frame 0 is the scene's own
// `sensor:` pose and seed, so it is the scan `simulate` makes of the scene
// without its `sequence:`. No motion within a scan: each is cast from the
// one pose of its frame.
#pragma once

#include <cstdint>
#include <string>

#include "scene.hpp"

namespace ladderflow::sim {

// The sensor's pose at `time_s` into the sequence (position, height and
// attitude; the beam pattern, range and noise are the scene's).
SensorSpec sequence_sensor(const Scene& scene, double time_s);

// The scene as frame `frame` sees it: the same world, the sensor at the
// frame's pose, the frame's seed and name, and no `sequence:`.
Scene sequence_frame(const Scene& scene, int frame);

// "NAME_f007": zero-padded to the digits of the last frame (3 at least), so
// that the frames' files sort by name in time order.
std::string frame_name(const std::string& sequence_name, int frame, int frames);

// Frame 0 keeps the scene's seed; every other frame's noise and mixed
// pixels are drawn from a seed mixed from the scene's and the frame index.
std::uint64_t frame_seed(std::uint64_t scene_seed, int frame);

}  // namespace ladderflow::sim
