// Runs one node outside any graph: for tools (the simulator writes its scan
// with io.write_cloud) and for unit tests of a single plugin.
#pragma once

#include <map>
#include <string>

#include "ladderflow/contract.hpp"
#include "ladderflow/export.hpp"
#include "ladderflow/plugin_registry.hpp"
#include "ladderflow/value.hpp"

namespace ladderflow {

// `params` may leave out parameters that have defaults. Throws UsageError
// for an unknown type, a missing required parameter or input, and lets the
// node's own exception through.
LADDERFLOW_API std::map<std::string, Value> run_single_node(PluginRegistry& registry, const std::string& type,
                                                            const Params& params,
                                                            std::map<std::string, Value> inputs = {}, int pass = 1);

}  // namespace ladderflow
