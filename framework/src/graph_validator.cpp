// GraphDef + node contracts -> ValidatedGraph, or every problem at once.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <set>

#include "ladderflow/validated_graph.hpp"

namespace ladderflow {

std::size_t ValidatedGraph::node_index(const std::string& id) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    if (nodes[i].id == id) return i;
  return nodes.size();
}

namespace {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = above;
    }
  }
  return row[b.size()];
}

std::string did_you_mean(const std::string& name, const std::vector<std::string>& known) {
  const auto near = nearest_names(name, known);
  if (near.empty()) return "";
  std::string out = " (did you mean ";
  for (std::size_t i = 0; i < near.size(); ++i) out += (i ? i + 1 == near.size() ? " or '" : ", '" : "'") + near[i] + "'";
  return out + "?)";
}

bool parse_real(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(out);
}

bool parse_integer(const std::string& text, std::int64_t& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(text.c_str(), &end, 10);
  return errno == 0 && end == text.c_str() + text.size();
}

bool parse_boolean(const std::string& text, bool& out) {
  if (text == "true" || text == "True") return out = true, true;
  if (text == "false" || text == "False") return out = false, true;
  return false;
}

class Validator {
 public:
  Validator(const GraphDef& graph, PluginRegistry& registry, const std::map<std::string, std::string>& overrides)
      : graph_(graph), registry_(registry), overrides_(overrides) {}

  ValidatedGraph run() {
    result_.file = graph_.file;
    result_.name = graph_.name;
    result_.passes = graph_.passes;
    resolve_graph_params();
    resolve_nodes();
    resolve_edges();
    check_inputs_fed();
    resolve_outputs();
    if (diagnostics_.empty()) validate_tracking(graph_, result_, diagnostics_);
    if (diagnostics_.empty()) order_nodes();
    if (!diagnostics_.empty()) throw GraphError(diagnostics_);
    return std::move(result_);
  }

 private:
  void fail(const SourceLocation& where, std::string message, std::string node = "") {
    SourceLocation located = where;
    if (located.file.empty()) located.file = graph_.file;
    diagnostics_.push_back({located, std::move(node), std::move(message)});
  }

  void resolve_graph_params() {
    // Built in: the folder of the graph file, so a graph can name files
    // beside it whatever the working directory (${graph_dir}/../data/...).
    const std::string graph_dir =
        graph_.file.empty() ? "." : std::filesystem::absolute(graph_.file).parent_path().lexically_normal().string();
    result_.params["graph_dir"] = graph_dir;
    std::set<std::string> declared;
    for (const auto& param : graph_.params) {
      if (!declared.insert(param.name).second) {
        fail(param.where, "graph parameter '" + param.name + "' is declared twice");
        continue;
      }
      auto override_it = overrides_.find(param.name);
      if (override_it != overrides_.end()) {
        result_.params[param.name] = override_it->second;
      } else if (param.default_value && param.default_value->kind == RawValue::Kind::Scalar) {
        result_.params[param.name] = param.default_value->scalar;  // ${...} expanded below
      } else if (param.default_value && param.default_value->kind == RawValue::Kind::Sequence) {
        // A list of numbers (a gravity direction) travels as its text
        // "[x, y, z]", as it would come from --param; the node reads it.
        std::string text = "[";
        bool scalars = true;
        for (const auto& item : param.default_value->items) {
          scalars = scalars && item.kind == RawValue::Kind::Scalar;
          text += (text.size() > 1 ? ", " : "") + item.scalar;
        }
        if (scalars) result_.params[param.name] = text + "]";
        else fail(param.where, "graph parameter '" + param.name + "' must have a single value or a flat list as its default");
      } else if (param.default_value && param.default_value->kind != RawValue::Kind::Null) {
        fail(param.where, "graph parameter '" + param.name + "' must have a single value or a flat list as its default");
      } else {
        missing_params_.insert(param.name);
      }
    }
    expand_defaults();
    std::vector<std::string> names(declared.begin(), declared.end());
    for (const auto& entry : overrides_) {
      if (!declared.count(entry.first))
        fail({graph_.file, 0, 0}, "--param " + entry.first + ": the graph has no parameter '" + entry.first + "'" +
                                      did_you_mean(entry.first, names));
    }
  }

  // A default may name ${graph_dir} and other graph parameters: each is
  // expanded here, once, so that an undefined name is a validation error at
  // the default, not a path with "${...}" in it failing in the middle of a
  // run. Values given with --param are taken as they are.
  void expand_defaults() {
    std::map<std::string, const GraphParamDef*> defaults;
    for (const auto& param : graph_.params)
      if (!overrides_.count(param.name) && result_.params.count(param.name) && param.default_value)
        defaults.emplace(param.name, &param);
    std::set<std::string> done, expanding;
    std::function<void(const GraphParamDef&)> expand = [&](const GraphParamDef& param) {
      if (done.count(param.name)) return;
      expanding.insert(param.name);
      const SourceLocation& where = param.default_value->where;
      const std::string text = result_.params.at(param.name);
      // Every default it names is final before it is put in.
      bool cyclic = false;
      for (std::size_t open = text.find("${"); open != std::string::npos; open = text.find("${", open + 2)) {
        const std::size_t close = text.find('}', open);
        if (close == std::string::npos) break;  // substitute() reports it
        const std::string name = text.substr(open + 2, close - open - 2);
        auto it = defaults.find(name);
        if (it == defaults.end() || done.count(name)) continue;
        if (!expanding.count(name)) {
          expand(*it->second);
        } else if (!cyclic) {
          fail(where, "the default of graph parameter '" + param.name + "' refers to '${" + name +
                          "}', whose default depends on it (a cycle)");
          cyclic = true;
        }
      }
      expanding.erase(param.name);
      done.insert(param.name);
      result_.params.erase(param.name);
      std::string expanded;
      if (!cyclic && substitute(text, where, "", expanded, "in the default of graph parameter '" + param.name + "'"))
        result_.params[param.name] = expanded;
      else
        failed_params_.insert(param.name);  // reported once, here, not again by every node using it
    };
    for (const auto& entry : defaults) expand(*entry.second);
  }

  // Replaces every ${name} in `text`; false (with a diagnostic) on an
  // undefined or unset name. `context` says where the text came from.
  bool substitute(const std::string& text, const SourceLocation& where, const std::string& node, std::string& out,
                  const std::string& context = "") {
    const std::string in_context = context.empty() ? "" : " " + context;
    out.clear();
    std::size_t pos = 0;
    bool ok = true;
    while (true) {
      const std::size_t open = text.find("${", pos);
      if (open == std::string::npos) break;
      const std::size_t close = text.find('}', open);
      if (close == std::string::npos) {
        fail(where, "unterminated '${' in '" + text + "'", node);
        return false;
      }
      out += text.substr(pos, open - pos);
      const std::string name = text.substr(open + 2, close - open - 2);
      auto it = result_.params.find(name);
      if (it != result_.params.end()) {
        out += it->second;
      } else if (failed_params_.count(name)) {
        ok = false;  // its default's error is reported already
      } else if (missing_params_.count(name)) {
        fail(where, "graph parameter '" + name + "' has no default; give it with --param " + name + "=VALUE" +
                        (context.empty() ? "" : " (named " + context + ")"), node);
        ok = false;
      } else {
        std::vector<std::string> names = {"graph_dir"};
        for (const auto& p : graph_.params) names.push_back(p.name);
        fail(where, "undefined graph parameter '${" + name + "}'" + in_context + did_you_mean(name, names), node);
        ok = false;
      }
      pos = close + 1;
    }
    out += text.substr(pos);
    return ok;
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
      resolve_params(def, type->contract, node.params);
      node_index_[def.id] = result_.nodes.size();
      result_.nodes.push_back(std::move(node));
    }
  }

  bool convert(const RawValue& raw, const ParamSpec& spec, const std::string& node, ParamValue& out) {
    const std::string expected = std::string("parameter '") + spec.name + "' expects " + param_type_name(spec.type);
    if (spec.type == ParamType::RealList && raw.kind == RawValue::Kind::Scalar) {
      // A graph parameter holding a list: "${distances}" -> "[0.1, 0.05]".
      std::string text;
      if (!substitute(raw.scalar, raw.where, node, text)) return false;
      RawValue list;
      list.kind = RawValue::Kind::Sequence;
      list.where = raw.where;
      const auto open = text.find_first_not_of(" \t"), close = text.find_last_not_of(" \t");
      if (open == std::string::npos || text[open] != '[' || text[close] != ']') {
        fail(raw.where, expected + ", e.g. [1.0, 2.0], got '" + text + "'", node);
        return false;
      }
      std::size_t start = open + 1;
      while (start < close) {
        const std::size_t end = std::min(text.find(',', start), close);
        RawValue item;
        item.kind = RawValue::Kind::Scalar;
        item.where = raw.where;
        const std::string part = text.substr(start, end - start);
        const auto b = part.find_first_not_of(" \t"), e = part.find_last_not_of(" \t");
        item.scalar = b == std::string::npos ? "" : part.substr(b, e - b + 1);
        if (!item.scalar.empty() || end < close) list.items.push_back(item);
        start = end + 1;
      }
      return convert(list, spec, node, out);
    }
    if (spec.type == ParamType::RealList) {
      if (raw.kind != RawValue::Kind::Sequence) {
        fail(raw.where, expected + ", e.g. [1.0, 2.0]", node);
        return false;
      }
      std::vector<double> list;
      for (const auto& item : raw.items) {
        std::string text;
        double value = 0;
        if (item.kind == RawValue::Kind::Scalar && !substitute(item.scalar, item.where, node, text)) return false;
        if (item.kind != RawValue::Kind::Scalar || !parse_real(text, value)) {
          fail(item.where, expected + ", but an element is not a number", node);
          return false;
        }
        list.push_back(value);
      }
      if (spec.list_size && list.size() != spec.list_size) {
        fail(raw.where, expected + " of " + std::to_string(spec.list_size) + " numbers, got " + std::to_string(list.size()), node);
        return false;
      }
      out = list;
      return true;
    }
    if (raw.kind != RawValue::Kind::Scalar) {
      fail(raw.where, expected + ", not a " + (raw.kind == RawValue::Kind::Sequence ? "list" : raw.kind == RawValue::Kind::Map ? "map" : "null"), node);
      return false;
    }
    std::string text;
    if (!substitute(raw.scalar, raw.where, node, text)) return false;
    switch (spec.type) {
      case ParamType::Real: {
        double value = 0;
        if (!parse_real(text, value)) break;
        out = value;
        return true;
      }
      case ParamType::Integer: {
        std::int64_t value = 0;
        if (!parse_integer(text, value)) break;
        out = value;
        return true;
      }
      case ParamType::Boolean: {
        bool value = false;
        if (!parse_boolean(text, value)) break;
        out = value;
        return true;
      }
      case ParamType::String:
        out = text;
        return true;
      case ParamType::RealList:
        break;
    }
    fail(raw.where, expected + ", got '" + text + "'", node);
    return false;
  }

  void check_range(const RawValue& raw, const ParamSpec& spec, const std::string& node, const ParamValue& value) {
    std::vector<double> numbers;
    if (const auto* d = std::get_if<double>(&value)) numbers.push_back(*d);
    if (const auto* i = std::get_if<std::int64_t>(&value)) numbers.push_back(static_cast<double>(*i));
    if (const auto* list = std::get_if<std::vector<double>>(&value)) numbers = *list;
    for (double number : numbers) {
      if ((spec.min && number < *spec.min) || (spec.max && number > *spec.max)) {
        std::string range = spec.min && spec.max ? "from " + param_value_text(*spec.min) + " to " + param_value_text(*spec.max)
                            : spec.min ? "at least " + param_value_text(*spec.min)
                                       : "at most " + param_value_text(*spec.max);
        fail(raw.where, "parameter '" + spec.name + "' is " + param_value_text(number) + ", out of range (" + range +
                            (spec.unit.empty() ? "" : " " + spec.unit) + ")", node);
        return;
      }
    }
  }

  void resolve_params(const NodeDef& def, const Contract& contract, Params& params) {
    std::set<std::string> given;
    for (const auto& entry : def.params) {
      const ParamSpec* spec = contract.find_param(entry.first);
      if (!spec) {
        std::vector<std::string> names;
        for (const auto& p : contract.params) names.push_back(p.name);
        fail(entry.second.where, "unknown parameter '" + entry.first + "' for " + contract.type_name +
                                     did_you_mean(entry.first, names), def.id);
        continue;
      }
      if (!given.insert(entry.first).second) {
        fail(entry.second.where, "parameter '" + entry.first + "' is given twice", def.id);
        continue;
      }
      ParamValue value;
      if (!convert(entry.second, *spec, def.id, value)) continue;
      check_range(entry.second, *spec, def.id, value);
      params.set(spec->name, std::move(value));
    }
    for (const auto& spec : contract.params) {
      if (given.count(spec.name)) continue;
      if (spec.default_value) params.set(spec.name, *spec.default_value);
      else fail(def.where, "missing required parameter '" + spec.name + "' of " + contract.type_name, def.id);
    }
  }

  const ValidatedNode* lookup(const PortRef& ref, std::size_t& index) {
    auto it = node_index_.find(ref.node);
    if (it == node_index_.end()) {
      std::vector<std::string> ids;
      for (const auto& n : graph_.nodes) ids.push_back(n.id);
      // Nodes of unknown type were reported already; do not pile on.
      if (std::find(ids.begin(), ids.end(), ref.node) == ids.end())
        fail(ref.where, "edge names unknown node '" + ref.node + "'" + did_you_mean(ref.node, ids));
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
  const std::map<std::string, std::string>& overrides_;
  ValidatedGraph result_;
  std::map<std::string, std::size_t> node_index_;
  std::set<std::string> missing_params_;
  std::set<std::string> failed_params_;  // defaults that could not be expanded
  std::vector<Diagnostic> diagnostics_;
};

}  // namespace

std::vector<std::string> nearest_names(const std::string& name, const std::vector<std::string>& known) {
  std::vector<std::pair<std::size_t, std::string>> scored;
  const std::size_t limit = std::max<std::size_t>(2, name.size() / 3);
  for (const auto& candidate : known) {
    std::size_t d = edit_distance(name, candidate);
    // A type written without its family ("voxel_grid") is a near miss too.
    const auto dot = candidate.find('.');
    if (dot != std::string::npos) d = std::min(d, edit_distance(name, candidate.substr(dot + 1)) + 1);
    // So is a name cut short or run on ("prev" for "previous", "input" for "in").
    const bool prefix = !name.empty() && !candidate.empty() &&
                        (candidate.rfind(name, 0) == 0 || name.rfind(candidate, 0) == 0);
    if (prefix) d = std::min(d, limit);
    if (d <= limit) scored.emplace_back(d, candidate);
  }
  std::sort(scored.begin(), scored.end());
  std::vector<std::string> best;
  for (std::size_t i = 0; i < scored.size() && i < 3; ++i) best.push_back(scored[i].second);
  return best;
}

ValidatedGraph validate_graph(const GraphDef& graph, PluginRegistry& registry,
                              const std::map<std::string, std::string>& overrides) {
  return Validator(graph, registry, overrides).run();
}

}  // namespace ladderflow
