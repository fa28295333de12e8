// A graph loaded once and run many times: the executor's reuse of the last
// run, given outputs, skipped nodes and first-pass values; the session on
// files and in-memory scans; the graph format's tracking checks.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "../support/test_support.hpp"
#include "ladderflow/errors.hpp"
#include "ladderflow/single_node.hpp"
#include "session.hpp"

using namespace ladderflow;
using ladderflow::test::graph_from_yaml;

namespace {

const char* kSourceSink = R"(params:
  seed: {default: 3}
nodes:
  - id: source
    type: testing.synthetic_cloud
    params: {shape: box, count: 2000, size_m: [1, 1, 1], seed: "${seed}"}
  - id: sink
    type: testing.cloud_sink
edges:
  - source.out -> sink.in
outputs:
  count: sink.count
  centroid: sink.centroid
)";

double centroid_x(const RunResult& result, const ValidatedGraph& graph) {
  return result.output(graph, "centroid").get<Pose>().matrix(0, 3);
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = ladderflow::test::temporary_dir("session") + "/" + name;
  std::ofstream(path) << text;
  return path;
}

std::string ascii_pcd(const std::vector<std::array<float, 3>>& points) {
  std::string text = "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH " +
                     std::to_string(points.size()) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
                     std::to_string(points.size()) + "\nDATA ascii\n";
  for (const auto& p : points) text += std::to_string(p[0]) + " " + std::to_string(p[1]) + " " + std::to_string(p[2]) + "\n";
  return text;
}

// The validator's message for a graph, or "valid".
std::string problems(const std::string& yaml) {
  try {
    graph_from_yaml(yaml);
  } catch (const GraphError& e) {
    return std::string(e.what());
  }
  return std::string("valid");
}

}  // namespace

TEST(ExecutorAcrossRuns, UnchangedNodesGiveTheLastRunsOutputs) {
  const ValidatedGraph graph = graph_from_yaml(kSourceSink);
  Executor executor(graph);
  const RunResult first = executor.run({1});
  EXPECT_FALSE(first.passes[0].runs[0].from_last_run);
  const RunResult second = executor.run({1});
  EXPECT_TRUE(second.passes[0].runs[0].from_last_run);
  EXPECT_TRUE(second.passes[0].runs[1].from_last_run);
  EXPECT_EQ(second.output(graph, "count"), first.output(graph, "count"));  // the very same value

  // Another seed: the source is configured anew and runs, and so does the
  // sink, whose input changed.
  const ValidatedGraph reseeded = graph_from_yaml(kSourceSink, {{"seed", "4"}});
  executor.reconfigure(reseeded);
  const RunResult third = executor.run({1});
  EXPECT_FALSE(third.passes[0].runs[0].from_last_run);
  EXPECT_FALSE(third.passes[0].runs[1].from_last_run);
  EXPECT_NE(centroid_x(third, reseeded), centroid_x(first, graph));
}

TEST(ExecutorAcrossRuns, AFileRewrittenBetweenRunsIsReadAgain) {
  const std::string path = write_file("moving.pcd", ascii_pcd({{1, 0, 0}, {3, 0, 0}}));
  const std::string yaml = "nodes:\n  - id: read\n    type: io.read_cloud\n    params: {path: \"" + path +
                           "\"}\n  - id: sink\n    type: testing.cloud_sink\nedges:\n  - read.out -> sink.in\n"
                           "outputs:\n  centroid: sink.centroid\n";
  const ValidatedGraph graph = graph_from_yaml(yaml);
  Executor executor(graph);
  EXPECT_DOUBLE_EQ(centroid_x(executor.run({1}), graph), 2.0);
  const RunResult same = executor.run({1});
  EXPECT_TRUE(same.passes[0].runs[0].from_last_run);
  std::ofstream(path) << ascii_pcd({{5, 0, 0}, {7, 0, 0}, {9, 0, 0}});
  const RunResult rewritten = executor.run({1});
  EXPECT_FALSE(rewritten.passes[0].runs[0].from_last_run);
  EXPECT_DOUBLE_EQ(centroid_x(rewritten, graph), 7.0);
}

TEST(ExecutorAcrossRuns, GivenOutputsStandInForTheNode) {
  const ValidatedGraph graph = graph_from_yaml(kSourceSink);
  Executor executor(graph);
  PointCloud cloud;
  cloud.points = {{2, 0, 0}, {4, 0, 0}};
  RunOptions options;
  options.threads = 1;
  options.given_outputs[graph.node_index("source")] = {{"out", Value::of(cloud)}};
  const RunResult result = executor.run(options);
  EXPECT_TRUE(result.passes[0].runs[0].given);
  EXPECT_EQ(result.output(graph, "count").get<std::int64_t>(), 2);
  EXPECT_DOUBLE_EQ(centroid_x(result, graph), 3.0);

  options.given_outputs[graph.node_index("source")] = {{"out", Value::of(1.5)}};  // a scalar for a cloud
  try {
    executor.run(options);
    FAIL() << "a given output of the wrong type must be refused";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("node 'source'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("given output 'out' is 'scalar', not 'cloud'"), std::string::npos) << e.what();
  }
}

TEST(ExecutorAcrossRuns, FirstPassValuesReplaceTheInitialValueAndSkippedNodesDoNotRun) {
  const ValidatedGraph graph = graph_from_yaml(R"(passes: 3
nodes:
  - id: acc
    type: testing.accumulate
    params: {start: 10, step: 5}
  - id: other
    type: testing.accumulate
    params: {start: 1, step: 1}
edges:
  - {from: acc.out, to: acc.previous, feedback: true, initial: null}
outputs:
  value: acc.out
  other: other.out
)");
  Executor executor(graph);
  RunOptions options;
  options.threads = 1;
  options.first_pass_values[0] = Value::of(100.0);
  options.skipped = {graph.node_index("other")};
  options.passes = 2;
  const RunResult result = executor.run(options);
  ASSERT_EQ(result.passes.size(), 2u);
  EXPECT_DOUBLE_EQ(result.output(graph, "value", 1).get<double>(), 105.0);
  EXPECT_DOUBLE_EQ(result.output(graph, "value", 2).get<double>(), 110.0);
  EXPECT_TRUE(result.output(graph, "other").empty());
  EXPECT_TRUE(result.passes[0].runs[1].skipped);
}

// An edge carried between scans only (`scans_only`): every pass of the
// scan gets its first-pass value, the last scan's, where a feedback edge
// would give the pass before's.
TEST(ExecutorAcrossRuns, AnEdgeCarriedBetweenScansOnlyGivesEveryPassTheFirstPassValue) {
  const ValidatedGraph graph = graph_from_yaml(R"(passes: 3
nodes:
  - id: acc
    type: testing.accumulate
    params: {start: 10, step: 5}
edges:
  - {from: acc.out, to: acc.previous, feedback: true, initial: null, next_scan_if: acc.reached, scans_only: true}
outputs:
  value: acc.out
)");
  ASSERT_TRUE(graph.edges[0].scans_only);
  Executor executor(graph);
  RunOptions options;
  options.threads = 1;
  options.first_pass_values[0] = Value::of(100.0);
  const RunResult result = executor.run(options);
  ASSERT_EQ(result.passes.size(), 3u);
  for (int pass = 1; pass <= 3; ++pass) EXPECT_DOUBLE_EQ(result.output(graph, "value", pass).get<double>(), 105.0) << pass;
  // No value from the last scan: every pass gets `initial` (none: `start`), as the first does.
  const RunResult fresh = executor.run(RunOptions{});
  for (int pass = 1; pass <= 3; ++pass) EXPECT_DOUBLE_EQ(fresh.output(graph, "value", pass).get<double>(), 10.0) << pass;
}

TEST(Session, AnInMemoryScanGivesTheResultOfItsFile) {
  const std::string scans = ladderflow::test::source_dir() + "/data/scans/";
  Session session(ladderflow::test::source_dir() + "/graphs/ladder.yaml", {}, {{}, 1, {}});
  const ScanOutcome from_file = session.run({{"scene", scans + "pattern1.pcd"}});
  ASSERT_TRUE(from_file.json["found"].get<bool>());

  Params params;
  params.set("path", scans + "pattern1.pcd");
  PointCloud cloud = run_single_node(session.registry(), "io.read_cloud", params).at("out").get<PointCloud>();
  cloud.points.push_back(Eigen::Vector3f(NAN, 0, 0));  // dropped and counted, as from a file
  const ScanOutcome from_memory = session.run_cloud(cloud);
  EXPECT_EQ(from_memory.json["T_sensor_model"], from_file.json["T_sensor_model"]);
  EXPECT_EQ(from_memory.json["score"], from_file.json["score"]);
  EXPECT_EQ(from_memory.json["passes"].size(), from_file.json["passes"].size());
  // The model was read and sampled once for both runs.
  const std::size_t model = from_memory.graph->node_index("model");
  EXPECT_TRUE(from_memory.result.passes[0].runs[model].from_last_run);
}

TEST(Session, AnInMemoryScanNeedsAGraphThatReadsTheScene) {
  const std::string path = write_file("no_scene.yaml", kSourceSink);
  Session session(path);
  try {
    session.run_cloud(PointCloud{});
    FAIL() << "expected a usage error";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": an in-memory scan needs an io.read_cloud node whose path is ${scene}"),
              std::string::npos)
        << e.what();
  }
}

TEST(GraphTracking, TheChecksNameFileLineAndNode) {
  const std::string base = R"(passes: 2
nodes:
  - id: acc
    type: testing.accumulate
  - id: other
    type: testing.accumulate
  - id: sink
    type: testing.cloud_sink
  - id: source
    type: testing.synthetic_cloud
edges:
  - source.out -> sink.in
)";
  EXPECT_NE(problems(base + "  - {from: acc.out, to: acc.previous, feedback: true, initial: null, next_scan_if: acc.out}\n")
                .find("inline.yaml:13:"),
            std::string::npos);
  EXPECT_NE(problems(base + "  - {from: acc.out, to: acc.previous, feedback: true, initial: null, next_scan_if: acc.out}\n")
                .find("next_scan_if: 'acc.out' must be a boolean output"),
            std::string::npos);
  EXPECT_NE(problems(base + "  - acc.out -> other.previous\ntracking: {skip: [acc]}\n")
                .find("'tracking' has no effect: no feedback edge carries a value to the next scan"),
            std::string::npos);
  EXPECT_NE(problems(base + "  - {from: acc.out, to: acc.previous, feedback: true, initial: null, next_scan_if: acc.out}\n"
                            "  - {from: source.out, to: sink.in}\n")
                .find("has two sources"),
            std::string::npos);
  const std::string carried = base +
                              "  - {from: acc.out, to: acc.previous, feedback: true, initial: null, "
                              "next_scan_if: source.out}\n";
  EXPECT_NE(problems(carried).find("next_scan_if: 'source.out' must be a boolean output"), std::string::npos);
  EXPECT_NE(problems(base + "  - {from: acc.out, to: acc.previous, next_scan_if: acc.out}\n")
                .find("'next_scan_if' is only for feedback edges"),
            std::string::npos);
  const std::string skip_source = R"(passes: 2
nodes:
  - id: source
    type: testing.synthetic_cloud
  - id: sink
    type: testing.cloud_sink
edges:
  - source.out -> sink.in
tracking:
  passes: 3
  skip: [source, nowhere]
)";
  const std::string message = problems(skip_source);
  EXPECT_NE(message.find("inline.yaml:10:11: 'tracking: passes' is 3, more than the graph's 2"), std::string::npos) << message;
  EXPECT_NE(message.find("node 'sink': tracking: skip leaves required input 'sink.in' without a value ('source' is skipped)"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("inline.yaml:11:18: tracking: skip names no node 'nowhere'"), std::string::npos) << message;
}

TEST(GraphTracking, TheTrackingBlocksOwnShapeAndParametersAreChecked) {
  const std::string carried = R"(passes: 2
params:
  leaf: {default: 0.1}
nodes:
  - id: acc
    type: testing.accumulate
edges:
  - {from: acc.out, to: acc.previous, feedback: true, initial: null}
)";
  EXPECT_NE(problems(carried + "tracking: [acc]\n").find("inline.yaml:9:11: 'tracking' must be a map with 'passes' and 'skip'"),
            std::string::npos)
      << problems(carried + "tracking: [acc]\n");
  EXPECT_NE(problems(carried + "tracking: {skip: acc}\n").find("'tracking: skip' must be a list of node ids"),
            std::string::npos);
  EXPECT_NE(problems(carried + "tracking: {passes: 0}\n").find("'tracking: passes' must be a whole number from 1 to 100"),
            std::string::npos);
  EXPECT_NE(problems(carried + "tracking: {when: now}\n").find("unknown key 'when' in 'tracking'"), std::string::npos);
  const std::string params = problems(carried + "tracking: {params: {leaf: {a: 1}, nowhere: 2}}\n");
  EXPECT_NE(params.find("tracking: params: 'leaf' must be a value or a flat list"), std::string::npos) << params;
  EXPECT_NE(params.find("tracking: params sets 'nowhere', which is not a graph parameter"), std::string::npos) << params;
}
