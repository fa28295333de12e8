// Helpers shared by the tests: the build's plugin registry, graphs from
// inline YAML, running the CLI, and the optional ../shared data.
#pragma once

#include <gtest/gtest.h>

#include <fstream>

#include <memory>
#include <string>

#include "ladderflow/executor.hpp"
#include "ladderflow/graph.hpp"
#include "ladderflow/plugin_registry.hpp"
#include "ladderflow/validated_graph.hpp"

namespace ladderflow::test {

// The build's plugins (found beside the framework library).
inline PluginRegistry& registry() {
  static PluginRegistry instance(PluginRegistry::default_search_dirs());
  return instance;
}

inline ValidatedGraph graph_from_yaml(const std::string& yaml, const std::map<std::string, std::string>& params = {}) {
  return validate_graph(parse_graph_text(yaml, "inline.yaml"), registry(), params);
}

struct GraphRun {
  ValidatedGraph graph;
  RunResult result;
  Value output(const std::string& name, int pass = 0) const { return result.output(graph, name, pass); }
};

inline GraphRun run_yaml(const std::string& yaml, const std::map<std::string, std::string>& params = {},
                         int threads = 1) {
  GraphRun run{graph_from_yaml(yaml, params), {}};
  Executor executor(run.graph);
  RunOptions options;
  options.threads = threads;
  run.result = executor.run(options);
  return run;
}

struct CliResult {
  int status = -1;
  std::string output;  // stdout and stderr together
};

// Runs build/bin/ladderflow with `args` (shell-quoted by the caller).
CliResult run_cli(const std::string& args);

// The same, from the folder `dir`, with `environment` ("NAME=value ...")
// set for the run.
CliResult run_cli_in(const std::string& dir, const std::string& args, const std::string& environment = "");

// The same, killed after `seconds`; `status` is then -1 and `timed_out`
// true. A run that dies by a signal (a crash) has `signal` set: these are
// what hostile inputs must never cause.
struct BoundedCliResult : CliResult {
  bool timed_out = false;
  int signal = 0;
};
BoundedCliResult run_cli_bounded(const std::string& args, int seconds);

// A fresh empty folder under the build's temporary directory.
std::string temporary_dir(const std::string& name);

std::string source_dir();
// ../shared beside the source tree, or "" when it is absent.
std::string shared_dir();

#define LADDERFLOW_REQUIRE_SHARED(path)                                                  \
  do {                                                                                   \
    if (::ladderflow::test::shared_dir().empty() || !std::ifstream(path).good())         \
      GTEST_SKIP() << "shared data not available: " << (path);                           \
  } while (0)

}  // namespace ladderflow::test
