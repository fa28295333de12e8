#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "session.hpp"

namespace ladderflow::cli {

int command_dot(const Args& args) {
  const auto line = parse_command_line(args, {"param", "plugin-path"}, {"help"});
  if (line.flag("help") || line.positionals.size() != 1) {
    std::cout << "usage: ladderflow dot GRAPH.yaml [--param NAME=VALUE]...\n"
                 "Prints the graph in Graphviz's language; feedback edges are dashed.\n"
                 "  ladderflow dot graphs/ladder.yaml | dot -Tsvg > ladder.svg\n";
    return line.flag("help") ? 0 : 2;
  }
  Session session(line.positionals[0], line.graph_params(), {line.all("plugin-path")});
  const ValidatedGraph& g = session.graph();
  std::cout << "digraph \"" << (g.name.empty() ? g.file : g.name) << "\" {\n"
            << "  rankdir=TB;\n  node [shape=box, style=rounded, fontname=\"Helvetica\"];\n"
            << "  edge [fontname=\"Helvetica\", fontsize=10];\n";
  if (g.passes > 1)
    std::cout << "  label=\"passes: " << g.passes
              << (g.has_until ? ", until " + g.nodes[g.until_node].id + "." + g.until_port : std::string()) << "\";\n";
  for (const auto& node : g.nodes)
    std::cout << "  \"" << node.id << "\" [label=\"" << node.id << "\\n" << node.type->contract.type_name << "\"];\n";
  for (const auto& edge : g.edges) {
    std::cout << "  \"" << g.nodes[edge.from_node].id << "\" -> \"" << g.nodes[edge.to_node].id << "\" [label=\""
              << edge.from_port << " > " << edge.to_port << "\"";
    if (edge.feedback) std::cout << ", style=dashed, constraint=false, color=\"#c0392b\"";
    if (edge.next_scan) std::cout << ", penwidth=2";  // also carried to the next scan
    std::cout << "];\n";
  }
  std::cout << "}\n";
  return 0;
}

}  // namespace ladderflow::cli
