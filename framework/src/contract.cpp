#include "ladderflow/contract.hpp"

#include <sstream>
#include <stdexcept>

namespace ladderflow {

const char* param_type_name(ParamType type) {
  switch (type) {
    case ParamType::Real: return "real";
    case ParamType::Integer: return "integer";
    case ParamType::Boolean: return "boolean";
    case ParamType::String: return "string";
    case ParamType::RealList: return "list of reals";
  }
  return "unknown";
}

std::string param_value_text(const ParamValue& value) {
  std::ostringstream out;
  out.precision(10);
  if (const auto* d = std::get_if<double>(&value)) out << *d;
  else if (const auto* i = std::get_if<std::int64_t>(&value)) out << *i;
  else if (const auto* b = std::get_if<bool>(&value)) out << (*b ? "true" : "false");
  else if (const auto* s = std::get_if<std::string>(&value)) out << '"' << *s << '"';
  else if (const auto* list = std::get_if<std::vector<double>>(&value)) {
    out << '[';
    for (std::size_t i = 0; i < list->size(); ++i) out << (i ? ", " : "") << (*list)[i];
    out << ']';
  }
  return out.str();
}

namespace {
template <class Spec>
const Spec* find_by_name(const std::vector<Spec>& specs, const std::string& name) {
  for (const auto& spec : specs)
    if (spec.name == name) return &spec;
  return nullptr;
}
}  // namespace

const PortSpec* Contract::find_input(const std::string& name) const { return find_by_name(inputs, name); }
const PortSpec* Contract::find_output(const std::string& name) const { return find_by_name(outputs, name); }
const ParamSpec* Contract::find_param(const std::string& name) const { return find_by_name(params, name); }

void Params::set(const std::string& name, ParamValue value) {
  for (auto& entry : entries_) {
    if (entry.first == name) {
      entry.second = std::move(value);
      return;
    }
  }
  entries_.emplace_back(name, std::move(value));
}

bool Params::has(const std::string& name) const {
  for (const auto& entry : entries_)
    if (entry.first == name) return true;
  return false;
}

const ParamValue& Params::find(const std::string& name) const {
  for (const auto& entry : entries_)
    if (entry.first == name) return entry.second;
  throw std::logic_error("parameter '" + name + "' is not declared in the node's contract");
}

namespace {
template <class T>
const T& typed(const ParamValue& value, const std::string& name, const char* wanted) {
  if (const auto* v = std::get_if<T>(&value)) return *v;
  throw std::logic_error("parameter '" + name + "' is not a " + wanted);
}
}  // namespace

double Params::real(const std::string& name) const { return typed<double>(find(name), name, "real"); }
std::int64_t Params::integer(const std::string& name) const {
  return typed<std::int64_t>(find(name), name, "integer");
}
bool Params::boolean(const std::string& name) const { return typed<bool>(find(name), name, "boolean"); }
const std::string& Params::string(const std::string& name) const {
  return typed<std::string>(find(name), name, "string");
}
const std::vector<double>& Params::reals(const std::string& name) const {
  return typed<std::vector<double>>(find(name), name, "list of reals");
}

}  // namespace ladderflow
