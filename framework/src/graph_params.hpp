// The validator's parts, shared between its files and not installed:
// graph_validator.cpp (nodes, edges, outputs, order) drives them,
// graph_params.cpp resolves parameters and ${name} references,
// nearest_names.cpp makes the "did you mean" hints.
#pragma once

#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "ladderflow/validated_graph.hpp"

namespace ladderflow::validation {

// Every problem of one graph, in the order found: the parts append to one
// list, so that the report reads as the validator walked the graph.
struct Problems {
  std::string file;  // given to a location that names none
  std::vector<Diagnostic> list;

  void fail(const SourceLocation& where, std::string message, std::string node = "") {
    SourceLocation located = where;
    if (located.file.empty()) located.file = file;
    list.push_back({located, std::move(node), std::move(message)});
  }
};

// " (did you mean 'a', 'b' or 'c'?)", or "" when nothing is near.
std::string did_you_mean(const std::string& name, const std::vector<std::string>& known);

// The whole text as a finite number, an integer or true/false (YAML's
// spellings); false when it is anything else.
bool parse_real(const std::string& text, double& out);
bool parse_integer(const std::string& text, std::int64_t& out);
bool parse_boolean(const std::string& text, bool& out);

// A flat YAML list as the text --param would give it: "[a, b, c]". False
// (and `out` untouched) when an item is not a single value.
bool flat_list_text(const RawValue& list, std::string& out);

// The graph's parameters (defaults, --param overrides, ${name} references
// between them) and each node's parameters converted to its contract's
// types and checked against its ranges.
class GraphParams {
 public:
  // `values` receives the graph-level parameters (ValidatedGraph::params).
  GraphParams(const GraphDef& graph, const std::map<std::string, std::string>& overrides,
              std::map<std::string, std::string>& values, Problems& problems)
      : graph_(graph), overrides_(overrides), values_(values), problems_(problems) {}

  // The graph-level parameters: first, since every node may name them.
  void resolve();
  // One node's parameters, defaults filled in from its contract.
  void resolve_node(const NodeDef& def, const Contract& contract, Params& params);

 private:
  void fail(const SourceLocation& where, std::string message, std::string node = "") {
    problems_.fail(where, std::move(message), std::move(node));
  }
  void expand_defaults();
  bool substitute(const std::string& text, const SourceLocation& where, const std::string& node, std::string& out,
                  const std::string& context = "");
  bool convert(const RawValue& raw, const ParamSpec& spec, const std::string& node, ParamValue& out);
  void check_range(const RawValue& raw, const ParamSpec& spec, const std::string& node, const ParamValue& value);

  const GraphDef& graph_;
  const std::map<std::string, std::string>& overrides_;
  std::map<std::string, std::string>& values_;
  Problems& problems_;
  std::set<std::string> missing_params_;
  std::set<std::string> failed_params_;  // defaults that could not be expanded
};

}  // namespace ladderflow::validation
