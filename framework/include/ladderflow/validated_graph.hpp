// A graph checked against the node contracts and ready to execute: every
// node type found, every parameter typed and in range, every input fed by
// exactly one source of a compatible type, and an execution order that
// leaves out the explicitly marked feedback edges.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "ladderflow/contract.hpp"
#include "ladderflow/export.hpp"
#include "ladderflow/graph.hpp"
#include "ladderflow/plugin_registry.hpp"
#include "ladderflow/value.hpp"

namespace ladderflow {

struct ValidatedNode {
  std::string id;
  const NodeType* type = nullptr;
  Params params;
  SourceLocation where;
};

struct Connection {
  std::size_t from_node = 0;
  std::string from_port;
  std::size_t to_node = 0;
  std::string to_port;
  bool feedback = false;
  Value initial;  // feedback edges: the first-pass value (empty: none)
};

struct GraphOutput {
  std::string name;
  std::size_t node = 0;
  std::string port;
  PortType type = PortType::Scalar;
};

struct LADDERFLOW_API ValidatedGraph {
  std::string file;
  std::string name;
  int passes = 1;
  std::vector<ValidatedNode> nodes;
  std::vector<Connection> edges;
  std::vector<std::size_t> order;  // topological, feedback edges left out
  std::vector<GraphOutput> outputs;
  std::map<std::string, std::string> params;  // graph-level, after overrides

  std::size_t node_index(const std::string& id) const;
};

// Checks `graph` and resolves ${name} references with its parameter
// defaults replaced by `overrides`. Throws GraphError listing every problem.
LADDERFLOW_API ValidatedGraph validate_graph(const GraphDef& graph, PluginRegistry& registry,
                                             const std::map<std::string, std::string>& overrides = {});

// Up to three known names closest to `name` (edit distance), for "did you
// mean" hints.
LADDERFLOW_API std::vector<std::string> nearest_names(const std::string& name,
                                                      const std::vector<std::string>& known);

}  // namespace ladderflow
