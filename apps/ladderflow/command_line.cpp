#include "command_line.hpp"

#include <cstdlib>

#include "ladderflow/errors.hpp"

namespace ladderflow::cli {

std::string CommandLine::option(const std::string& name, const std::string& fallback) const {
  auto it = options.find(name);
  return it == options.end() || it->second.empty() ? fallback : it->second.back();
}

const std::vector<std::string>& CommandLine::all(const std::string& name) const {
  static const std::vector<std::string> none;
  auto it = options.find(name);
  return it == options.end() ? none : it->second;
}

int CommandLine::integer_option(const std::string& name, int fallback, int min, int max) const {
  const std::string text = option(name);
  if (text.empty()) return fallback;
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size() || value < min || value > max)
    throw UsageError("--" + name + " takes a whole number from " + std::to_string(min) + " to " + std::to_string(max) +
                     ", not '" + text + "'");
  return static_cast<int>(value);
}

std::map<std::string, std::string> CommandLine::graph_params() const {
  std::map<std::string, std::string> params;
  for (const auto& text : all("param")) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
      throw UsageError("--param takes NAME=VALUE, not '" + text + "'");
    params[text.substr(0, eq)] = text.substr(eq + 1);
  }
  return params;
}

CommandLine parse_command_line(const std::vector<std::string>& args, const std::set<std::string>& value_options,
                               const std::set<std::string>& flag_options) {
  CommandLine line;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--", 0) != 0 || arg == "--") {
      line.positionals.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::string value;
    bool has_value = false;
    const auto eq = name.find('=');
    if (eq != std::string::npos && value_options.count(name.substr(0, eq))) {
      value = name.substr(eq + 1);
      name = name.substr(0, eq);
      has_value = true;
    }
    if (flag_options.count(name)) {
      line.flags.insert(name);
    } else if (value_options.count(name)) {
      if (!has_value) {
        if (i + 1 >= args.size()) throw UsageError("--" + name + " needs a value");
        value = args[++i];
      }
      line.options[name].push_back(value);
    } else {
      throw UsageError("unknown option '" + arg + "' (see --help)");
    }
  }
  return line;
}

}  // namespace ladderflow::cli
