#include "graph_session.hpp"

namespace ladderflow::cli {

GraphSession load_graph(const std::string& path, const std::map<std::string, std::string>& params,
                        const std::vector<std::string>& plugin_dirs) {
  GraphSession session;
  session.registry = std::make_unique<PluginRegistry>(PluginRegistry::default_search_dirs(plugin_dirs));
  session.definition = parse_graph_file(path);
  session.graph = validate_graph(session.definition, *session.registry, params);
  return session;
}

}  // namespace ladderflow::cli
