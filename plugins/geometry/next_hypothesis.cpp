// geometry.next_hypothesis: what the next pass starts from, and whether it
// is needed. It runs after verification: a confirmed pose is kept and ends
// the passes (`done`, a graph's `until`); before `runner_up_after_pass` the
// pose goes on to be refined again; after it, an unconfirmed pose gives way
// to the global search's runner-up, once, and with none left there is
// nothing more to try. So a scan whose best hypothesis is wrong (a post, a
// door frame beside the ladder) is not given up while a second one stands,
// and one whose best is confirmed costs no more than before. When the
// runner-up is not confirmed either, the last pass's result, the
// runner-up's, is the graph's: `found` false, its reason the runner-up's.
// The graph's `passes` must exceed `runner_up_after_pass` for the
// runner-up to be tried.
//
//   - id: next
//     type: geometry.next_hypothesis
//   edges:
//     - verify.found -> next.confirmed
//     - verify.pose -> next.pose
//     - hypotheses.runner_up -> next.runner_up
//     - hypotheses.has_runner_up -> next.has_runner_up
//     - {from: next.next, to: start.preferred, feedback: true, initial: null}
//   until: next.done
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class NextHypothesis : public Node {
 public:
  static Contract contract() {
    Contract c("geometry.next_hypothesis",
               "The pose the next pass starts from: this pass's, or the runner-up once this one is not confirmed.");
    c.runs_every_pass();  // what it gives depends on the pass
    c.input("confirmed", PortType::Boolean, "whether this pass's pose is confirmed (verification's found)");
    c.input("pose", PortType::Pose, "this pass's pose");
    c.optional_input("runner_up", PortType::Pose, "the hypothesis to try next (registration.ladder_axis)");
    c.optional_input("has_runner_up", PortType::Boolean, "whether there is one (none: no runner-up)");
    c.output("next", PortType::Pose, "the pose the next pass starts from");
    c.output("done", PortType::Boolean, "no further pass is needed: the pose is confirmed, or nothing is left to try");
    c.output("tried_runner_up", PortType::Boolean, "whether `next` is the runner-up");
    c.integer("runner_up_after_pass", 2, "the pass after which an unconfirmed pose gives way to the runner-up").range(1, 100);
    return c;
  }

  void configure(const Params& params) override { switch_pass_ = static_cast<int>(params.integer("runner_up_after_pass")); }

  void process(ProcessContext& context) override {
    const bool confirmed = context.input<bool>("confirmed");
    const bool runner_up = context.has_input("runner_up") && context.has_input("has_runner_up") &&
                           context.input<bool>("has_runner_up");
    const int pass = context.pass();
    const bool take_runner_up = !confirmed && pass == switch_pass_ && runner_up;
    context.set_output("next", context.input_value(take_runner_up ? "runner_up" : "pose"));
    // Not before the switch: a pass before it (the rough one) is refined whatever it says.
    context.output("done", pass >= switch_pass_ && (confirmed || !take_runner_up));
    context.output("tried_runner_up", take_runner_up);
    if (take_runner_up) context.note("not confirmed: the next pass tries the runner-up");
  }

 private:
  int switch_pass_ = 2;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(NextHypothesis)
}  // namespace ladderflow
