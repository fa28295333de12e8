#include "test_support.hpp"

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>

namespace fs = std::filesystem;

namespace ladderflow::test {

CliResult run_cli(const std::string& args) {
  CliResult result;
  const std::string command = std::string(LADDERFLOW_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return result;
  std::array<char, 4096> buffer{};
  std::size_t n;
  while ((n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0) result.output.append(buffer.data(), n);
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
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
