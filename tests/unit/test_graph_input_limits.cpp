// Graph files that would make the loader crash, hang or eat the memory:
// keys that are lists or maps, YAML alias bombs, values nested thousands
// deep; and graph parameters whose defaults refer to others.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <chrono>
#include <fstream>

#include "../support/test_support.hpp"

using namespace ladderflow;

namespace {

std::string diagnostics_of(const std::string& yaml, const std::map<std::string, std::string>& params = {}) {
  try {
    test::graph_from_yaml(yaml, params);
  } catch (const GraphError& e) {
    return e.what();
  }
  return "accepted";
}

long peak_rss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

std::string nested_lists(int depth) {
  return "nodes:\n  - {id: n, type: testing.synthetic_cloud, params: {center_m: " + std::string(depth, '[') + "1" +
         std::string(depth, ']') + "}}\n";
}

std::string write_file(const std::string& dir, const std::string& name, const std::string& text) {
  std::ofstream(dir + "/" + name) << text;
  return dir + "/" + name;
}

}  // namespace

// Found by fuzz/fuzz_graph: yaml-cpp's conversion error escaped the parser
// (std::terminate in the fuzzer, exit status 1 without the file's name in
// the CLI) for a key that is a list.
TEST(GraphInputLimits, AKeyThatIsAListIsAnErrorAtItsPosition) {
  const std::string all = diagnostics_of("nodes:\n  - {id: n, type: testing.accumulate, params: {[1, 2]: 3}}\n");
  EXPECT_NE(all.find("inline.yaml:2:48: node 'n': a key must be a single name, not a list or a map"), std::string::npos) << all;
  const std::string top = diagnostics_of("{a: 1}: x\nnodes: []\n");
  EXPECT_NE(top.find("inline.yaml:1:1: a key must be a single name"), std::string::npos) << top;
}

TEST(GraphInputLimits, AnAliasBombIsRefusedQuicklyInBoundedMemory) {
  const auto file = test::source_dir() + "/tests/hostile/alias_bomb_graph.yaml";
  const long rss_before = peak_rss_kb();
  const auto start = std::chrono::steady_clock::now();
  try {
    parse_graph_file(file);
    FAIL() << "the alias bomb was accepted";
  } catch (const GraphError& e) {
    EXPECT_NE(std::string(e.what()).find(file + ":"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("more than 100000 values in the graph (aliases that repeat aliases"),
              std::string::npos)
        << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 2.0);
  EXPECT_LT(peak_rss_kb() - rss_before, 200 * 1024);  // 9^9 values would be tens of gigabytes
}

TEST(GraphInputLimits, ValuesNestedThousandsDeepAreRefused) {
  for (int depth : {70, 1500, 5000}) {
    const std::string all = diagnostics_of(nested_lists(depth));
    // Beyond yaml-cpp's own limit (2000) its parser refuses; below, ours.
    const bool ours = all.find("values nested more than 64 levels deep") != std::string::npos;
    const bool yamls = all.find("YAML syntax error") != std::string::npos;
    EXPECT_TRUE(ours || yamls) << depth << ": " << all.substr(0, 300);
    EXPECT_NE(all.find("inline.yaml:"), std::string::npos) << all.substr(0, 300);
  }
  EXPECT_EQ(diagnostics_of(nested_lists(2)).find("levels deep"), std::string::npos);
}

TEST(GraphInputLimits, CliRejectsBombAndDeepGraphWithExitTwo) {
  const std::string dir = test::temporary_dir("graph_limits");
  const std::string deep = write_file(dir, "deep.yaml", nested_lists(5000));
  const std::string maps = write_file(dir, "deep_maps.yaml", "nodes:\n  - {id: n, type: testing.accumulate, params: {start: " +
                                                                  [] { std::string s; for (int i = 0; i < 1000; ++i) s += "{a: "; return s; }() + "1" +
                                                                  std::string(1000, '}') + "}}\n");
  for (const std::string& file : {test::source_dir() + "/tests/hostile/alias_bomb_graph.yaml", deep, maps}) {
    const auto start = std::chrono::steady_clock::now();
    const auto result = test::run_cli_bounded("validate " + file, 60);
    EXPECT_FALSE(result.timed_out) << file;
    EXPECT_EQ(result.status, 2) << file << "\n" << result.output.substr(0, 500);
    EXPECT_NE(result.output.find(file + ":"), std::string::npos) << result.output.substr(0, 500);
    EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 20.0) << file;
  }
}

TEST(GraphParamDefaults, ReferToOtherParametersAndTheGraphFolder) {
  const std::string yaml = R"(params:
  base: {default: "${graph_dir}/data"}
  scene: {default: "${base}/scan.pcd"}
  shape: plane
nodes:
  - {id: n, type: testing.synthetic_cloud, params: {shape: "${shape}", count: 10}}
)";
  const auto graph = test::graph_from_yaml(yaml);
  EXPECT_EQ(graph.params.at("scene"), graph.params.at("graph_dir") + "/data/scan.pcd");
  // --param replaces a default that others name, and is taken as given.
  const auto overridden = test::graph_from_yaml(yaml, {{"base", "/scans"}});
  EXPECT_EQ(overridden.params.at("scene"), "/scans/scan.pcd");
}

TEST(GraphParamDefaults, AnUndefinedOrCyclicReferenceIsAValidationError) {
  const std::string undefined = diagnostics_of(R"(params:
  scene: {default: "${graph_dri}/scan.pcd"}
nodes:
  - {id: n, type: testing.synthetic_cloud, params: {shape: "${scene}"}}
)");
  // Once, at the default, not again at the node that uses it.
  EXPECT_NE(undefined.find("inline.yaml:2:20: undefined graph parameter '${graph_dri}' in the default of graph parameter "
                           "'scene' (did you mean 'graph_dir'"),
            std::string::npos)
      << undefined;
  EXPECT_EQ(undefined.find("inline.yaml:4:"), std::string::npos) << undefined;
  const std::string cycle = diagnostics_of(R"(params:
  a: "${b}/x"
  b: "${a}/y"
nodes:
  - {id: n, type: testing.synthetic_cloud, params: {shape: "${a}"}}
)");
  EXPECT_NE(cycle.find("whose default depends on it (a cycle)"), std::string::npos) << cycle;
  const std::string unset = diagnostics_of(R"(params:
  model: {doc: no default}
  path: "${model}.stl"
nodes:
  - {id: n, type: testing.synthetic_cloud}
)");
  EXPECT_NE(unset.find("inline.yaml:3:9: graph parameter 'model' has no default; give it with --param model=VALUE "
                       "(named in the default of graph parameter 'path')"),
            std::string::npos)
      << unset;
}
