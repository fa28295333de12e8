// A node type's contract: what it consumes, produces and accepts as
// parameters, declared apart from processing. The validator and
// `ladderflow plugins` both read it, so it is the one source of truth.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "ladderflow/export.hpp"
#include "ladderflow/value.hpp"

namespace ladderflow {

enum class ParamType { Real, Integer, Boolean, String, RealList };
LADDERFLOW_API const char* param_type_name(ParamType type);

using ParamValue = std::variant<double, std::int64_t, bool, std::string, std::vector<double>>;
LADDERFLOW_API std::string param_value_text(const ParamValue& value);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Real;
  std::optional<ParamValue> default_value;  // none: the parameter is required
  std::optional<double> min, max;           // inclusive; for lists, each element
  std::size_t list_size = 0;                // RealList: exact length, 0 = any
  std::string unit;
  std::string doc;

  ParamSpec& range(double lo, double hi) { min = lo; max = hi; return *this; }
  ParamSpec& at_least(double lo) { min = lo; return *this; }
  ParamSpec& with_unit(std::string u) { unit = std::move(u); return *this; }
  ParamSpec& size(std::size_t n) { list_size = n; return *this; }
};

struct PortSpec {
  std::string name;
  PortType type = PortType::Cloud;
  std::string doc;
  bool optional = false;  // inputs only: the node runs without it
};

struct LADDERFLOW_API Contract {
  std::string type_name;  // dotted: family.name
  std::string doc;
  std::vector<PortSpec> inputs;
  std::vector<PortSpec> outputs;
  std::vector<ParamSpec> params;
  // A node is a function of its inputs and parameters, so in a later pass
  // whose inputs are the very values of the pass before, the executor
  // reuses its outputs instead of running it again (the model branch of a
  // two-pass graph runs once). Nodes that read the pass number or act on
  // the world (write files) say runs_every_pass().
  bool reuse_across_passes = true;

  Contract(std::string type, std::string description) : type_name(std::move(type)), doc(std::move(description)) {}

  Contract& input(std::string name, PortType type, std::string description) {
    inputs.push_back({std::move(name), type, std::move(description), false});
    return *this;
  }
  Contract& optional_input(std::string name, PortType type, std::string description) {
    inputs.push_back({std::move(name), type, std::move(description), true});
    return *this;
  }
  Contract& runs_every_pass() {
    reuse_across_passes = false;
    return *this;
  }
  Contract& output(std::string name, PortType type, std::string description) {
    outputs.push_back({std::move(name), type, std::move(description), false});
    return *this;
  }
  // Adds a parameter and returns it for range()/with_unit(); `fallback`
  // std::nullopt makes it required.
  ParamSpec& param(std::string name, ParamType type, std::optional<ParamValue> fallback, std::string description) {
    ParamSpec spec;
    spec.name = std::move(name);
    spec.type = type;
    spec.default_value = std::move(fallback);
    spec.doc = std::move(description);
    params.push_back(std::move(spec));
    return params.back();
  }
  ParamSpec& real(std::string name, double fallback, std::string description) {
    return param(std::move(name), ParamType::Real, ParamValue(fallback), std::move(description));
  }
  ParamSpec& integer(std::string name, std::int64_t fallback, std::string description) {
    return param(std::move(name), ParamType::Integer, ParamValue(fallback), std::move(description));
  }
  ParamSpec& boolean(std::string name, bool fallback, std::string description) {
    return param(std::move(name), ParamType::Boolean, ParamValue(fallback), std::move(description));
  }
  ParamSpec& string(std::string name, std::optional<std::string> fallback, std::string description) {
    std::optional<ParamValue> value;
    if (fallback) value = ParamValue(*fallback);
    return param(std::move(name), ParamType::String, std::move(value), std::move(description));
  }
  ParamSpec& reals(std::string name, std::vector<double> fallback, std::string description) {
    return param(std::move(name), ParamType::RealList, ParamValue(std::move(fallback)), std::move(description));
  }

  const PortSpec* find_input(const std::string& name) const;
  const PortSpec* find_output(const std::string& name) const;
  const ParamSpec* find_param(const std::string& name) const;
};

// Parameter values of one node, checked against its contract and completed
// with defaults by the core before configure() sees them.
class LADDERFLOW_API Params {
 public:
  void set(const std::string& name, ParamValue value);
  bool has(const std::string& name) const;

  double real(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& string(const std::string& name) const;
  const std::vector<double>& reals(const std::string& name) const;

  const std::vector<std::pair<std::string, ParamValue>>& entries() const { return entries_; }

 private:
  const ParamValue& find(const std::string& name) const;
  std::vector<std::pair<std::string, ParamValue>> entries_;
};

}  // namespace ladderflow
