// What a plugin source file includes. One line registers a node type:
//
//   class VoxelGrid : public ladderflow::Node {
//    public:
//     static ladderflow::Contract contract();
//     void configure(const ladderflow::Params&) override;
//     void process(ladderflow::ProcessContext&) override;
//   };
//   LADDERFLOW_REGISTER_NODE(VoxelGrid)
//
// Each plugin library gets its own registry (plugin_entry.cpp, added by the
// CMake function ladderflow_add_plugin) and exports it, with the ABI version
// it was built against, through Boost.DLL aliases.
#pragma once

#include <vector>

#include "ladderflow/contract.hpp"
#include "ladderflow/export.hpp"
#include "ladderflow/node.hpp"

// Bumped whenever a type on the plugin boundary changes layout or meaning.
// A library built against another version is refused before any of its code
// runs. (Tests override it to build a deliberately incompatible plugin.)
#ifndef LADDERFLOW_ABI_VERSION
#define LADDERFLOW_ABI_VERSION 2
#endif

namespace ladderflow {

// Plain function pointers: nothing the plugin allocates crosses the
// boundary except the Contract, which the core copies at once.
struct NodeFactory {
  Contract (*contract)();
  Node* (*create)();
};

namespace detail {

// Hidden: each plugin library binds to its own registry.
LADDERFLOW_LOCAL std::vector<NodeFactory>& plugin_registry();

struct LADDERFLOW_LOCAL NodeRegistrar {
  explicit NodeRegistrar(NodeFactory factory) { plugin_registry().push_back(factory); }
};

}  // namespace detail
}  // namespace ladderflow

#define LADDERFLOW_REGISTER_NODE(NodeClass)                                                              \
  namespace {                                                                                           \
  const ::ladderflow::detail::NodeRegistrar ladderflow_registrar_##NodeClass{::ladderflow::NodeFactory{ \
      &NodeClass::contract, []() -> ::ladderflow::Node* { return new NodeClass(); }}};                  \
  }
