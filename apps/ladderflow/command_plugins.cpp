#include <algorithm>
#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "ladderflow/errors.hpp"
#include "ladderflow/plugin_registry.hpp"
#include "ladderflow/validated_graph.hpp"

namespace ladderflow::cli {

namespace {

void print_type(const NodeType& type) {
  const Contract& c = type.contract;
  std::cout << c.type_name << "\n  " << c.doc << "\n  library: " << type.library_path << "\n";
  auto ports = [](const char* title, const std::vector<PortSpec>& list) {
    if (list.empty()) return;
    std::cout << "  " << title << ":\n";
    for (const auto& p : list)
      std::cout << "    " << p.name << " (" << port_type_name(p.type) << (p.optional ? ", optional" : "") << "): " << p.doc
                << "\n";
  };
  ports("inputs", c.inputs);
  ports("outputs", c.outputs);
  if (!c.params.empty()) std::cout << "  params:\n";
  for (const auto& p : c.params) {
    std::cout << "    " << p.name << " (" << param_type_name(p.type);
    if (p.list_size) std::cout << " of " << p.list_size;
    if (!p.unit.empty()) std::cout << ", " << p.unit;
    std::cout << "; " << (p.default_value ? "default " + param_value_text(*p.default_value) : std::string("required"));
    if (p.min || p.max)
      std::cout << "; range " << (p.min ? param_value_text(*p.min) : "-inf") << " .. "
                << (p.max ? param_value_text(*p.max) : "inf");
    std::cout << "): " << p.doc << "\n";
  }
}

}  // namespace

int command_plugins(const Args& args) {
  const auto line = parse_command_line(args, {"plugin-path"}, {"help"});
  if (line.flag("help") || line.positionals.size() > 1) {
    std::cout << "usage: ladderflow plugins [TYPE] [--plugin-path DIR]...\n"
                 "Lists every node type found in the plugin folders, with its ports and\n"
                 "parameters (read from the node contracts); with TYPE, that one only.\n";
    return line.flag("help") ? 0 : 2;
  }
  PluginRegistry registry(PluginRegistry::default_search_dirs(line.all("plugin-path")));
  if (line.positionals.size() == 1) {
    const std::string& name = line.positionals[0];
    const NodeType* type = registry.find(name);
    if (!type) {
      std::vector<std::string> names;
      for (const NodeType* t : registry.load_all()) names.push_back(t->contract.type_name);
      const auto near = nearest_names(name, names);
      throw UsageError("unknown node type '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near[0] + "'?)"));
    }
    print_type(*type);
    return 0;
  }
  auto types = registry.load_all();
  std::sort(types.begin(), types.end(),
            [](const NodeType* a, const NodeType* b) { return a->contract.type_name < b->contract.type_name; });
  for (const NodeType* type : types) {
    print_type(*type);
    std::cout << "\n";
  }
  std::cout << types.size() << " node types from " << registry.opened_libraries().size() << " libraries\n";
  return 0;
}

}  // namespace ladderflow::cli
