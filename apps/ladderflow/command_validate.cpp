#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "session.hpp"

namespace ladderflow::cli {

int command_validate(const Args& args) {
  const auto line = parse_command_line(args, {"param", "plugin-path"}, {"help"});
  if (line.flag("help") || line.positionals.size() != 1) {
    std::cout << "usage: ladderflow validate GRAPH.yaml [--param NAME=VALUE]... [--plugin-path DIR]...\n"
                 "Checks the graph against the node contracts and configures every node;\n"
                 "prints every problem as file:line:column and exits 2 if there is any.\n";
    return line.flag("help") ? 0 : 2;
  }
  // Loading configures every node: configure() may reject parameter combinations.
  Session session(line.positionals[0], line.graph_params(), {line.all("plugin-path")});
  const ValidatedGraph& graph = session.graph();
  std::cout << line.positionals[0] << ": valid (" << graph.nodes.size() << " nodes, " << graph.edges.size() << " edges, "
            << (graph.has_until ? "up to " : "") << graph.passes << (graph.passes == 1 ? " pass" : " passes");
  if (graph.has_until) std::cout << " until " << graph.nodes[graph.until_node].id << "." << graph.until_port;
  if (graph.tracks()) std::cout << "; tracks across scans, " << graph.tracking.passes << " with a prior";
  std::cout << ")\n";
  return 0;
}

}  // namespace ladderflow::cli
