// testing.fail: throws in a chosen pass, to test how a node's failure is
// reported (node, pass, message; exit status 1).
//
//   - id: broken
//     type: testing.fail
//     params: {message: "sensor unplugged", in_pass: 2}
#include <stdexcept>

#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class Fail : public Node {
 public:
  static Contract contract() {
    Contract c("testing.fail", "Passes its input through, but throws in pass `in_pass`.");
    c.runs_every_pass();
    c.optional_input("in", PortType::Cloud, "anything");
    c.output("out", PortType::Cloud, "the input, until it fails");
    c.string("message", std::string("deliberate failure"), "the exception's message");
    c.integer("in_pass", 1, "the pass in which to throw").at_least(1);
    return c;
  }

  void configure(const Params& params) override {
    message_ = params.string("message");
    in_pass_ = params.integer("in_pass");
  }

  void process(ProcessContext& context) override {
    if (context.pass() == in_pass_) throw std::runtime_error(message_);
    context.set_output("out", context.has_input("in") ? context.input_value("in") : Value::of(PointCloud{}));
  }

 private:
  std::string message_;
  std::int64_t in_pass_ = 1;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(Fail)
}  // namespace ladderflow
