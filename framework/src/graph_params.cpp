// The graph's parameters and the nodes': graph-level defaults and
// --param overrides, ${name} references expanded once, node parameters
// converted to their contract's types and checked against its ranges.
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>

#include "graph_params.hpp"

namespace ladderflow::validation {

bool parse_real(const std::string& text, double& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(out);
}

bool parse_integer(const std::string& text, std::int64_t& out) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtoll(text.c_str(), &end, 10);
  return errno == 0 && end == text.c_str() + text.size();
}

bool parse_boolean(const std::string& text, bool& out) {
  if (text == "true" || text == "True") return out = true, true;
  if (text == "false" || text == "False") return out = false, true;
  return false;
}

bool flat_list_text(const RawValue& list, std::string& out) {
  if (list.kind != RawValue::Kind::Sequence) return false;
  std::string text = "[";
  for (const auto& item : list.items) {
    if (item.kind != RawValue::Kind::Scalar) return false;
    text += (text.size() > 1 ? ", " : "") + item.scalar;
  }
  out = text + "]";
  return true;
}

void GraphParams::resolve() {
  // Built in: the folder of the graph file, so a graph can name files
  // beside it whatever the working directory (${graph_dir}/../data/...).
  const std::string graph_dir =
      graph_.file.empty() ? "." : std::filesystem::absolute(graph_.file).parent_path().lexically_normal().string();
  values_["graph_dir"] = graph_dir;
  std::set<std::string> declared;
  for (const auto& param : graph_.params) {
    if (!declared.insert(param.name).second) {
      fail(param.where, "graph parameter '" + param.name + "' is declared twice");
      continue;
    }
    auto override_it = overrides_.find(param.name);
    if (override_it != overrides_.end()) {
      values_[param.name] = override_it->second;
    } else if (param.default_value && param.default_value->kind == RawValue::Kind::Scalar) {
      values_[param.name] = param.default_value->scalar;  // ${...} expanded below
    } else if (param.default_value && param.default_value->kind == RawValue::Kind::Sequence) {
      // A list of numbers (a gravity direction) travels as its text
      // "[x, y, z]", as it would come from --param; the node reads it.
      std::string text;
      if (flat_list_text(*param.default_value, text)) values_[param.name] = text;
      else fail(param.where, "graph parameter '" + param.name + "' must have a single value or a flat list as its default");
    } else if (param.default_value && param.default_value->kind != RawValue::Kind::Null) {
      fail(param.where, "graph parameter '" + param.name + "' must have a single value or a flat list as its default");
    } else {
      missing_params_.insert(param.name);
    }
  }
  expand_defaults();
  std::vector<std::string> names(declared.begin(), declared.end());
  for (const auto& entry : overrides_) {
    if (!declared.count(entry.first))
      fail({graph_.file, 0, 0}, "--param " + entry.first + ": the graph has no parameter '" + entry.first + "'" +
                                    did_you_mean(entry.first, names));
  }
}

// A default may name ${graph_dir} and other graph parameters: each is
// expanded here, once, so that an undefined name is a validation error at
// the default, not a path with "${...}" in it failing in the middle of a
// run. Values given with --param are taken as they are.
void GraphParams::expand_defaults() {
  std::map<std::string, const GraphParamDef*> defaults;
  for (const auto& param : graph_.params)
    if (!overrides_.count(param.name) && values_.count(param.name) && param.default_value)
      defaults.emplace(param.name, &param);
  std::set<std::string> done, expanding;
  std::function<void(const GraphParamDef&)> expand = [&](const GraphParamDef& param) {
    if (done.count(param.name)) return;
    expanding.insert(param.name);
    const SourceLocation& where = param.default_value->where;
    const std::string text = values_.at(param.name);
    // Every default it names is final before it is put in.
    bool cyclic = false;
    for (std::size_t open = text.find("${"); open != std::string::npos; open = text.find("${", open + 2)) {
      const std::size_t close = text.find('}', open);
      if (close == std::string::npos) break;  // substitute() reports it
      const std::string name = text.substr(open + 2, close - open - 2);
      auto it = defaults.find(name);
      if (it == defaults.end() || done.count(name)) continue;
      if (!expanding.count(name)) {
        expand(*it->second);
      } else if (!cyclic) {
        fail(where, "the default of graph parameter '" + param.name + "' refers to '${" + name +
                        "}', whose default depends on it (a cycle)");
        cyclic = true;
      }
    }
    expanding.erase(param.name);
    done.insert(param.name);
    values_.erase(param.name);
    std::string expanded;
    if (!cyclic && substitute(text, where, "", expanded, "in the default of graph parameter '" + param.name + "'"))
      values_[param.name] = expanded;
    else
      failed_params_.insert(param.name);  // reported once, here, not again by every node using it
  };
  for (const auto& entry : defaults) expand(*entry.second);
}

// Replaces every ${name} in `text`; false (with a diagnostic) on an
// undefined or unset name. `context` says where the text came from.
bool GraphParams::substitute(const std::string& text, const SourceLocation& where, const std::string& node,
                             std::string& out, const std::string& context) {
  const std::string in_context = context.empty() ? "" : " " + context;
  out.clear();
  std::size_t pos = 0;
  bool ok = true;
  while (true) {
    const std::size_t open = text.find("${", pos);
    if (open == std::string::npos) break;
    const std::size_t close = text.find('}', open);
    if (close == std::string::npos) {
      fail(where, "unterminated '${' in '" + text + "'", node);
      return false;
    }
    out += text.substr(pos, open - pos);
    const std::string name = text.substr(open + 2, close - open - 2);
    auto it = values_.find(name);
    if (it != values_.end()) {
      out += it->second;
    } else if (failed_params_.count(name)) {
      ok = false;  // its default's error is reported already
    } else if (missing_params_.count(name)) {
      fail(where, "graph parameter '" + name + "' has no default; give it with --param " + name + "=VALUE" +
                      (context.empty() ? "" : " (named " + context + ")"), node);
      ok = false;
    } else {
      std::vector<std::string> names = {"graph_dir"};
      for (const auto& p : graph_.params) names.push_back(p.name);
      fail(where, "undefined graph parameter '${" + name + "}'" + in_context + did_you_mean(name, names), node);
      ok = false;
    }
    pos = close + 1;
  }
  out += text.substr(pos);
  return ok;
}

bool GraphParams::convert(const RawValue& raw, const ParamSpec& spec, const std::string& node, ParamValue& out) {
  const std::string expected = std::string("parameter '") + spec.name + "' expects " + param_type_name(spec.type);
  if (spec.type == ParamType::RealList && raw.kind == RawValue::Kind::Scalar) {
    // A graph parameter holding a list: "${distances}" -> "[0.1, 0.05]".
    std::string text;
    if (!substitute(raw.scalar, raw.where, node, text)) return false;
    RawValue list;
    list.kind = RawValue::Kind::Sequence;
    list.where = raw.where;
    const auto open = text.find_first_not_of(" \t"), close = text.find_last_not_of(" \t");
    if (open == std::string::npos || text[open] != '[' || text[close] != ']') {
      fail(raw.where, expected + ", e.g. [1.0, 2.0], got '" + text + "'", node);
      return false;
    }
    std::size_t start = open + 1;
    while (start < close) {
      const std::size_t end = std::min(text.find(',', start), close);
      RawValue item;
      item.kind = RawValue::Kind::Scalar;
      item.where = raw.where;
      const std::string part = text.substr(start, end - start);
      const auto b = part.find_first_not_of(" \t"), e = part.find_last_not_of(" \t");
      item.scalar = b == std::string::npos ? "" : part.substr(b, e - b + 1);
      if (!item.scalar.empty() || end < close) list.items.push_back(item);
      start = end + 1;
    }
    return convert(list, spec, node, out);
  }
  if (spec.type == ParamType::RealList) {
    if (raw.kind != RawValue::Kind::Sequence) {
      fail(raw.where, expected + ", e.g. [1.0, 2.0]", node);
      return false;
    }
    std::vector<double> list;
    for (const auto& item : raw.items) {
      std::string text;
      double value = 0;
      if (item.kind == RawValue::Kind::Scalar && !substitute(item.scalar, item.where, node, text)) return false;
      if (item.kind != RawValue::Kind::Scalar || !parse_real(text, value)) {
        fail(item.where, expected + ", but an element is not a number", node);
        return false;
      }
      list.push_back(value);
    }
    if (spec.list_size && list.size() != spec.list_size) {
      fail(raw.where, expected + " of " + std::to_string(spec.list_size) + " numbers, got " + std::to_string(list.size()), node);
      return false;
    }
    out = list;
    return true;
  }
  if (raw.kind != RawValue::Kind::Scalar) {
    fail(raw.where, expected + ", not a " + (raw.kind == RawValue::Kind::Sequence ? "list" : raw.kind == RawValue::Kind::Map ? "map" : "null"), node);
    return false;
  }
  std::string text;
  if (!substitute(raw.scalar, raw.where, node, text)) return false;
  switch (spec.type) {
    case ParamType::Real: {
      double value = 0;
      if (!parse_real(text, value)) break;
      out = value;
      return true;
    }
    case ParamType::Integer: {
      std::int64_t value = 0;
      if (!parse_integer(text, value)) break;
      out = value;
      return true;
    }
    case ParamType::Boolean: {
      bool value = false;
      if (!parse_boolean(text, value)) break;
      out = value;
      return true;
    }
    case ParamType::String:
      out = text;
      return true;
    case ParamType::RealList:
      break;
  }
  fail(raw.where, expected + ", got '" + text + "'", node);
  return false;
}

void GraphParams::check_range(const RawValue& raw, const ParamSpec& spec, const std::string& node,
                              const ParamValue& value) {
  std::vector<double> numbers;
  if (const auto* d = std::get_if<double>(&value)) numbers.push_back(*d);
  if (const auto* i = std::get_if<std::int64_t>(&value)) numbers.push_back(static_cast<double>(*i));
  if (const auto* list = std::get_if<std::vector<double>>(&value)) numbers = *list;
  for (double number : numbers) {
    if ((spec.min && number < *spec.min) || (spec.max && number > *spec.max)) {
      std::string range = spec.min && spec.max ? "from " + param_value_text(*spec.min) + " to " + param_value_text(*spec.max)
                          : spec.min ? "at least " + param_value_text(*spec.min)
                                     : "at most " + param_value_text(*spec.max);
      fail(raw.where, "parameter '" + spec.name + "' is " + param_value_text(number) + ", out of range (" + range +
                          (spec.unit.empty() ? "" : " " + spec.unit) + ")", node);
      return;
    }
  }
}

void GraphParams::resolve_node(const NodeDef& def, const Contract& contract, Params& params) {
  std::set<std::string> given;
  for (const auto& entry : def.params) {
    const ParamSpec* spec = contract.find_param(entry.first);
    if (!spec) {
      std::vector<std::string> names;
      for (const auto& p : contract.params) names.push_back(p.name);
      fail(entry.second.where, "unknown parameter '" + entry.first + "' for " + contract.type_name +
                                   did_you_mean(entry.first, names), def.id);
      continue;
    }
    if (!given.insert(entry.first).second) {
      fail(entry.second.where, "parameter '" + entry.first + "' is given twice", def.id);
      continue;
    }
    ParamValue value;
    if (!convert(entry.second, *spec, def.id, value)) continue;
    check_range(entry.second, *spec, def.id, value);
    params.set(spec->name, std::move(value));
  }
  for (const auto& spec : contract.params) {
    if (given.count(spec.name)) continue;
    if (spec.default_value) params.set(spec.name, *spec.default_value);
    else fail(def.where, "missing required parameter '" + spec.name + "' of " + contract.type_name, def.id);
  }
}

}  // namespace ladderflow::validation
