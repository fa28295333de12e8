// A plugin built with a deliberately different LADDERFLOW_ABI_VERSION (see
// tests/CMakeLists.txt): the registry must refuse it before calling into it.
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class OldNode : public Node {
 public:
  static Contract contract() {
    Contract c("abi.old_node", "Built against another framework ABI.");
    c.output("out", PortType::Scalar, "never produced");
    return c;
  }
  void process(ProcessContext& context) override { context.output("out", 1.0); }
};

}  // namespace
LADDERFLOW_REGISTER_NODE(OldNode)
}  // namespace ladderflow
