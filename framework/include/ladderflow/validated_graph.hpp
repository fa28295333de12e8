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
  // Feedback edges carried to the next scan (`next_scan_if`): the boolean
  // output that must have been true at the end of the scan.
  bool next_scan = false;
  bool scans_only = false;  // `scans_only`: every pass gets the first-pass value
  std::size_t condition_node = 0;
  std::string condition_port;
};

// How a scan with a prior from the last one runs (graph key `tracking`).
struct Tracking {
  int passes = 0;                  // the graph's passes unless `tracking: passes`
  std::vector<std::size_t> skip;   // nodes that do not run with a prior
  std::map<std::string, std::string> params;  // graph parameters with a prior (as --param texts)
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
  // `until`: the boolean output that ends the passes early when true.
  bool has_until = false;
  std::size_t until_node = 0;
  std::string until_port;
  std::vector<ValidatedNode> nodes;
  std::vector<Connection> edges;
  std::vector<std::size_t> order;  // topological, feedback edges left out
  std::vector<GraphOutput> outputs;
  std::map<std::string, std::string> params;  // graph-level, after overrides
  Tracking tracking;

  std::size_t node_index(const std::string& id) const;
  // Whether some feedback edge carries a value to the next scan.
  bool tracks() const;
};

// Checks `graph` and resolves ${name} references with its parameter
// defaults replaced by `overrides`. Throws GraphError listing every problem.
LADDERFLOW_API ValidatedGraph validate_graph(const GraphDef& graph, PluginRegistry& registry,
                                             const std::map<std::string, std::string>& overrides = {});

// The `tracking:` block and the `next_scan_if` conditions, checked on a
// graph whose nodes and edges are resolved (graph_tracking.cpp). Appends
// to `problems`.
LADDERFLOW_API void validate_tracking(const GraphDef& definition, ValidatedGraph& graph, std::vector<Diagnostic>& problems);

// Up to three known names closest to `name` (edit distance), for "did you
// mean" hints.
LADDERFLOW_API std::vector<std::string> nearest_names(const std::string& name,
                                                      const std::vector<std::string>& known);

}  // namespace ladderflow
