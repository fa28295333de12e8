#include <filesystem>
#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "ladderflow/errors.hpp"
#include "scan_output.hpp"

namespace ladderflow::cli {

int command_simulate(const Args& args) {
  const auto line = parse_command_line(args, {"out", "plugin-path", "seed"}, {"help"});
  if (line.flag("help") || line.positionals.empty()) {
    std::cout << "usage: ladderflow simulate SCENE.yaml... --out DIR [--seed N]\n"
                 "Ray casts each scene with its sensor (the spinning line scanner, or a spinning\n"
                 "lidar) and writes DIR/NAME.pcd (sensor frame) and DIR/NAME.truth.json (the sensor,\n"
                 "its gravity direction and tilt, T_sensor_model and the mounting of each ladder),\n"
                 "and DIR/NAME.model.stl for a ladder that is not the default model.\n"
                 "A scene with a `sequence:` (a walking, turning, swaying sensor) gives one scan\n"
                 "and truth a frame: DIR/NAME_f000.pcd, DIR/NAME_f000.truth.json, ... in time order.\n"
                 "--seed replaces the scenes' own seeds (noise and mixed pixels).\n";
    return line.flag("help") ? 0 : 2;
  }
  const std::string out = line.option("out");
  if (out.empty()) throw UsageError("simulate needs --out DIR");
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (!std::filesystem::is_directory(out)) throw UsageError(out + ": cannot create the output folder");
  const int seed = line.integer_option("seed", -1, 0, 2147483647);
  PluginRegistry registry(PluginRegistry::default_search_dirs(line.all("plugin-path")));
  for (const auto& path : line.positionals) {
    sim::Scene scene;
    try {
      scene = sim::load_scene(path);
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());
    }
    if (seed >= 0) scene.seed = static_cast<std::uint64_t>(seed);
    if (scene.sequence) {
      write_sequence_files(registry, scene, out, path, [](const ScanFiles& files, const sim::Scan& scan) {
        std::cerr << files.scan << ": " << scan.cloud.size() << " points\n";
      });
      continue;
    }
    const auto scan = sim::simulate_scan(scene);
    const auto files = write_scan_files(registry, scene, scan, out, path);
    std::cerr << files.scan << ": " << scan.cloud.size() << " points\n";
  }
  return 0;
}

}  // namespace ladderflow::cli
