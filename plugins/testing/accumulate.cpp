// testing.accumulate: out = previous + step, or start when `previous` has no
// value. With a feedback edge from its own output, pass k gives
// start + (k - 1) step: the smallest graph that shows what a feedback edge
// carries from one pass to the next. `reached` (out >= threshold) is a
// condition for a graph's `until`.
//
//   nodes: [{id: acc, type: testing.accumulate, params: {step: 1}}]
//   edges: [{from: acc.out, to: acc.previous, feedback: true, initial: null}]
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class Accumulate : public Node {
 public:
  static Contract contract() {
    Contract c("testing.accumulate", "out = previous + step (start when previous has no value).");
    c.runs_every_pass();
    c.optional_input("previous", PortType::Scalar, "the value to add to");
    c.output("out", PortType::Scalar, "the sum");
    c.output("pass", PortType::Integer, "the pass this value was made in");
    c.output("reached", PortType::Boolean, "out >= threshold");
    c.real("start", 0.0, "value when `previous` has none");
    c.real("step", 1.0, "what each pass adds");
    c.real("threshold", 1e300, "the value `reached` compares with");
    return c;
  }

  void configure(const Params& params) override {
    start_ = params.real("start");
    step_ = params.real("step");
    threshold_ = params.real("threshold");
  }

  void process(ProcessContext& context) override {
    const double out = context.has_input("previous") ? context.input<double>("previous") + step_ : start_;
    context.output("out", out);
    context.output("pass", static_cast<std::int64_t>(context.pass()));
    context.output("reached", out >= threshold_);
  }

 private:
  double start_ = 0, step_ = 1, threshold_ = 1e300;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(Accumulate)
}  // namespace ladderflow
