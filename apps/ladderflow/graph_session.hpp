// A graph loaded for a command: the plugin registry it was resolved
// against (which must outlive the graph's node types) and the graph.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ladderflow/plugin_registry.hpp"
#include "ladderflow/validated_graph.hpp"

namespace ladderflow::cli {

struct GraphSession {
  std::unique_ptr<PluginRegistry> registry;
  GraphDef definition;
  ValidatedGraph graph;
};

// Parses and validates; throws GraphError / UsageError.
GraphSession load_graph(const std::string& path, const std::map<std::string, std::string>& params,
                        const std::vector<std::string>& plugin_dirs);

}  // namespace ladderflow::cli
