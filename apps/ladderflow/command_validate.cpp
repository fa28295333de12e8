#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "graph_session.hpp"
#include "ladderflow/executor.hpp"

namespace ladderflow::cli {

int command_validate(const Args& args) {
  const auto line = parse_command_line(args, {"param", "plugin-path"}, {"help"});
  if (line.flag("help") || line.positionals.size() != 1) {
    std::cout << "usage: ladderflow validate GRAPH.yaml [--param NAME=VALUE]... [--plugin-path DIR]...\n"
                 "Checks the graph against the node contracts and configures every node;\n"
                 "prints every problem as file:line:column and exits 2 if there is any.\n";
    return line.flag("help") ? 0 : 2;
  }
  GraphSession session = load_graph(line.positionals[0], line.graph_params(), line.all("plugin-path"));
  Executor configured(session.graph);  // configure() may reject parameter combinations
  std::cout << line.positionals[0] << ": valid (" << session.graph.nodes.size() << " nodes, " << session.graph.edges.size()
            << " edges, " << session.graph.passes << (session.graph.passes == 1 ? " pass" : " passes") << ")\n";
  return 0;
}

}  // namespace ladderflow::cli
