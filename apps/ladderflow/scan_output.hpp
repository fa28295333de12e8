// Writes a simulated scan and its ground truth: DIR/NAME.pcd (through the
// io.write_cloud plugin), DIR/NAME.truth.json (docs/simulation.md) and,
// for a ladder whose dimensions are not the default model's, its model
// DIR/NAME.model.stl (NAME.ladderI.model.stl for the I-th ladder, I > 0).
#pragma once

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

ScanFiles write_scan_files(PluginRegistry& registry, const sim::Scene& scene, const sim::Scan& scan,
                           const std::string& out_dir, const std::string& scene_file);

}  // namespace ladderflow::cli
