#include <cstdio>
#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "graph_session.hpp"
#include "ladderflow/executor.hpp"
#include "result_json.hpp"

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

  GraphSession session = load_graph(line.positionals[0], line.graph_params(), line.all("plugin-path"));
  Executor executor(session.graph);
  RunOptions options;
  options.threads = threads;
  if (!line.flag("quiet")) {
    options.on_node_done = [](const NodeRun& run) {
      std::fprintf(stderr, "[pass %d] %-20s %-34s %9zu -> %9zu points %9.1f ms%s\n", run.pass, run.node.c_str(),
                   run.type.c_str(), run.points_in, run.points_out, run.ms, run.reused ? " (reused)" : "");
      for (const auto& note : run.notes) std::fprintf(stderr, "[pass %d] %-20s note: %s\n", run.pass, run.node.c_str(), note.c_str());
    };
  }
  const RunResult result = executor.run(options);
  const auto json = result_to_json(session.graph, result);
  if (output.empty()) std::cout << json.dump(2) << "\n";
  else write_json_atomically(output, json);
  return 0;
}

}  // namespace ladderflow::cli
