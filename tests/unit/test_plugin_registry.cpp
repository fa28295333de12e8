#include <gtest/gtest.h>

#include "../support/test_support.hpp"

using namespace ladderflow;

TEST(PluginRegistry, FindsTypesAndLoadsOnlyTheirFamily) {
  PluginRegistry registry(PluginRegistry::default_search_dirs());
  const NodeType* type = registry.find("filters.voxel_grid");
  ASSERT_NE(type, nullptr);
  EXPECT_EQ(type->contract.type_name, "filters.voxel_grid");
  ASSERT_EQ(registry.opened_libraries().size(), 1u);
  EXPECT_NE(registry.opened_libraries()[0].find("libladderflow_filters.so"), std::string::npos);
  EXPECT_EQ(registry.find("filters.no_such_filter"), nullptr);
  EXPECT_EQ(registry.find("nofamily"), nullptr);
}

TEST(PluginRegistry, NodeKeepsItsLibraryLoaded) {
  std::shared_ptr<Node> node;
  {
    PluginRegistry registry(PluginRegistry::default_search_dirs());
    node = registry.find("testing.accumulate")->instantiate();
  }
  // The registry is gone; the node's code must still be there.
  Contract contract("testing.accumulate", "");
  contract.optional_input("previous", PortType::Scalar, "");
  contract.output("out", PortType::Scalar, "");
  contract.output("pass", PortType::Integer, "");
  contract.output("reached", PortType::Boolean, "");
  Params params;
  params.set("start", 4.0);
  params.set("step", 1.0);
  params.set("threshold", 10.0);
  node->configure(params);
  ProcessContext context(contract, 1, {});
  node->process(context);
  EXPECT_DOUBLE_EQ(context.outputs().at("out").get<double>(), 4.0);
}

TEST(PluginRegistry, RefusesALibraryBuiltForAnotherAbi) {
  PluginRegistry registry({LADDERFLOW_ABI_PLUGIN_DIR});
  try {
    registry.find("abi.old_node");
    FAIL() << "expected a UsageError";
  } catch (const UsageError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("libladderflow_abi_mismatch.so: plugin library was built for ladderflow ABI version 999, "
                           "but this ladderflow has ABI version " +
                           std::to_string(framework_abi_version())),
              std::string::npos)
        << message;
  }
}

TEST(PluginRegistry, RefusedLibraryIsAGraphErrorAtTheNode) {
  const std::string dir = test::temporary_dir("abi_graph");
  {
    std::ofstream(dir + "/g.yaml") << "nodes:\n  - id: old\n    type: abi.old_node\n";
  }
  const auto result = test::run_cli("validate " + dir + "/g.yaml --plugin-path " LADDERFLOW_ABI_PLUGIN_DIR);
  EXPECT_EQ(result.status, 2);
  EXPECT_NE(result.output.find(dir + "/g.yaml:3:11: node 'old': "), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("ABI version 999"), std::string::npos) << result.output;
}
