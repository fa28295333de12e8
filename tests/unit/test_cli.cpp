#include <gtest/gtest.h>

#include <cmath>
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

namespace {
// The result without what the clock decides (every "ms" and timing field).
nlohmann::json without_times(nlohmann::json json) {
  if (json.is_object()) {
    nlohmann::json kept = nlohmann::json::object();
    for (auto& [key, value] : json.items())
      if (key != "ms" && key != "timing_ms" && key != "node_ms") kept[key] = without_times(value);
    return kept;
  }
  if (json.is_array())
    for (auto& value : json) value = without_times(value);
  return json;
}
}  // namespace

// The process keeps its freed memory and asks for huge pages (apps/ladderflow/
// process_memory.hpp); with glibc's own settings the result is the same, bit
// for bit, and right.
TEST(Cli, TheProcessMemorySettingChangesNoResult) {
  const auto dir = ladderflow::test::temporary_dir("cli_memory");
  const std::string graph = ladderflow::test::source_dir() + "/graphs/ladder.yaml";
  nlohmann::json results[2];
  const char* environments[2] = {"", "LADDERFLOW_MALLOC=system"};
  for (int i = 0; i < 2; ++i) {
    const std::string out = dir + "/r" + std::to_string(i) + ".json";
    const auto r = ladderflow::test::run_cli_in(dir, "run " + graph + " --quiet --threads 2 --output " + out, environments[i]);
    ASSERT_EQ(r.status, 0) << environments[i] << "\n" << r.output;
    std::ifstream in(out);
    results[i] = nlohmann::json::parse(in);
  }
  EXPECT_EQ(without_times(results[0]).dump(), without_times(results[1]).dump());
  std::ifstream truth_file(ladderflow::test::source_dir() + "/data/scans/pattern1.truth.json");
  const auto truth = nlohmann::json::parse(truth_file)["ladders"][0]["T_sensor_model"];
  ASSERT_TRUE(results[0]["found"].get<bool>());
  const auto& pose = results[0]["T_sensor_model"];
  const double dx = pose[0][3].get<double>() - truth[0][3].get<double>();
  const double dy = pose[1][3].get<double>() - truth[1][3].get<double>();
  const double dz = pose[2][3].get<double>() - truth[2][3].get<double>();
  EXPECT_LT(std::sqrt(dx * dx + dy * dy + dz * dz), 0.02);
}

// Any other value of LADDERFLOW_MALLOC is a usage error, named, before anything runs.
TEST(Cli, AnUnknownLadderflowMallocIsAUsageError) {
  const auto dir = ladderflow::test::temporary_dir("cli_memory_bad");
  const auto r = ladderflow::test::run_cli_in(dir, "validate " + ladderflow::test::source_dir() + "/graphs/ladder.yaml",
                                              "LADDERFLOW_MALLOC=glibc");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("LADDERFLOW_MALLOC must be 'system' (glibc's defaults) or unset, not 'glibc'"), std::string::npos)
      << r.output;
}
