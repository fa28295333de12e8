// Writes a simulated scan and its ground truth: DIR/NAME.pcd (through the
// io.write_cloud plugin), DIR/NAME.truth.json (docs/simulation.md) and,
// for a ladder whose dimensions are not the default model's, its model
// DIR/NAME.model.stl (NAME.ladderI.model.stl for the I-th ladder, I > 0).
// A scene with a `sequence:` gives one scan and truth a frame, named
// NAME_f000, NAME_f001, ... (sequence.hpp).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "laser_scanner.hpp"
#include "ladderflow/plugin_registry.hpp"

namespace ladderflow::cli {

struct ScanFiles {
  std::string scan;
  std::string truth;
  std::vector<std::string> models;  // the ladder models written, if any
};

// Which frame of which sequence a scan is: its truth says so in
// `sequence`, and its ladder models are the sequence's, written once.
struct SequenceFrameInfo {
  std::string name;  // the sequence's (its scene's) name
  int frame = 0;
  int frames = 1;
  double rate_hz = 10.0;
};

// `frame` is null for a scan on its own.
ScanFiles write_scan_files(PluginRegistry& registry, const sim::Scene& scene, const sim::Scan& scan,
                           const std::string& out_dir, const std::string& scene_file,
                           const SequenceFrameInfo* frame = nullptr);

// Simulates and writes every frame of the sequence of `scene` (which has
// a `sequence:`), in time order; calls `written` after each frame.
std::vector<ScanFiles> write_sequence_files(PluginRegistry& registry, const sim::Scene& scene,
                                            const std::string& out_dir, const std::string& scene_file,
                                            const std::function<void(const ScanFiles&, const sim::Scan&)>& written = {});

}  // namespace ladderflow::cli
