#include <gtest/gtest.h>

#include "../support/test_support.hpp"

using namespace ladderflow;
using ladderflow::test::graph_from_yaml;

namespace {
std::vector<Diagnostic> diagnostics_of(const std::string& yaml, const std::map<std::string, std::string>& params = {}) {
  try {
    graph_from_yaml(yaml, params);
  } catch (const GraphError& e) {
    return e.diagnostics();
  }
  return {};
}
}  // namespace

TEST(Validator, FillsDefaultsAndResolvesReferences) {
  const auto graph = graph_from_yaml(R"(params:
  leaf: 0.05
nodes:
  - id: source
    type: testing.synthetic_cloud
  - id: down
    type: filters.voxel_grid
    params: {leaf_m: "${leaf}"}
edges:
  - source.out -> down.in
)",
                                     {{"leaf", "0.2"}});
  ASSERT_EQ(graph.nodes.size(), 2u);
  EXPECT_DOUBLE_EQ(graph.nodes[1].params.real("leaf_m"), 0.2);
  EXPECT_EQ(graph.nodes[0].params.integer("count"), 1000);  // contract default
  EXPECT_EQ(graph.params.at("leaf"), "0.2");
  EXPECT_EQ(graph.order, (std::vector<std::size_t>{0, 1}));
}

TEST(Validator, ReferencesInsideStringsAndLists) {
  const auto graph = graph_from_yaml(R"(params: {dir: /data, x: 2}
nodes:
  - id: read
    type: io.read_cloud
    params: {path: "${dir}/scan.pcd"}
  - id: crop
    type: filters.crop_box
    params: {center_m: ["${x}", 0, 1]}
edges: [read.out -> crop.in]
)");
  EXPECT_EQ(graph.nodes[0].params.string("path"), "/data/scan.pcd");
  EXPECT_EQ(graph.nodes[1].params.reals("center_m"), (std::vector<double>{2, 0, 1}));
}

TEST(Validator, UnknownOverrideIsReported) {
  const auto d = diagnostics_of("params: {scene: a.pcd}\nnodes: []\n", {{"scen", "b.pcd"}});
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].message, "--param scen: the graph has no parameter 'scen' (did you mean 'scene'?)");
}

TEST(Validator, ParameterWithoutDefaultMustBeGiven) {
  const std::string yaml = "params: {scene: }\nnodes:\n  - id: r\n    type: io.read_cloud\n    params: {path: '${scene}'}\n";
  const auto d = diagnostics_of(yaml);
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].text(), "inline.yaml:5:20: node 'r': graph parameter 'scene' has no default; give it with --param scene=VALUE");
  EXPECT_NO_THROW(graph_from_yaml(yaml, {{"scene", "x.pcd"}}));
}

TEST(Validator, ListOfWrongLength) {
  const auto d = diagnostics_of("nodes:\n  - id: b\n    type: geometry.box_from_pose\n    params: {size_m: [1, 2]}\n");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].text(), "inline.yaml:4:22: node 'b': parameter 'size_m' expects list of reals of 3 numbers, got 2");
}

TEST(Validator, FeedbackIntoRequiredInputNeedsAValue) {
  const auto d = diagnostics_of(R"(nodes:
  - id: source
    type: testing.synthetic_cloud
  - id: sink
    type: testing.cloud_sink
edges:
  - {from: sink.cloud, to: sink.in, feedback: true, initial: null}
)");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].text(), "inline.yaml:7:5: node 'sink': feedback edge into required input 'in' needs a first-pass value ('initial:' is null)");
}

TEST(Validator, FirstPassValueMustFitThePortType) {
  const auto d = diagnostics_of(R"(nodes:
  - id: acc
    type: testing.accumulate
edges:
  - {from: acc.out, to: acc.previous, feedback: true, initial: [1, 2]}
)");
  ASSERT_EQ(d.size(), 1u);
  EXPECT_NE(d[0].text().find("inline.yaml:5:64: node 'acc': first-pass value does not fit port type 'scalar'"),
            std::string::npos)
      << d[0].text();
}

TEST(Validator, ConfigureRejectionNamesTheNode) {
  const auto graph = graph_from_yaml("nodes:\n  - id: src\n    type: testing.synthetic_cloud\n    params: {shape: cube}\n");
  try {
    Executor executor(graph);
    FAIL() << "expected a GraphError";
  } catch (const GraphError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].text(), "inline.yaml:2:5: node 'src': shape must be plane, box or sphere, not 'cube'");
  }
}

TEST(Validator, NearestNamesPrefersSmallEdits) {
  const std::vector<std::string> known{"filters.voxel_grid", "filters.crop_box", "io.read_cloud"};
  EXPECT_EQ(nearest_names("filters.voxelgrid", known), (std::vector<std::string>{"filters.voxel_grid"}));
  EXPECT_EQ(nearest_names("voxel_grid", known), (std::vector<std::string>{"filters.voxel_grid"}));
  EXPECT_TRUE(nearest_names("registration.icp", known).empty());
}

TEST(Validator, GraphDirIsTheGraphFilesFolder) {
  const auto graph = validate_graph(parse_graph_text("params: {scan: '${graph_dir}/s.pcd'}\nnodes:\n  - {id: r, type: io.read_cloud, params: {path: '${scan}'}}\n",
                                                     "/srv/graphs/g.yaml"),
                                    ladderflow::test::registry());
  EXPECT_EQ(graph.nodes[0].params.string("path"), "/srv/graphs/s.pcd");
}

// What a contract's ranges cannot say, each plugin's configure() rejects.
TEST(Validator, ConfigureRejectionsOfThePlugins) {
  struct Case {
    std::string type;
    std::vector<std::pair<std::string, ParamValue>> params;
    std::string message;
  };
  const std::vector<Case> cases{
      {"io.write_cloud", {{"path", std::string("x.pcd")}, {"format", std::string("zip")}},
       "format must be binary, binary_compressed or ascii, not 'zip'"},
      {"filters.remove_outliers", {{"method", std::string("median")}}, "method must be statistical, radius or radius_pcl, not 'median'"},
      {"io.read_model", {{"path", std::string("m.stl")}, {"symmetry", std::string("mirror")}},
       "symmetry must be half_turn_z or none, not 'mirror'"},
      {"registration.icp_cloud", {{"distances_m", std::vector<double>{}}}, "distances_m needs at least one distance"},
      {"filters.remove_planes", {{"ransac", std::string("prosac")}}, "ransac must be pcl or own, not 'prosac'"},
      {"geometry.box_from_pose", {{"follow_yaw", true}, {"follow_pose", true}}, "follow_yaw and follow_pose exclude each other"},
  };
  for (const auto& c : cases) {
    const NodeType* type = ladderflow::test::registry().find(c.type);
    ASSERT_NE(type, nullptr) << c.type;
    Params params;
    for (const auto& spec : type->contract.params)
      if (spec.default_value) params.set(spec.name, *spec.default_value);
    for (const auto& [name, value] : c.params) params.set(name, value);
    try {
      type->instantiate()->configure(params);
      ADD_FAILURE() << c.type << " accepted";
    } catch (const std::exception& e) {
      EXPECT_EQ(std::string(e.what()), c.message) << c.type;
    }
  }
}
