// GraphDef + node contracts -> ValidatedGraph, or every problem at once.
// Here: the node types, the edges and their ports, the graph outputs and
// the execution order; the parameters are resolved by graph_params.cpp.
#include <algorithm>
#include <set>

#include "graph_params.hpp"

namespace ladderflow {

std::size_t ValidatedGraph::node_index(const std::string& id) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].id == id) return i;
  return nodes.size();
}

namespace {

using validation::did_you_mean;
using validation::parse_boolean;
using validation::parse_integer;
using validation::parse_real;

class Validator {
 public:
  Validator(const GraphDef& graph, PluginRegistry& registry, const std::map<std::string, std::string>& overrides)
      : graph_(graph), registry_(registry), problems_{graph.file, {}},
        params_(graph, overrides, result_.params, problems_) {}

  ValidatedGraph run() {
    result_.file = graph_.file;
    result_.name = graph_.name;
    result_.passes = graph_.passes;
    params_.resolve();
    resolve_nodes();
    resolve_edges();
    check_inputs_fed();
    resolve_outputs();
    resolve_until();
    if (problems_.list.empty()) validate_tracking(graph_, result_, problems_.list);
    if (problems_.list.empty()) order_nodes();
    if (!problems_.list.empty()) throw GraphError(problems_.list);
    return std::move(result_);
  }

 private:
  void fail(const SourceLocation& where, std::string message, std::string node = "") {
    problems_.fail(where, std::move(message), std::move(node));
  }

  std::vector<std::string> all_type_names() {
    std::vector<std::string> names;
    try {
      for (const NodeType* type : registry_.load_all()) names.push_back(type->contract.type_name);
    } catch (const Error&) {
      // A broken library elsewhere in the path must not hide this error.
    }
    return names;
  }

  void resolve_nodes() {
    std::set<std::string> ids;
    for (const auto& def : graph_.nodes) {
      if (def.id.empty() || def.type.empty()) continue;  // reported by the parser
      if (!ids.insert(def.id).second) {
        fail(def.where, "duplicate node id '" + def.id + "'", def.id);
        continue;
      }
      const NodeType* type = nullptr;
      try {
        type = registry_.find(def.type);
      } catch (const Error& e) {
        fail(def.type_where, e.what(), def.id);
        continue;
      }
      if (!type) {
        fail(def.type_where, "unknown node type '" + def.type + "'" + did_you_mean(def.type, all_type_names()), def.id);
        continue;
      }
      ValidatedNode node;
      node.id = def.id;
      node.type = type;
      node.where = def.where;
      params_.resolve_node(def, type->contract, node.params);
      node_index_[def.id] = result_.nodes.size();
      result_.nodes.push_back(std::move(node));
    }
  }

  // `unknown` opens the message for a node the graph does not have.
  const ValidatedNode* lookup(const PortRef& ref, std::size_t& index, const char* unknown = "edge names unknown node") {
    auto it = node_index_.find(ref.node);
    if (it == node_index_.end()) {
      std::vector<std::string> ids;
      for (const auto& n : graph_.nodes) ids.push_back(n.id);
      // Nodes of unknown type were reported already; do not pile on.
      if (std::find(ids.begin(), ids.end(), ref.node) == ids.end())
        fail(ref.where, std::string(unknown) + " '" + ref.node + "'" + did_you_mean(ref.node, ids));
      return nullptr;
    }
    index = it->second;
    return &result_.nodes[index];
  }

  static std::vector<std::string> port_names(const std::vector<PortSpec>& ports) {
    std::vector<std::string> names;
    for (const auto& p : ports) names.push_back(p.name);
    return names;
  }

  Value initial_value(const RawValue& raw, PortType type, const std::string& node, bool& ok) {
    ok = true;
    if (raw.kind == RawValue::Kind::Null) return {};
    auto numbers = [&](const RawValue& list, std::vector<double>& out) {
      for (const auto& item : list.items) {
        if (item.kind == RawValue::Kind::Sequence) {
          for (const auto& inner : item.items) {
            double v;
            if (inner.kind != RawValue::Kind::Scalar || !parse_real(inner.scalar, v)) return false;
            out.push_back(v);
          }
          continue;
        }
        double v;
        if (item.kind != RawValue::Kind::Scalar || !parse_real(item.scalar, v)) return false;
        out.push_back(v);
      }
      return true;
    };
    switch (type) {
      case PortType::Scalar: {
        double v;
        if (raw.kind == RawValue::Kind::Scalar && parse_real(raw.scalar, v)) return Value::of(v);
        break;
      }
      case PortType::Integer: {
        std::int64_t v;
        if (raw.kind == RawValue::Kind::Scalar && parse_integer(raw.scalar, v)) return Value::of(v);
        break;
      }
      case PortType::Boolean: {
        bool v;
        if (raw.kind == RawValue::Kind::Scalar && parse_boolean(raw.scalar, v)) return Value::of(v);
        break;
      }
      case PortType::String:
        if (raw.kind == RawValue::Kind::Scalar) return Value::of(raw.scalar);
        break;
      case PortType::Pose: {
        std::vector<double> m;
        if (raw.kind == RawValue::Kind::Sequence && numbers(raw, m) && m.size() == 16) {
          Pose pose;
          for (int i = 0; i < 16; ++i) pose.matrix(i / 4, i % 4) = m[i];
          return Value::of(pose);
        }
        break;
      }
      default:
        break;
    }
    ok = false;
    fail(raw.where, std::string("first-pass value does not fit port type '") + port_type_name(type) +
                        "' (use null, a number, true/false, a string, or 16 numbers for a pose)", node);
    return {};
  }

  void resolve_edges() {
    std::map<std::pair<std::size_t, std::string>, const EdgeDef*> fed;
    for (const auto& edge : graph_.edges) {
      if (edge.from.node.empty() || edge.to.node.empty()) continue;  // reported by the parser
      std::size_t from = 0, to = 0;
      const ValidatedNode* source = lookup(edge.from, from);
      const ValidatedNode* target = lookup(edge.to, to);
      if (!source || !target) continue;
      const PortSpec* out = source->type->contract.find_output(edge.from.port);
      const PortSpec* in = target->type->contract.find_input(edge.to.port);
      if (!out)
        fail(edge.from.where, "node '" + source->id + "' (" + source->type->contract.type_name + ") has no output '" +
                                  edge.from.port + "'" + did_you_mean(edge.from.port, port_names(source->type->contract.outputs)),
             source->id);
      if (!in)
        fail(edge.to.where, std::string(edge.feedback ? "feedback edge to missing port: " : "") + "node '" + target->id +
                                "' (" + target->type->contract.type_name + ") has no input '" + edge.to.port + "'" +
                                did_you_mean(edge.to.port, port_names(target->type->contract.inputs)),
             target->id);
      if (!out || !in) continue;
      if (!port_type_accepts(in->type, out->type)) {
        fail(edge.to.where, "input '" + in->name + "' expects '" + port_type_name(in->type) + "', but '" +
                                edge.from.text() + "' gives '" + port_type_name(out->type) + "'", target->id);
        continue;
      }
      auto key = std::make_pair(to, in->name);
      if (fed.count(key)) {
        fail(edge.where, "input '" + in->name + "' has two sources: '" + fed[key]->from.text() + "' and '" +
                             edge.from.text() + "'", target->id);
        continue;
      }
      fed[key] = &edge;
      Connection connection{from, out->name, to, in->name, edge.feedback, {}};
      if (edge.feedback) {
        bool ok = true;
        connection.initial = initial_value(*edge.initial, in->type, target->id, ok);
        if (ok && connection.initial.empty() && !in->optional)
          fail(edge.where, "feedback edge into required input '" + in->name +
                               "' needs a first-pass value ('initial:' is null)", target->id);
      }
      result_.edges.push_back(std::move(connection));
    }
  }

  void check_inputs_fed() {
    for (std::size_t i = 0; i < result_.nodes.size(); ++i) {
      const auto& node = result_.nodes[i];
      for (const auto& port : node.type->contract.inputs) {
        if (port.optional) continue;
        const bool has_source = std::any_of(result_.edges.begin(), result_.edges.end(), [&](const Connection& c) {
          return c.to_node == i && c.to_port == port.name;
        });
        if (!has_source)
          fail(node.where, "input '" + port.name + "' (" + port_type_name(port.type) + ") has no source", node.id);
      }
    }
  }

  // `until: node.port`: a boolean output, and more than one pass to end early.
  void resolve_until() {
    if (!graph_.until) return;
    const PortRef& until = *graph_.until;
    if (until.node.empty()) return;  // malformed: the parser said so
    std::size_t index = 0;
    const ValidatedNode* node = lookup(until, index, "until: no node");
    if (!node) return;
    const PortSpec* port = node->type->contract.find_output(until.port);
    if (!port || port->type != PortType::Boolean) {
      fail(until.where, "until: '" + until.text() + "' must be a boolean output", node->id);
      return;
    }
    if (graph_.passes < 2) {
      fail(until.where, "'until' has no effect: the graph runs one pass (set 'passes' above 1)", node->id);
      return;
    }
    result_.has_until = true;
    result_.until_node = index;
    result_.until_port = port->name;
  }

  void resolve_outputs() {
    std::set<std::string> names;
    for (const auto& output : graph_.outputs) {
      if (output.source.node.empty()) continue;
      if (!names.insert(output.name).second) {
        fail(output.source.where, "graph output '" + output.name + "' is declared twice");
        continue;
      }
      std::size_t index = 0;
      const ValidatedNode* node = lookup(output.source, index);
      if (!node) continue;
      const PortSpec* port = node->type->contract.find_output(output.source.port);
      if (!port) {
        fail(output.source.where, "node '" + node->id + "' has no output '" + output.source.port + "'" +
                                      did_you_mean(output.source.port, port_names(node->type->contract.outputs)),
             node->id);
        continue;
      }
      result_.outputs.push_back({output.name, index, port->name, port->type});
    }
  }

  // Kahn's algorithm over the forward edges, ties broken by declaration
  // order so the order (and the log) is stable.
  void order_nodes() {
    const std::size_t n = result_.nodes.size();
    std::vector<std::vector<std::size_t>> successors(n);
    std::vector<std::size_t> indegree(n, 0);
    for (const auto& edge : result_.edges) {
      if (edge.feedback) continue;
      successors[edge.from_node].push_back(edge.to_node);
      ++indegree[edge.to_node];
    }
    std::set<std::size_t> ready;
    for (std::size_t i = 0; i < n; ++i)
      if (indegree[i] == 0) ready.insert(i);
    while (!ready.empty()) {
      const std::size_t next = *ready.begin();
      ready.erase(ready.begin());
      result_.order.push_back(next);
      for (std::size_t s : successors[next])
        if (--indegree[s] == 0) ready.insert(s);
    }
    if (result_.order.size() == n) return;
    report_cycle(successors, indegree);
  }

  void report_cycle(const std::vector<std::vector<std::size_t>>& successors, const std::vector<std::size_t>& indegree) {
    // Walk forward inside the unordered remainder until a node repeats.
    std::size_t start = 0;
    while (indegree[start] == 0) ++start;
    std::vector<std::size_t> path;
    std::vector<int> seen_at(result_.nodes.size(), -1);
    std::size_t current = start;
    while (seen_at[current] < 0) {
      seen_at[current] = static_cast<int>(path.size());
      path.push_back(current);
      for (std::size_t s : successors[current]) {
        if (indegree[s] > 0) {
          current = s;
          break;
        }
      }
    }
    std::string cycle;
    for (std::size_t i = static_cast<std::size_t>(seen_at[current]); i < path.size(); ++i)
      cycle += result_.nodes[path[i]].id + " -> ";
    cycle += result_.nodes[current].id;
    fail(result_.nodes[current].where,
         "cycle not marked as feedback: " + cycle + " (mark one of its edges 'feedback: true' with an 'initial:' value)",
         result_.nodes[current].id);
  }

  const GraphDef& graph_;
  PluginRegistry& registry_;
  ValidatedGraph result_;
  std::map<std::string, std::size_t> node_index_;
  validation::Problems problems_;
  validation::GraphParams params_;
};

}  // namespace

ValidatedGraph validate_graph(const GraphDef& graph, PluginRegistry& registry,
                              const std::map<std::string, std::string>& overrides) {
  return Validator(graph, registry, overrides).run();
}

}  // namespace ladderflow
