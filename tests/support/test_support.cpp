#include "test_support.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace ladderflow::test {

namespace {

CliResult run_cli_with_prefix(const std::string& prefix, const std::string& args) {
  CliResult result;
  const std::string command = prefix + std::string(LADDERFLOW_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace

CliResult run_cli(const std::string& args) { return run_cli_with_prefix("", args); }

CliResult run_cli_in(const std::string& dir, const std::string& args, const std::string& environment) {
  return run_cli_with_prefix("cd '" + dir + "' && " + environment + " ", args);
}

BoundedCliResult run_cli_bounded(const std::string& args, int seconds) {
  BoundedCliResult result;
  // timeout(1) passes the program's own status through, reports a kill by
  // the time limit as 137 (SIGKILL) and a death by a signal as 128 + it.
  const CliResult run = run_cli_with_prefix("timeout -s KILL " + std::to_string(seconds) + " ", args);
  result.output = run.output;
  if (run.status == 137) result.timed_out = true;
  else if (run.status > 128) result.signal = run.status - 128;
  else result.status = run.status;
  return result;
}

std::string temporary_dir(const std::string& name) {
  const fs::path dir = fs::path(LADDERFLOW_TEST_TMP) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string source_dir() { return LADDERFLOW_SOURCE_DIR; }

std::string shared_dir() {
  const fs::path dir = fs::path(LADDERFLOW_SOURCE_DIR).parent_path() / "shared";
  return fs::is_directory(dir) ? dir.string() : std::string();
}

}  // namespace ladderflow::test
