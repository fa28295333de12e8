// Checks what a graph says about sequences of scans: the feedback edges
// carried to the next scan (`next_scan_if: node.port`, a boolean output)
// and the `tracking:` block (passes with a prior, nodes skipped). A skipped
// node's outputs are absent, so everything they feed must be skipped too or
// take them through an optional input; otherwise a tracked scan would fail
// where a scan from scratch runs.
#include <algorithm>

#include "graph_params.hpp"
#include "ladderflow/validated_graph.hpp"

namespace ladderflow {

bool ValidatedGraph::tracks() const {
  return std::any_of(edges.begin(), edges.end(), [](const Connection& c) { return c.next_scan; });
}

namespace {

SourceLocation located(SourceLocation where, const std::string& file) {
  if (where.file.empty()) where.file = file;
  return where;
}

}  // namespace

void validate_tracking(const GraphDef& definition, ValidatedGraph& graph, std::vector<Diagnostic>& problems) {
  auto fail = [&](const SourceLocation& where, std::string message, std::string node = "") {
    problems.push_back({located(where, definition.file), std::move(node), std::move(message)});
  };

  for (const EdgeDef& edge : definition.edges) {
    if (!edge.next_scan_if) continue;
    const PortRef& condition = *edge.next_scan_if;
    const std::size_t node = graph.node_index(condition.node);
    if (node == graph.nodes.size()) {
      fail(condition.where, "next_scan_if: no node '" + condition.node + "'");
      continue;
    }
    const PortSpec* port = graph.nodes[node].type->contract.find_output(condition.port);
    if (!port || port->type != PortType::Boolean) {
      fail(condition.where, "next_scan_if: '" + condition.text() + "' must be a boolean output", condition.node);
      continue;
    }
    const std::size_t from = graph.node_index(edge.from.node), to = graph.node_index(edge.to.node);
    for (Connection& connection : graph.edges) {
      if (connection.from_node != from || connection.to_node != to || connection.from_port != edge.from.port ||
          connection.to_port != edge.to.port)
        continue;
      connection.next_scan = true;
      connection.scans_only = edge.scans_only;
      connection.condition_node = node;
      connection.condition_port = port->name;
    }
  }

  const TrackingDef& tracking = definition.tracking;
  graph.tracking.passes = graph.passes;
  if (!tracking.present) return;
  if (!graph.tracks())
    fail(tracking.where, "'tracking' has no effect: no feedback edge carries a value to the next scan "
                         "(add 'next_scan_if: node.port' to one)");
  if (tracking.passes > graph.passes)
    fail(tracking.passes_where, "'tracking: passes' is " + std::to_string(tracking.passes) + ", more than the graph's " +
                                    std::to_string(graph.passes));
  else if (tracking.passes > 0)
    graph.tracking.passes = tracking.passes;

  for (const auto& param : tracking.params) {
    const bool declared = std::any_of(definition.params.begin(), definition.params.end(),
                                      [&](const GraphParamDef& p) { return p.name == param.first; });
    if (!declared) {
      fail(param.second.where, "tracking: params sets '" + param.first + "', which is not a graph parameter");
      continue;
    }
    // As it would be given with --param: a scalar, or a flat list "[a, b]".
    std::string text;
    if (param.second.kind == RawValue::Kind::Scalar) {
      text = param.second.scalar;
    } else if (!validation::flat_list_text(param.second, text)) {
      fail(param.second.where, "tracking: params: '" + param.first + "' must be a value or a flat list");
      continue;
    }
    graph.tracking.params[param.first] = text;
  }

  std::vector<bool> skipped(graph.nodes.size(), false);
  for (const auto& entry : tracking.skip) {
    const std::size_t node = graph.node_index(entry.first);
    if (node == graph.nodes.size()) {
      fail(entry.second, "tracking: skip names no node '" + entry.first + "'");
      continue;
    }
    if (skipped[node]) continue;
    skipped[node] = true;
    graph.tracking.skip.push_back(node);
  }
  for (const Connection& connection : graph.edges) {
    if (!skipped[connection.from_node] || skipped[connection.to_node]) continue;
    const ValidatedNode& target = graph.nodes[connection.to_node];
    const PortSpec* input = target.type->contract.find_input(connection.to_port);
    if (input && !input->optional)
      fail(tracking.where,
           "tracking: skip leaves required input '" + target.id + "." + connection.to_port + "' without a value ('" +
               graph.nodes[connection.from_node].id + "' is skipped); skip '" + target.id + "' too",
           target.id);
  }
  for (const auto& entry : tracking.skip) {
    const std::size_t node = graph.node_index(entry.first);
    if (graph.has_until && graph.until_node == node)
      fail(entry.second,
           "tracking: skip names '" + entry.first + "', whose output '" + graph.until_port + "' is the graph's 'until'",
           entry.first);
    for (const Connection& connection : graph.edges)
      if (connection.next_scan && connection.condition_node == node)
        fail(entry.second, "tracking: skip names '" + entry.first + "', which decides whether the next scan gets a prior",
             entry.first);
  }
}

}  // namespace ladderflow
