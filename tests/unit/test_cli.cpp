#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "../support/test_support.hpp"

namespace fs = std::filesystem;
using ladderflow::test::run_cli;

namespace {
std::string write_graph(const std::string& dir, const std::string& name, const std::string& yaml) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << yaml;
  return path;
}

const char* kTwoPass = R"(graph: two_pass
passes: 2
params: {start: 1}
nodes:
  - {id: acc, type: testing.accumulate, params: {start: "${start}", step: 2}}
edges:
  - {from: acc.out, to: acc.previous, feedback: true, initial: null}
outputs: {score: acc.out}
)";
}  // namespace

TEST(Cli, RunWritesTheResultFileWithEveryPass) {
  const auto dir = ladderflow::test::temporary_dir("cli_run");
  const auto graph = write_graph(dir, "g.yaml", kTwoPass);
  const auto result = run_cli("run " + graph + " --param start=5 --output " + dir + "/r.json");
  ASSERT_EQ(result.status, 0) << result.output;
  EXPECT_NE(result.output.find("[pass 2] acc"), std::string::npos) << result.output;
  std::ifstream in(dir + "/r.json");
  const auto json = nlohmann::json::parse(in);
  EXPECT_EQ(json["found"], false);
  EXPECT_TRUE(json["T_sensor_model"].is_null());
  EXPECT_DOUBLE_EQ(json["score"].get<double>(), 7.0);
  ASSERT_EQ(json["passes"].size(), 2u);
  EXPECT_DOUBLE_EQ(json["passes"][0]["score"].get<double>(), 5.0);
  EXPECT_DOUBLE_EQ(json["passes"][1]["score"].get<double>(), 7.0);
  EXPECT_TRUE(json["timing_ms"]["per_node"].contains("acc"));
  EXPECT_EQ(json["params"]["start"], "5");
  // Nothing but the result is left in the folder (no temporary file).
  std::size_t files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) files += entry.is_regular_file();
  EXPECT_EQ(files, 2u);
}

TEST(Cli, QuietSilencesTheNodeLog) {
  const auto dir = ladderflow::test::temporary_dir("cli_quiet");
  const auto result = run_cli("run " + write_graph(dir, "g.yaml", kTwoPass) + " --quiet");
  ASSERT_EQ(result.status, 0);
  EXPECT_EQ(result.output.find("[pass"), std::string::npos);
  EXPECT_NE(result.output.find("\"passes\""), std::string::npos);
}

TEST(Cli, UsageErrorsExitTwo) {
  const auto dir = ladderflow::test::temporary_dir("cli_usage");
  const auto graph = write_graph(dir, "g.yaml", kTwoPass);
  auto r = run_cli("frobnicate");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("unknown command 'frobnicate'"), std::string::npos);
  r = run_cli("run " + graph + " --threads many");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--threads takes a whole number"), std::string::npos);
  r = run_cli("run " + graph + " --frob");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("unknown option '--frob'"), std::string::npos);
  r = run_cli("run " + graph + " --param nope=1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(graph + ": --param nope: the graph has no parameter 'nope'"), std::string::npos) << r.output;
  r = run_cli("run " + graph + " --param start");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("--param takes NAME=VALUE"), std::string::npos);
  r = run_cli("run " + graph + " --output " + dir + "/missing/r.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(dir + "/missing/r.json: cannot write the result: folder"), std::string::npos) << r.output;
  r = run_cli("run " + dir + "/absent.yaml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find(dir + "/absent.yaml: cannot read graph file"), std::string::npos);
}

TEST(Cli, RunFailureExitsOneNamingTheFile) {
  const auto dir = ladderflow::test::temporary_dir("cli_fail");
  const auto graph = write_graph(dir, "g.yaml", R"(params: {scene: none.pcd}
nodes:
  - {id: read, type: io.read_cloud, params: {path: "${scene}"}}
)");
  const auto r = run_cli("run " + graph + " --param scene=" + dir + "/nothing.pcd --output " + dir + "/r.json");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.output.find("node 'read' (io.read_cloud) failed in pass 1: " + dir + "/nothing.pcd: no such file"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(dir + "/r.json"));  // no half-written result
}

TEST(Cli, PluginsListsEveryTypeWithParameters) {
  const auto r = run_cli("plugins");
  ASSERT_EQ(r.status, 0);
  for (const char* type : {"io.read_cloud", "io.write_cloud", "filters.crop_box", "filters.voxel_grid",
                           "geometry.box_from_pose", "testing.synthetic_cloud"})
    EXPECT_NE(r.output.find(std::string(type) + "\n"), std::string::npos) << type;
  EXPECT_NE(r.output.find("leaf_m (real, m; default 0.01; range 0.0005 .. 10)"), std::string::npos) << r.output;
  const auto one = run_cli("plugins filters.voxel_gird");
  EXPECT_EQ(one.status, 2);
  EXPECT_NE(one.output.find("did you mean 'filters.voxel_grid'"), std::string::npos);
}

TEST(Cli, DotDrawsFeedbackEdgesDashed) {
  const auto dir = ladderflow::test::temporary_dir("cli_dot");
  const auto r = run_cli("dot " + write_graph(dir, "g.yaml", kTwoPass));
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("digraph \"two_pass\""), std::string::npos);
  EXPECT_NE(r.output.find("\"acc\" -> \"acc\" [label=\"out > previous\", style=dashed"), std::string::npos) << r.output;
}
