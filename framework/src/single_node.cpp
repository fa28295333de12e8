#include "ladderflow/single_node.hpp"

#include "ladderflow/errors.hpp"
#include "ladderflow/node.hpp"

namespace ladderflow {

std::map<std::string, Value> run_single_node(PluginRegistry& registry, const std::string& type, const Params& params,
                                             std::map<std::string, Value> inputs, int pass) {
  const NodeType* node_type = registry.find(type);
  if (!node_type) throw UsageError("unknown node type '" + type + "'");
  const Contract& contract = node_type->contract;
  Params complete;
  for (const auto& spec : contract.params) {
    if (params.has(spec.name)) {
      for (const auto& entry : params.entries())
        if (entry.first == spec.name) complete.set(spec.name, entry.second);
    } else if (spec.default_value) {
      complete.set(spec.name, *spec.default_value);
    } else {
      throw UsageError(type + ": missing required parameter '" + spec.name + "'");
    }
  }
  for (const auto& entry : params.entries())
    if (!contract.find_param(entry.first)) throw UsageError(type + ": unknown parameter '" + entry.first + "'");
  for (const auto& port : contract.inputs) {
    auto it = inputs.find(port.name);
    if (it == inputs.end()) {
      if (!port.optional) throw UsageError(type + ": input '" + port.name + "' has no value");
    } else if (!port_type_accepts(port.type, it->second.type())) {
      throw UsageError(type + ": input '" + port.name + "' expects '" + port_type_name(port.type) + "', got '" +
                       port_type_name(it->second.type()) + "'");
    }
  }
  auto node = node_type->instantiate();
  node->configure(complete);
  ProcessContext context(contract, pass, std::move(inputs));
  node->process(context);
  return context.outputs();
}

}  // namespace ladderflow
