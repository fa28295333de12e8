// Writes a simulated scan and its ground truth: DIR/NAME.pcd (through the
// io.write_cloud plugin) and DIR/NAME.truth.json (docs/simulation.md).
#pragma once

#include <string>

#include "laser_scanner.hpp"
#include "ladderflow/plugin_registry.hpp"

namespace ladderflow::cli {

struct ScanFiles {
  std::string scan;
  std::string truth;
};

ScanFiles write_scan_files(PluginRegistry& registry, const sim::Scene& scene, const sim::Scan& scan,
                           const std::string& out_dir, const std::string& scene_file);

}  // namespace ladderflow::cli
