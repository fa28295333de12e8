// What the select nodes share: the `preferred` input when it has a value,
// else the `fallback`. Both are optional, so that the node making either
// may be skipped when tracking; with neither, the node fails.
#pragma once

#include <stdexcept>
#include <string>

#include "ladderflow/plugin.hpp"

namespace ladderflow {

struct SelectPorts {
  const char* type_name;
  const char* doc;
  PortType port;
  const char* output;
  const char* what;  // "a pose", "a value"
};

inline Contract select_contract(const SelectPorts& s) {
  Contract c(s.type_name, s.doc);
  c.optional_input("preferred", s.port, "used when it has a value");
  c.optional_input("fallback", s.port, "used otherwise");
  c.output(s.output, s.port, "the one chosen");
  c.output("used_preferred", PortType::Boolean, "whether it was the preferred one");
  return c;
}

inline void select_process(const SelectPorts& s, ProcessContext& context) {
  const bool preferred = context.has_input("preferred");
  if (!preferred && !context.has_input("fallback"))
    throw std::runtime_error(std::string("neither 'preferred' nor 'fallback' has ") + s.what);
  context.set_output(s.output, context.input_value(preferred ? "preferred" : "fallback"));
  context.output("used_preferred", preferred);
}

}  // namespace ladderflow
