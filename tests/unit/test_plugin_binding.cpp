// The registry opens plugins with RTLD_DEEPBIND (their symbols bound in
// their own dependencies first: PCL's libraries load in half the time)
// unless something interposes on the program's symbols, a preloaded
// library or another malloc, which the plugins must then see too. Both
// ways give the same results. The dynamic loader's own account
// (LD_DEBUG=scopes) says which way a library was opened.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/test_support.hpp"

using namespace ladderflow;

namespace {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif
#else
constexpr bool kSanitized = false;
#endif

std::string graph_in(const std::string& dir) {
  const std::string path = dir + "/g.yaml";
  std::ofstream(path) << "nodes:\n"
                         "  - {id: source, type: testing.synthetic_cloud, params: {count: 3000, shape: sphere, seed: 5}}\n"
                         "  - {id: voxel, type: filters.voxel_grid, params: {leaf_m: 0.05}}\n"
                         "  - {id: save, type: io.write_cloud, params: {path: '" + dir + "/v.pcd'}}\n"
                         "  - {id: sink, type: testing.cloud_sink}\n"
                         "edges: [source.out -> voxel.in, voxel.out -> sink.in, voxel.out -> save.in]\n"
                         "outputs: {count: sink.count, centroid: sink.centroid}\n";
  return path;
}

// The first search scope the loader gives the filters plugin: the plugin
// itself when it was opened deep-bound, the program otherwise.
std::string first_scope_of_filters(const std::string& loader_log) {
  const std::size_t object = loader_log.find("object=" + PluginRegistry::default_search_dirs()[0] + "/libladderflow_filters.so");
  if (object == std::string::npos) return "filters not loaded";
  const std::size_t scope = loader_log.find("scope 0: ", object);
  if (scope == std::string::npos) return "no scope";
  const std::size_t begin = scope + 9;
  return loader_log.substr(begin, loader_log.find_first_of(" \n", begin) - begin);
}

nlohmann::json outputs_of(const std::string& result) {
  std::ifstream in(result);
  return nlohmann::json::parse(in)["outputs"];
}

}  // namespace

TEST(PluginBinding, DeepWhereNothingInterposesAndNotUnderAPreload) {
  if (kSanitized) GTEST_SKIP() << "a sanitizer's runtime interposes malloc: plugins are never deep-bound";
  const std::string dir = test::temporary_dir("plugin_binding");
  const std::string graph = graph_in(dir);
  const auto deep = test::run_cli_in(dir, "run " + graph + " --quiet --output " + dir + "/deep.json", "LD_DEBUG=scopes");
  ASSERT_EQ(deep.status, 0) << deep.output.substr(0, 2000);
  EXPECT_EQ(first_scope_of_filters(deep.output), PluginRegistry::default_search_dirs()[0] + "/libladderflow_filters.so");
  // Any preloaded library (here one the program loads anyway) turns it off.
  const auto plain = test::run_cli_in(dir, "run " + graph + " --quiet --output " + dir + "/plain.json",
                                      "LD_PRELOAD=libm.so.6 LD_DEBUG=scopes");
  ASSERT_EQ(plain.status, 0) << plain.output.substr(0, 2000);
  EXPECT_NE(first_scope_of_filters(plain.output).find("ladderflow"), std::string::npos);
  EXPECT_EQ(first_scope_of_filters(plain.output).find("libladderflow_filters.so"), std::string::npos);
  EXPECT_EQ(outputs_of(dir + "/deep.json"), outputs_of(dir + "/plain.json"));
  EXPECT_GT(outputs_of(dir + "/deep.json")["count"].get<int>(), 100);
}
