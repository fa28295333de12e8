#include <cstdio>
#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "result_json.hpp"
#include "session.hpp"

namespace ladderflow::cli {

namespace {
const char* kHelp =
    "usage: ladderflow run GRAPH.yaml [--param NAME=VALUE]... [--output RESULT.json]\n"
    "                     [--threads N] [--quiet] [--plugin-path DIR]...\n"
    "\n"
    "Runs every pass of the graph. A line per node and pass goes to stderr\n"
    "(node, pass, points in and out, milliseconds) unless --quiet. The result\n"
    "(found, T_sensor_model, score, passes, timing_ms) is printed as JSON to\n"
    "stdout, or written atomically to --output.\n"
    "  --param NAME=VALUE  override a graph-level parameter (scene, model, seed, ...)\n"
    "  --threads N         worker threads (default: all cores); results do not depend on it\n";
}  // namespace

void print_node_line(const NodeRun& run) {
  if (run.skipped) return;
  const char* how = run.reused ? " (reused)" : run.from_last_run ? " (last scan's)" : run.given ? " (given)" : "";
  std::fprintf(stderr, "[pass %d] %-20s %-34s %9zu -> %9zu points %9.1f ms%s\n", run.pass, run.node.c_str(),
               run.type.c_str(), run.points_in, run.points_out, run.ms, how);
  for (const auto& note : run.notes) std::fprintf(stderr, "[pass %d] %-20s note: %s\n", run.pass, run.node.c_str(), note.c_str());
}

int command_run(const Args& args) {
  const auto line = parse_command_line(args, {"param", "output", "threads", "plugin-path"}, {"quiet", "help"});
  if (line.flag("help")) {
    std::cout << kHelp;
    return 0;
  }
  if (line.positionals.size() != 1) throw UsageError(std::string("run takes one graph file\n") + kHelp);
  const std::string output = line.option("output");
  if (!output.empty()) check_output_path(output);
  const int threads = line.integer_option("threads", 0, 0, 1024);

  SessionOptions options{line.all("plugin-path"), threads, {}};
  if (!line.flag("quiet")) options.on_node_done = print_node_line;
  Session session(line.positionals[0], line.graph_params(), options);
  const auto json = session.run().json;
  if (output.empty()) std::cout << json.dump(2) << "\n";
  else write_json_atomically(output, json);
  return 0;
}

}  // namespace ladderflow::cli
