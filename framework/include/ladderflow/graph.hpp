// A graph as written in YAML (docs/graph-format.md), before validation.
// Every element keeps where it was written, so each error can point at it.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "ladderflow/errors.hpp"
#include "ladderflow/export.hpp"

namespace ladderflow {

// A YAML value with its position, kept independent of yaml-cpp so the
// validator and tests need no YAML library.
struct RawValue {
  enum class Kind { Null, Scalar, Sequence, Map };
  Kind kind = Kind::Null;
  std::string scalar;
  std::vector<RawValue> items;                          // Sequence
  std::vector<std::pair<std::string, RawValue>> fields;  // Map
  SourceLocation where;

  const RawValue* field(const std::string& key) const {
    for (const auto& f : fields)
      if (f.first == key) return &f.second;
    return nullptr;
  }
};

struct GraphParamDef {
  std::string name;
  std::optional<RawValue> default_value;  // none: must be given with --param
  std::string doc;
  SourceLocation where;
};

struct NodeDef {
  std::string id;
  std::string type;
  std::vector<std::pair<std::string, RawValue>> params;
  SourceLocation where;
  SourceLocation type_where;
};

struct PortRef {
  std::string node;
  std::string port;
  SourceLocation where;
  std::string text() const { return node + "." + port; }
};

struct EdgeDef {
  PortRef from;
  PortRef to;
  bool feedback = false;
  // A feedback edge's first-pass value; present (possibly Null) exactly when
  // `feedback` is true.
  std::optional<RawValue> initial;
  // Feedback edges only: a boolean output; when it was true at the end of a
  // scan, the source's value is this edge's first-pass value in the next
  // scan of a sequence (tracking), in place of `initial`.
  std::optional<PortRef> next_scan_if;
  // With next_scan_if: the value goes to the next scan only; every pass of
  // a scan gets its first-pass value (the last scan's, or `initial`).
  bool scans_only = false;
  SourceLocation where;
};

// `tracking:` - how a scan with a prior from the last scan runs.
struct TrackingDef {
  bool present = false;
  int passes = 0;  // 0: the graph's passes
  SourceLocation passes_where;
  std::vector<std::pair<std::string, SourceLocation>> skip;  // node ids not run with a prior
  std::vector<std::pair<std::string, RawValue>> params;       // graph parameters with a prior
  SourceLocation where;
};

struct GraphOutputDef {
  std::string name;
  PortRef source;
};

struct GraphDef {
  std::string file;
  std::string name;
  std::string doc;
  int passes = 1;
  SourceLocation passes_where;
  // `until: node.port`, a boolean output: no further pass runs after one
  // that ends with it true.
  std::optional<PortRef> until;
  std::vector<GraphParamDef> params;
  std::vector<NodeDef> nodes;
  std::vector<EdgeDef> edges;
  std::vector<GraphOutputDef> outputs;
  TrackingDef tracking;
};

// Parses YAML text; `file` names it in errors. Throws GraphError listing
// every syntax and structure problem found.
LADDERFLOW_API GraphDef parse_graph_text(const std::string& text, const std::string& file);

// Reads and parses a file. Throws UsageError when it cannot be read.
LADDERFLOW_API GraphDef parse_graph_file(const std::string& path);

}  // namespace ladderflow
