// The CLI's argument list, read once: positionals, repeated options
// (--param, --plugin-path) and flags. Unknown options are usage errors.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

namespace ladderflow::cli {

struct CommandLine {
  std::vector<std::string> positionals;
  std::map<std::string, std::vector<std::string>> options;  // --name VALUE (repeatable)
  std::set<std::string> flags;                              // --name

  bool flag(const std::string& name) const { return flags.count(name) != 0; }
  // The last value of an option, or `fallback`.
  std::string option(const std::string& name, const std::string& fallback = "") const;
  const std::vector<std::string>& all(const std::string& name) const;
  int integer_option(const std::string& name, int fallback, int min, int max) const;
  std::map<std::string, std::string> graph_params() const;  // from --param NAME=VALUE
};

// `value_options` take a value; `flag_options` do not. Throws UsageError.
CommandLine parse_command_line(const std::vector<std::string>& args, const std::set<std::string>& value_options,
                               const std::set<std::string>& flag_options);

}  // namespace ladderflow::cli
