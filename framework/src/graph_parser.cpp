// YAML text -> GraphDef. Only structure is checked here (what is a node, an
// edge, a parameter); whether types, ports and parameters exist is the
// validator's job, which knows the node contracts.
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "ladderflow/graph.hpp"

namespace ladderflow {
namespace {

// yaml-cpp keeps an alias as one shared node, but walking it visits the
// shared node once per alias: nine aliases of nine aliases of ... (a
// "billion laughs") is a small file whose walk never ends. Graph values are
// shallow and small, so both depth and the number of values walked are
// capped, far above any real graph.
constexpr int kMaxValueDepth = 64;
constexpr std::size_t kMaxValues = 100000;

class Parser {
 public:
  explicit Parser(std::string file) : file_(std::move(file)) {}

  GraphDef parse(const std::string& text) {
    GraphDef graph;
    graph.file = file_;
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::ParserException& e) {
      fail_at(e.mark, "YAML syntax error: " + e.msg);
      throw GraphError(diagnostics_);
    }
    if (!root.IsMap()) {
      fail(root, "a graph is a YAML map with 'nodes' and 'edges'");
      throw GraphError(diagnostics_);
    }
    for (const auto& entry : root) {
      const std::string key = this->key(entry.first);
      if (!entry.first.IsScalar()) continue;
      const YAML::Node& value = entry.second;
      if (key == "graph") graph.name = scalar(value, "graph");
      else if (key == "doc") graph.doc = scalar(value, "doc");
      else if (key == "passes") parse_passes(value, graph);
      else if (key == "until") graph.until = port_ref(scalar(value, "until"), value, "until");
      else if (key == "params") parse_params(value, graph);
      else if (key == "nodes") parse_nodes(value, graph);
      else if (key == "edges") parse_edges(value, graph);
      else if (key == "outputs") parse_outputs(value, graph);
      else if (key == "tracking") parse_tracking(value, graph);
      else
        fail(entry.first, "unknown top-level key '" + key +
                              "' (expected graph, doc, passes, until, params, nodes, edges, outputs, tracking)");
    }
    if (!root["nodes"]) fail(root, "the graph has no 'nodes'");
    if (!diagnostics_.empty()) throw GraphError(diagnostics_);
    return graph;
  }

 private:
  SourceLocation at(const YAML::Node& node) const {
    const YAML::Mark mark = node.Mark();
    if (mark.is_null()) return {file_, 0, 0};
    return {file_, mark.line + 1, mark.column + 1};
  }
  void fail(const YAML::Node& node, std::string message, std::string node_id = "") {
    diagnostics_.push_back({at(node), std::move(node_id), std::move(message)});
  }
  void fail_at(const YAML::Mark& mark, std::string message) {
    diagnostics_.push_back({{file_, mark.line + 1, mark.column + 1}, "", std::move(message)});
  }

  std::string scalar(const YAML::Node& node, const std::string& what) {
    if (!node.IsScalar()) {
      fail(node, "'" + what + "' must be a single value");
      return {};
    }
    return node.Scalar();
  }

  // A value's text, its keys included: a key that is itself a list or a map
  // is no name, and as<std::string>() would throw yaml-cpp's own error.
  std::string key(const YAML::Node& node, std::string node_id = "") {
    if (node.IsScalar()) return node.Scalar();
    fail(node, "a key must be a single name, not a list or a map", std::move(node_id));
    return {};
  }

  // Throws at once (no further walking) when a value is too deep or too big.
  RawValue raw(const YAML::Node& node, int depth = 0) {
    if (depth > kMaxValueDepth || ++values_walked_ > kMaxValues) {
      fail(node, depth > kMaxValueDepth
                     ? "values nested more than " + std::to_string(kMaxValueDepth) + " levels deep"
                     : "more than " + std::to_string(kMaxValues) +
                           " values in the graph (aliases that repeat aliases: a YAML alias bomb?)");
      throw GraphError(diagnostics_);
    }
    RawValue value;
    value.where = at(node);
    if (node.IsScalar()) {
      value.kind = RawValue::Kind::Scalar;
      value.scalar = node.Scalar();
    } else if (node.IsSequence()) {
      value.kind = RawValue::Kind::Sequence;
      for (const auto& item : node) value.items.push_back(raw(item, depth + 1));
    } else if (node.IsMap()) {
      value.kind = RawValue::Kind::Map;
      for (const auto& entry : node) value.fields.emplace_back(key(entry.first), raw(entry.second, depth + 1));
    }
    return value;
  }

  // tracking: {passes: N, skip: [node, ...]}
  void parse_tracking(const YAML::Node& node, GraphDef& graph) {
    graph.tracking.present = true;
    graph.tracking.where = at(node);
    if (!node.IsMap()) return fail(node, "'tracking' must be a map with 'passes' and 'skip'");
    for (const auto& field : node) {
      const std::string key = this->key(field.first);
      if (!field.first.IsScalar()) continue;
      const YAML::Node& value = field.second;
      if (key == "passes") {
        graph.tracking.passes_where = at(value);
        const std::string text = scalar(value, "passes");
        try {
          std::size_t used = 0;
          const int passes = std::stoi(text, &used);
          if (used != text.size() || passes < 1 || passes > 100) throw std::invalid_argument(text);
          graph.tracking.passes = passes;
        } catch (const std::exception&) {
          fail(value, "'tracking: passes' must be a whole number from 1 to 100, not '" + text + "'");
        }
      } else if (key == "skip") {
        if (!value.IsSequence()) {
          fail(value, "'tracking: skip' must be a list of node ids");
          continue;
        }
        for (const auto& id : value) graph.tracking.skip.emplace_back(scalar(id, "skip"), at(id));
      } else if (key == "params") {
        if (!value.IsMap()) {
          fail(value, "'tracking: params' must be a map of graph parameters");
          continue;
        }
        for (const auto& param : value) graph.tracking.params.emplace_back(this->key(param.first), raw(param.second));
      } else if (key != "doc") {
        fail(field.first, "unknown key '" + key + "' in 'tracking' (expected passes, skip, params, doc)");
      }
    }
  }

  void parse_passes(const YAML::Node& node, GraphDef& graph) {
    graph.passes_where = at(node);
    const std::string text = scalar(node, "passes");
    try {
      std::size_t used = 0;
      const int passes = std::stoi(text, &used);
      if (used != text.size() || passes < 1 || passes > 100) throw std::invalid_argument(text);
      graph.passes = passes;
    } catch (const std::exception&) {
      fail(node, "'passes' must be a whole number from 1 to 100, not '" + text + "'");
    }
  }

  void parse_params(const YAML::Node& node, GraphDef& graph) {
    if (!node.IsMap()) return fail(node, "'params' must be a map of name: default");
    for (const auto& entry : node) {
      GraphParamDef param;
      param.name = key(entry.first);
      if (!entry.first.IsScalar()) continue;
      param.where = at(entry.first);
      const YAML::Node& value = entry.second;
      if (value.IsMap()) {
        for (const auto& field : value) {
          const std::string key = this->key(field.first);
          if (!field.first.IsScalar()) continue;
          if (key == "default") param.default_value = raw(field.second);
          else if (key == "doc") param.doc = scalar(field.second, "doc");
          else fail(field.first, "unknown key '" + key + "' in graph parameter '" + param.name + "' (expected default, doc)");
        }
      } else if (!value.IsNull()) {
        param.default_value = raw(value);
      }
      graph.params.push_back(std::move(param));
    }
  }

  void parse_nodes(const YAML::Node& node, GraphDef& graph) {
    if (!node.IsSequence()) return fail(node, "'nodes' must be a list of {id, type, params}");
    for (const auto& item : node) {
      if (!item.IsMap()) {
        fail(item, "a node must be a map with 'id' and 'type'");
        continue;
      }
      NodeDef def;
      def.where = at(item);
      for (const auto& field : item) {
        const std::string key = this->key(field.first, def.id);
        if (!field.first.IsScalar()) continue;
        if (key == "id") def.id = scalar(field.second, "id");
        else if (key == "type") {
          def.type = scalar(field.second, "type");
          def.type_where = at(field.second);
        } else if (key == "params") {
          if (field.second.IsNull()) continue;
          if (!field.second.IsMap()) {
            fail(field.second, "'params' of a node must be a map of name: value", def.id);
            continue;
          }
          for (const auto& p : field.second) {
            std::string name = this->key(p.first, def.id);
            if (p.first.IsScalar()) def.params.emplace_back(std::move(name), raw(p.second));
          }
        } else if (key == "doc") {
          // Free text for readers of the graph.
        } else {
          fail(field.first, "unknown key '" + key + "' in a node (expected id, type, params, doc)", def.id);
        }
      }
      if (def.id.empty()) fail(item, "a node needs an 'id'");
      if (def.type.empty()) fail(item, "a node needs a 'type'", def.id);
      graph.nodes.push_back(std::move(def));
    }
  }

  // `what` opens the message when `text` is no node.port ("edge source", "until").
  PortRef port_ref(const std::string& text, const YAML::Node& where, const char* what) {
    PortRef ref;
    ref.where = at(where);
    const std::size_t dot = text.find('.');
    if (dot == std::string::npos || dot == 0 || dot + 1 == text.size()) {
      fail(where, std::string(what) + " '" + text + "' must be written node.port");
      return ref;
    }
    ref.node = text.substr(0, dot);
    ref.port = text.substr(dot + 1);
    return ref;
  }

  static std::string trim(const std::string& s) {
    const auto begin = s.find_first_not_of(" \t");
    const auto end = s.find_last_not_of(" \t");
    return begin == std::string::npos ? std::string() : s.substr(begin, end - begin + 1);
  }

  void parse_edges(const YAML::Node& node, GraphDef& graph) {
    if (node.IsNull()) return;
    if (!node.IsSequence()) return fail(node, "'edges' must be a list");
    for (const auto& item : node) {
      EdgeDef edge;
      edge.where = at(item);
      if (item.IsScalar()) {
        // Short form: "a.out -> b.in"
        const std::string text = item.Scalar();
        const std::size_t arrow = text.find("->");
        if (arrow == std::string::npos) {
          fail(item, "an edge is 'node.port -> node.port' or {from, to}, not '" + text + "'");
          continue;
        }
        edge.from = port_ref(trim(text.substr(0, arrow)), item, "edge source");
        edge.to = port_ref(trim(text.substr(arrow + 2)), item, "edge target");
      } else if (item.IsMap()) {
        bool has_from = false, has_to = false;
        for (const auto& field : item) {
          const std::string key = this->key(field.first);
          if (!field.first.IsScalar()) continue;
          if (key == "from") {
            edge.from = port_ref(scalar(field.second, "from"), field.second, "edge source");
            has_from = true;
          } else if (key == "to") {
            edge.to = port_ref(scalar(field.second, "to"), field.second, "edge target");
            has_to = true;
          } else if (key == "feedback") {
            const std::string flag = scalar(field.second, "feedback");
            if (flag != "true" && flag != "false") fail(field.second, "'feedback' must be true or false");
            edge.feedback = flag == "true";
          } else if (key == "initial") {
            edge.initial = raw(field.second);
          } else if (key == "next_scan_if") {
            edge.next_scan_if = port_ref(scalar(field.second, "next_scan_if"), field.second, "edge condition");
          } else if (key == "scans_only") {
            const std::string flag = scalar(field.second, "scans_only");
            if (flag != "true" && flag != "false") fail(field.second, "'scans_only' must be true or false");
            edge.scans_only = flag == "true";
          } else {
            fail(field.first,
                 "unknown key '" + key + "' in an edge (expected from, to, feedback, initial, next_scan_if, scans_only)");
          }
        }
        if (!has_from || !has_to) {
          fail(item, "an edge needs both 'from' and 'to'");
          continue;
        }
        if (edge.feedback && !edge.initial)
          fail(item, "feedback edge " + edge.from.text() + " -> " + edge.to.text() +
                         " needs 'initial:' (its first-pass value; null for none)");
        if (!edge.feedback && edge.initial)
          fail(item, "'initial' is only for feedback edges (add 'feedback: true')");
        if (!edge.feedback && edge.next_scan_if)
          fail(item, "'next_scan_if' is only for feedback edges (add 'feedback: true' and 'initial:')");
        if (edge.scans_only && !edge.next_scan_if)
          fail(item, "'scans_only' is for an edge carried to the next scan (add 'next_scan_if: node.port')");
      } else {
        fail(item, "an edge is 'node.port -> node.port' or {from, to}");
        continue;
      }
      graph.edges.push_back(std::move(edge));
    }
  }

  void parse_outputs(const YAML::Node& node, GraphDef& graph) {
    if (!node.IsMap()) return fail(node, "'outputs' must be a map of name: node.port");
    for (const auto& entry : node) {
      GraphOutputDef output;
      output.name = key(entry.first);
      if (!entry.first.IsScalar()) continue;
      output.source = port_ref(scalar(entry.second, "outputs." + output.name), entry.second, "edge output");
      graph.outputs.push_back(std::move(output));
    }
  }

  std::string file_;
  std::vector<Diagnostic> diagnostics_;
  std::size_t values_walked_ = 0;
};

}  // namespace

GraphDef parse_graph_text(const std::string& text, const std::string& file) { return Parser(file).parse(text); }

GraphDef parse_graph_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError(path + ": cannot read graph file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw UsageError(path + ": error while reading graph file");
  return parse_graph_text(text.str(), path);
}

}  // namespace ladderflow
