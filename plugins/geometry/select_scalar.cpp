// geometry.select_scalar: the `preferred` number when it has a value, else
// the `fallback` (a NaN is a value: "measured, and unknown"). The default
// graph takes the floor's height from the plane removal when it ran, and
// from the level frame's floor when tracking skipped it.
//
//   - id: floor
//     type: geometry.select_scalar
//   edges:
//     - planes.floor_z_m -> floor.preferred
//     - level.floor_z_m -> floor.fallback      # floor.value
#include "select_value.hpp"

namespace ladderflow {
namespace {

const SelectPorts kPorts{"geometry.select_scalar", "The preferred number if given, else the fallback.", PortType::Scalar, "value",
                         "a value"};

class SelectScalar : public Node {
 public:
  static Contract contract() { return select_contract(kPorts); }
  void process(ProcessContext& context) override { select_process(kPorts, context); }
};

}  // namespace
LADDERFLOW_REGISTER_NODE(SelectScalar)
}  // namespace ladderflow
