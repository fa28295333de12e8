#include <filesystem>
#include <fstream>
#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "ladderflow/errors.hpp"
#include "random_scenes.hpp"
#include "scan_output.hpp"

namespace ladderflow::cli {

namespace {

// The random sequences: DIR/seq_###/seq_###.yaml and its frames beside it,
// a folder a sequence, so that `eval --scenes DIR/seq_###` scores one.
void write_random_sequences(PluginRegistry& registry, const sim::RandomSceneOptions& options, int count, int frames,
                            bool scans, const std::string& out) {
  for (int i = 0; i < count; ++i) {
    char name[64];
    std::snprintf(name, sizeof(name), "seq_%03d", i);
    const std::string dir = out + "/" + name;
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!std::filesystem::is_directory(dir)) throw RunError(dir + ": cannot create the sequence's folder");
    const std::string path = dir + "/" + name + ".yaml";
    std::ofstream(path) << sim::random_sequence_yaml(options, i, frames);
    if (!scans) continue;
    write_sequence_files(registry, sim::load_scene(path), dir, path);
    std::cerr << dir << ": " << frames << " frames\n";
  }
}

}  // namespace

int command_random_scenes(const Args& args) {
  const auto line = parse_command_line(
      args, {"out", "count", "seed", "no-ladder-fraction", "variety", "frames", "plugin-path"},
      {"help", "no-scans", "sequences"});
  if (line.flag("help") || !line.positionals.empty()) {
    std::cout << "usage: ladderflow random-scenes --out DIR [--count N] [--seed S] [--no-ladder-fraction F]\n"
                 "                                [--variety default|real] [--no-scans]\n"
                 "       ladderflow random-scenes --out DIR --sequences [--count N] [--seed S] [--frames F]\n"
                 "                                [--variety default|real] [--no-scans]\n"
                 "Writes the seeded random benchmark set: N scene files (DIR/random_###.yaml)\n"
                 "and, unless --no-scans, their scans and truth files beside them.\n"
                 "--variety real draws sensor attitudes (tilt bins 0, 10, 20, 30, 45 deg in turn),\n"
                 "the line scanner or a spinning lidar, and free-standing ladders or ladders fixed\n"
                 "to a flat wall or inside a round tower; default: the level line scanner and\n"
                 "free-standing ladders (the set docs/results.md measures).\n"
                 "--sequences writes N sequences for tracking instead, each in its own folder\n"
                 "DIR/seq_###/ (its scene file and its frames, seq_###_f000.pcd and .truth.json ...):\n"
                 "F frames (60 by default) at 10 Hz of a sensor walking from 3 to 8 m toward a\n"
                 "ladder to 1 to 1.5 m from it, turning and swaying; every third one (seq_002,\n"
                 "seq_005, ...) looks away and back, so the ladder is out of view for a few frames.\n";
    return line.flag("help") ? 0 : 2;
  }
  const std::string out = line.option("out");
  if (out.empty()) throw UsageError("random-scenes needs --out DIR");
  const int count = line.integer_option("count", 100, 1, 100000);
  const bool sequences = line.flag("sequences");
  if (!sequences && !line.option("frames").empty()) throw UsageError("--frames is for --sequences");
  if (sequences && !line.option("no-ladder-fraction").empty())
    throw UsageError("--no-ladder-fraction does not apply to --sequences: every sequence walks up to its ladder");
  const int frames = line.integer_option("frames", 60, 2, 10000);
  sim::RandomSceneOptions options;
  options.seed = static_cast<std::uint64_t>(line.integer_option("seed", 1, 0, 2147483647));
  const std::string fraction = line.option("no-ladder-fraction", "0.1");
  try {
    options.no_ladder_fraction = std::stod(fraction);
  } catch (const std::exception&) {
    throw UsageError("--no-ladder-fraction takes a number from 0 to 1, not '" + fraction + "'");
  }
  if (options.no_ladder_fraction < 0 || options.no_ladder_fraction > 1)
    throw UsageError("--no-ladder-fraction takes a number from 0 to 1, not '" + fraction + "'");
  const std::string variety = line.option("variety", "default");
  if (variety == "real") options.variety = sim::SceneVariety::Real;
  else if (variety != "default") throw UsageError("--variety takes default or real, not '" + variety + "'");
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (!std::filesystem::is_directory(out)) throw UsageError(out + ": cannot create the output folder");
  PluginRegistry registry(PluginRegistry::default_search_dirs(line.all("plugin-path")));
  if (sequences) {
    write_random_sequences(registry, options, count, frames, !line.flag("no-scans"), out);
    std::cerr << "wrote " << count << " sequences to " << out << "\n";
    return 0;
  }
  for (int i = 0; i < count; ++i) {
    const std::string yaml = sim::random_scene_yaml(options, i);
    char name[64];
    std::snprintf(name, sizeof(name), "random_%03d.yaml", i);
    const std::string path = out + "/" + name;
    std::ofstream(path) << yaml;
    if (line.flag("no-scans")) continue;
    const sim::Scene scene = sim::load_scene(path);
    write_scan_files(registry, scene, sim::simulate_scan(scene), out, path);
  }
  std::cerr << "wrote " << count << " scenes to " << out << "\n";
  return 0;
}

}  // namespace ladderflow::cli
