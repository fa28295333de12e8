#include <gtest/gtest.h>

#include "ladderflow/graph.hpp"

using namespace ladderflow;

TEST(GraphParser, ReadsNodesEdgesParamsAndPositions) {
  const auto graph = parse_graph_text(R"(graph: demo
passes: 2
params:
  scene: scan.pcd
  seed: {default: 7, doc: random seed}
nodes:
  - id: a
    type: testing.accumulate
    params: {step: 2}
edges:
  - a.out -> b.previous
  - {from: a.out, to: a.previous, feedback: true, initial: 1.5}
outputs:
  value: a.out
)",
                                      "demo.yaml");
  EXPECT_EQ(graph.name, "demo");
  EXPECT_EQ(graph.passes, 2);
  ASSERT_EQ(graph.params.size(), 2u);
  EXPECT_EQ(graph.params[1].name, "seed");
  EXPECT_EQ(graph.params[1].default_value->scalar, "7");
  EXPECT_EQ(graph.params[1].doc, "random seed");
  ASSERT_EQ(graph.nodes.size(), 1u);
  EXPECT_EQ(graph.nodes[0].type, "testing.accumulate");
  EXPECT_EQ(graph.nodes[0].where.line, 7);
  EXPECT_EQ(graph.nodes[0].where.column, 5);
  EXPECT_EQ(graph.nodes[0].type_where.line, 8);
  EXPECT_EQ(graph.nodes[0].type_where.column, 11);
  ASSERT_EQ(graph.edges.size(), 2u);
  EXPECT_EQ(graph.edges[0].from.node, "a");
  EXPECT_EQ(graph.edges[0].to.port, "previous");
  EXPECT_FALSE(graph.edges[0].feedback);
  EXPECT_TRUE(graph.edges[1].feedback);
  EXPECT_EQ(graph.edges[1].initial->scalar, "1.5");
  ASSERT_EQ(graph.outputs.size(), 1u);
  EXPECT_EQ(graph.outputs[0].source.text(), "a.out");
}

TEST(GraphParser, RejectsPassesThatAreNotAPositiveWholeNumber) {
  try {
    parse_graph_text("passes: two\nnodes: []\n", "p.yaml");
    FAIL() << "expected a GraphError";
  } catch (const GraphError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].where.line, 1);
    EXPECT_EQ(e.diagnostics()[0].where.column, 9);
    EXPECT_NE(e.diagnostics()[0].message.find("'passes' must be a whole number"), std::string::npos);
  }
}

TEST(GraphParser, RejectsAnEdgeWithoutArrowOrPort) {
  try {
    parse_graph_text("nodes: []\nedges:\n  - a.out b.in\n  - a -> b.in\n", "e.yaml");
    FAIL() << "expected a GraphError";
  } catch (const GraphError& e) {
    ASSERT_EQ(e.diagnostics().size(), 2u);
    EXPECT_NE(e.diagnostics()[0].text().find("e.yaml:3:5: an edge is 'node.port -> node.port'"), std::string::npos);
    EXPECT_NE(e.diagnostics()[1].text().find("e.yaml:4:5: edge source 'a' must be written node.port"), std::string::npos);
  }
}

TEST(GraphParser, UnreadableFileIsAUsageErrorNamingIt) {
  try {
    parse_graph_file("/nonexistent/graph.yaml");
    FAIL() << "expected a UsageError";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/graph.yaml: cannot read graph file");
    EXPECT_EQ(e.exit_status(), 2);
  }
}
