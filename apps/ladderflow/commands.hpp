// One function per subcommand; each returns the exit status
// (docs/cli.md) and throws ladderflow::Error for the caller to report.
#pragma once

#include <string>
#include <vector>

#include "ladderflow/executor.hpp"

namespace ladderflow::cli {

using Args = std::vector<std::string>;

int command_run(const Args& args);
int command_validate(const Args& args);
int command_plugins(const Args& args);
int command_dot(const Args& args);
int command_simulate(const Args& args);
int command_random_scenes(const Args& args);
int command_ladder_model(const Args& args);
int command_eval(const Args& args);
int command_render(const Args& args);
int command_track(const Args& args);

// The progress line of a node on stderr (run, track).
void print_node_line(const NodeRun& run);

}  // namespace ladderflow::cli
