// Compiled into every plugin library by ladderflow_add_plugin(): the
// library's own node registry and the two symbols the core looks up.
// The core reads `ladderflow_abi_version` first and calls nothing else in a
// library whose version differs from its own.
#include <boost/dll/alias.hpp>

#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace detail {

std::vector<NodeFactory>& plugin_registry() {
  static std::vector<NodeFactory> factories;
  return factories;
}

namespace {
const int abi_version = LADDERFLOW_ABI_VERSION;
const std::vector<NodeFactory>* node_factories() { return &plugin_registry(); }
}  // namespace

}  // namespace detail
}  // namespace ladderflow

BOOST_DLL_ALIAS(ladderflow::detail::abi_version, ladderflow_abi_version)
BOOST_DLL_ALIAS(ladderflow::detail::node_factories, ladderflow_node_factories)
