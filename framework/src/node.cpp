#include "ladderflow/node.hpp"

#include <stdexcept>

namespace ladderflow {

// Defined here, in the core, so the vtable's key function lives in one
// library for every plugin (Boost.DLL's advice for interface classes).
Node::~Node() = default;
void Node::configure(const Params&) {}

ProcessContext::ProcessContext(const Contract& contract, int pass, std::map<std::string, Value> inputs, int threads)
    : contract_(contract), pass_(pass), threads_(threads < 1 ? 1 : threads), inputs_(std::move(inputs)) {}

bool ProcessContext::has_input(const std::string& port) const { return inputs_.count(port) != 0; }

const Value& ProcessContext::input_value(const std::string& port) const {
  auto it = inputs_.find(port);
  if (it != inputs_.end()) return it->second;
  if (!contract_.find_input(port)) throw std::logic_error("node reads undeclared input '" + port + "'");
  throw std::runtime_error("input '" + port + "' has no value in pass " + std::to_string(pass_));
}

void ProcessContext::set_output(const std::string& port, Value value) {
  const PortSpec* spec = contract_.find_output(port);
  if (!spec) throw std::logic_error("node writes undeclared output '" + port + "'");
  if (!port_type_accepts(spec->type, value.type()))
    throw std::logic_error("output '" + port + "' is declared '" + port_type_name(spec->type) +
                           "' but the node wrote '" + port_type_name(value.type()) + "'");
  outputs_[port] = std::move(value);
}

}  // namespace ladderflow
