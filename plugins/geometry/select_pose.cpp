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
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class SelectPose : public Node {
 public:
  static Contract contract() {
    Contract c("geometry.select_pose", "The preferred pose if given, else the fallback.");
    c.optional_input("preferred", PortType::Pose, "used when it has a value");
    c.optional_input("fallback", PortType::Pose, "used otherwise");
    c.output("pose", PortType::Pose, "the pose chosen");
    c.output("used_preferred", PortType::Boolean, "whether it was the preferred one");
    return c;
  }

  void process(ProcessContext& context) override {
    const bool preferred = context.has_input("preferred");
    if (!preferred && !context.has_input("fallback")) throw std::runtime_error("neither 'preferred' nor 'fallback' has a pose");
    context.set_output("pose", context.input_value(preferred ? "preferred" : "fallback"));
    context.output("used_preferred", preferred);
  }
};

}  // namespace
LADDERFLOW_REGISTER_NODE(SelectPose)
}  // namespace ladderflow
