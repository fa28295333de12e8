// geometry.compose_poses: pose = a * b (b first, then a), e.g.
// T_sensor_model = T_sensor_presented * T_presented_model.
//
//   - id: to_model_frame
//     type: geometry.compose_poses
//   edges: [icp.pose -> to_model_frame.a, present.transform -> to_model_frame.b]
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class ComposePoses : public Node {
 public:
  static Contract contract() {
    Contract c("geometry.compose_poses", "pose = a * b: the transform b, then a.");
    c.input("a", PortType::Pose, "applied second (the left factor)");
    c.input("b", PortType::Pose, "applied first (the right factor)");
    c.output("pose", PortType::Pose, "a * b");
    c.boolean("invert_b", false, "use the inverse of b");
    return c;
  }

  void configure(const Params& p) override { invert_b_ = p.boolean("invert_b"); }

  void process(ProcessContext& context) override {
    const Eigen::Matrix4d& a = context.input<Pose>("a").matrix;
    Eigen::Matrix4d b = context.input<Pose>("b").matrix;
    if (invert_b_) b = Eigen::Isometry3d(b).inverse().matrix();
    context.output("pose", Pose{a * b});
  }

 private:
  bool invert_b_ = false;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(ComposePoses)
}  // namespace ladderflow
