// The graph loader and validator on arbitrary text: parse_graph_text,
// validate_graph against the testing plugin's node types, and the nodes'
// configure (what `ladderflow validate` and `run` do before running).
#include <cstdint>
#include <string>

#include "fuzz_input.hpp"
#include "ladderflow/executor.hpp"
#include "ladderflow/graph.hpp"
#include "ladderflow/plugin_registry.hpp"
#include "ladderflow/validated_graph.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // One registry for the whole run: libraries stay open, as in one CLI run.
  static ladderflow::PluginRegistry registry({LADDERFLOW_FUZZ_PLUGIN_DIR});
  const std::string file = "fuzz.yaml";
  try {
    const auto graph = ladderflow::parse_graph_text(std::string(reinterpret_cast<const char*>(data), size), file);
    const auto validated = ladderflow::validate_graph(graph, registry);
    ladderflow::Executor configured(validated);
  } catch (const ladderflow::GraphError& error) {
    ladderflow::fuzz::require_named(error, file);
  }
  return 0;
}
