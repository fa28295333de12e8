// Where plugins may come from: the build's folder, LADDERFLOW_PLUGIN_PATH
// and --plugin-path, never the working directory; and only from files and
// folders nobody but their owner and root can change.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>

#include "../support/test_support.hpp"

namespace fs = std::filesystem;
using namespace ladderflow;

namespace {

// The build's testing plugin, copied into a folder of its own, under a
// family name no other library has, so the copy is the only candidate.
std::string plugin_copy(const std::string& name) {
  const std::string dir = test::temporary_dir(name);
  fs::copy_file(fs::path(PluginRegistry::default_search_dirs()[0]) / "libladderflow_testing.so",
                fs::path(dir) / "libladderflow_testing.so");
  fs::permissions(dir, fs::perms(0755));
  fs::permissions(dir + "/libladderflow_testing.so", fs::perms(0755));
  return dir;
}

std::string refusal(const std::string& dir) {
  PluginRegistry registry({dir});
  try {
    registry.find("testing.accumulate");
  } catch (const UsageError& e) {
    return e.what();
  }
  return registry.opened_libraries().empty() ? "not found" : "loaded";
}

}  // namespace

TEST(PluginTrust, ASafeCopyLoads) { EXPECT_EQ(refusal(plugin_copy("trust_safe")), "loaded"); }

TEST(PluginTrust, AWorldWritableFolderIsRefused) {
  const std::string dir = plugin_copy("trust_world_folder");
  fs::permissions(dir, fs::perms(0777));
  EXPECT_EQ(refusal(dir), dir + ": plugin folder refused: anyone may write to it (a plugin runs as ladderflow; only its "
                                "owner or root may be able to change it: chmod go-w)");
  // Through the CLI: exit status 2, naming the folder.
  const auto result = test::run_cli("plugins testing.accumulate --plugin-path " + dir);
  EXPECT_EQ(result.status, 0) << "the build's own testing plugin comes first: " << result.output;
  const auto all = test::run_cli("plugins --plugin-path " + dir);
  EXPECT_EQ(all.status, 2) << all.output;
  EXPECT_NE(all.output.find(dir + ": plugin folder refused: anyone may write to it"), std::string::npos) << all.output;
}

TEST(PluginTrust, AGroupWritableLibraryIsRefused) {
  const std::string dir = plugin_copy("trust_group_file");
  fs::permissions(dir + "/libladderflow_testing.so", fs::perms(0775));
  EXPECT_NE(refusal(dir).find(dir + "/libladderflow_testing.so: plugin library refused: its group may write to it"),
            std::string::npos);
}

TEST(PluginTrust, ALibraryOwnedByAnotherUserIsRefused) {
  if (::geteuid() != 0) GTEST_SKIP() << "giving a file to another user needs root";
  const std::string dir = plugin_copy("trust_other_owner");
  ASSERT_EQ(::chown((dir + "/libladderflow_testing.so").c_str(), 65534, 65534), 0);
  EXPECT_NE(refusal(dir).find("plugin library refused: it is owned by another user (uid 65534)"), std::string::npos);
}

TEST(PluginTrust, APluginInTheWorkingDirectoryIsNotPickedUp) {
  // A library built for another ABI: were it opened, `plugins` would fail.
  const std::string dir = test::temporary_dir("trust_cwd");
  fs::copy_file(std::string(LADDERFLOW_ABI_PLUGIN_DIR) + "/libladderflow_abi_mismatch.so", dir + "/libladderflow_abi_mismatch.so");
  fs::create_directories(dir + "/plugins");
  fs::copy_file(dir + "/libladderflow_abi_mismatch.so", dir + "/plugins/libladderflow_abi_mismatch.so");
  const auto result = test::run_cli_in(dir, "plugins");
  EXPECT_EQ(result.status, 0) << result.output;
  EXPECT_EQ(result.output.find("abi_mismatch"), std::string::npos) << result.output;
  // A relative LADDERFLOW_PLUGIN_PATH would mean the working directory of
  // each run: refused, naming it.
  const auto relative = test::run_cli_in(dir, "plugins", "LADDERFLOW_PLUGIN_PATH=plugins");
  EXPECT_EQ(relative.status, 2) << relative.output;
  EXPECT_NE(relative.output.find("LADDERFLOW_PLUGIN_PATH: 'plugins' is a relative folder"), std::string::npos) << relative.output;
  // Named explicitly (an absolute path), the folder is searched.
  const auto named = test::run_cli("plugins --plugin-path " + dir);
  EXPECT_EQ(named.status, 2) << named.output;
  EXPECT_NE(named.output.find("built for ladderflow ABI version 999"), std::string::npos) << named.output;
}
