// ladderflow: runs, checks and inspects dataflow graphs of point-cloud
// plugins. Exit status: 0 success (also when no ladder is found), 1 a
// failure while running, 2 a usage or graph-validation error.
#include <cstdlib>
#include <iostream>
#include <map>

#include "commands.hpp"
#include "process_memory.hpp"
#include "ladderflow/errors.hpp"

namespace {

const char* kUsage =
    "usage: ladderflow COMMAND [ARGS]\n"
    "\n"
    "commands:\n"
    "  run GRAPH.yaml       run a graph   [--param NAME=VALUE]... [--output RESULT.json] [--threads N] [--quiet]\n"
    "  track GRAPH.yaml     run a graph over a sequence of scans   --scenes DIR_OR_FILES... --output OUT.jsonl\n"
    "  validate GRAPH.yaml  check a graph without running it\n"
    "  plugins [TYPE]       list node types with their ports and parameters\n"
    "  dot GRAPH.yaml       print the graph for Graphviz (feedback edges dashed)\n"
    "  eval GRAPH.yaml      score a graph on simulated scans   --scenes DIR [--repeat N] [--paper-table]\n"
    "  simulate SCENE.yaml  ray cast scenes into scans with truth   --out DIR\n"
    "  random-scenes        write the seeded random benchmark set   --out DIR [--count N] [--seed S]\n"
    "  ladder-model OUT     write the parametric ladder as STL, PLY or OBJ\n"
    "  render CLOUD         draw a scan (and a result, a truth) to PNG   --out FILE.png\n"
    "\n"
    "Every command takes --plugin-path DIR (repeatable) and --help.\n"
    "Exit status: 0 success, 1 failure while running, 2 usage or graph error,\n"
    "130 interrupted (eval, track: what was done is written).\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace ladderflow::cli;
  if (!keep_scan_memory()) {
    std::cerr << "ladderflow: LADDERFLOW_MALLOC must be 'system' (glibc's defaults) or unset, not '"
              << std::getenv("LADDERFLOW_MALLOC") << "'\n";
    return 2;
  }
  const std::map<std::string, int (*)(const Args&)> commands{
      {"run", command_run},           {"validate", command_validate},
      {"plugins", command_plugins},   {"dot", command_dot},
      {"simulate", command_simulate}, {"random-scenes", command_random_scenes},
      {"ladder-model", command_ladder_model}, {"eval", command_eval},
      {"render", command_render},     {"track", command_track}};
  if (argc < 2) {
    std::cerr << kUsage;
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    std::cout << kUsage;
    return 0;
  }
  auto it = commands.find(name);
  if (it == commands.end()) {
    std::cerr << "ladderflow: unknown command '" << name << "'\n\n" << kUsage;
    return 2;
  }
  try {
    return it->second(Args(argv + 2, argv + argc));
  } catch (const ladderflow::Error& e) {
    std::cerr << "ladderflow " << name << ": " << e.what() << "\n";
    return e.exit_status();
  } catch (const std::exception& e) {
    std::cerr << "ladderflow " << name << ": " << e.what() << "\n";
    return 1;
  }
}
