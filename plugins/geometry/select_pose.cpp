// geometry.select_pose: the `preferred` pose when it has a value, else the
// `fallback`. With a feedback edge into `preferred` (first-pass value
// null), pass 1 starts from a fresh estimate and every later pass from the
// previous pass's result. The fallback is optional so that the node that
// makes it may be skipped when tracking (a prior from the last scan comes
// in as `preferred`); with neither, the node fails.
//
//   - id: start
//     type: geometry.select_pose
//   edges:
//     - hypotheses.pose -> start.fallback
//     - {from: refine.pose, to: start.preferred, feedback: true, initial: null}
#include "select_value.hpp"

namespace ladderflow {
namespace {

const SelectPorts kPorts{"geometry.select_pose", "The preferred pose if given, else the fallback.", PortType::Pose, "pose",
                         "a pose"};

class SelectPose : public Node {
 public:
  static Contract contract() { return select_contract(kPorts); }
  void process(ProcessContext& context) override { select_process(kPorts, context); }
};

}  // namespace
LADDERFLOW_REGISTER_NODE(SelectPose)
}  // namespace ladderflow
