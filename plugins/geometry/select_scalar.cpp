// geometry.select_scalar: the `preferred` number when it has a value, else
// the `fallback`. A NaN is a value ("measured, and unknown") unless
// `skip_nan` is set: then a NaN preferred gives way to the fallback. The
// default graph takes the floor's height from the plane removal, and from
// the level frame's floor when tracking skipped the planes or when they
// found none (a 45 deg lidar close to a wall sees too little floor for a
// large plane, yet the level frame found it).
//
//   - id: floor
//     type: geometry.select_scalar
//     params: {skip_nan: true}
//   edges:
//     - planes.floor_z_m -> floor.preferred
//     - level.floor_z_m -> floor.fallback      # floor.value
#include <cmath>

#include "select_value.hpp"

namespace ladderflow {
namespace {

const SelectPorts kPorts{"geometry.select_scalar", "The preferred number if given, else the fallback.", PortType::Scalar, "value",
                         "a value"};

class SelectScalar : public Node {
 public:
  static Contract contract() {
    Contract c = select_contract(kPorts);
    c.boolean("skip_nan", false, "a NaN preferred (measured, unknown) gives way to the fallback");
    return c;
  }
  void configure(const Params& p) override { skip_nan_ = p.boolean("skip_nan"); }
  void process(ProcessContext& context) override {
    if (skip_nan_ && context.has_input("preferred") && context.has_input("fallback") &&
        std::isnan(context.input<double>("preferred"))) {
      context.set_output("value", context.input_value("fallback"));
      context.output("used_preferred", false);
      return;
    }
    select_process(kPorts, context);
  }

 private:
  bool skip_nan_ = false;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(SelectScalar)
}  // namespace ladderflow
