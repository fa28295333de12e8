// geometry.transform_cloud: moves a cloud (and its normals) by a fixed
// rigid transform and outputs that transform, so a later
// geometry.compose_poses can undo it. The paper's graph uses it to lay the
// ladder model as the paper's CAD file lay in the sensor frame: facing the
// sensor, because its key-points K = G + c S add the frame-bound offset
// c S, which only lines up when model and scene frames agree in rotation.
//
//   - id: present
//     type: geometry.transform_cloud
//     params: {rpy_deg: [0, 0, 90]}
#include "../common/rotation.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class TransformCloud : public Node {
 public:
  static Contract contract() {
    Contract c("geometry.transform_cloud", "Applies a fixed rigid transform to a cloud and its normals.");
    c.input("in", PortType::Cloud, "the cloud");
    c.output("out", PortType::Cloud, "the moved cloud (with normals if it had them)");
    c.output("transform", PortType::Pose, "the transform applied: T_out_in");
    c.reals("rpy_deg", {0, 0, 0}, "rotation: roll, pitch, yaw").size(3).range(-360, 360).with_unit("deg");
    c.reals("translation_m", {0, 0, 0}, "translation, applied after the rotation").size(3).with_unit("m");
    return c;
  }

  void configure(const Params& p) override {
    transform_.matrix.topLeftCorner<3, 3>() = rotation_from_rpy_deg(p.reals("rpy_deg"));
    const auto& t = p.reals("translation_m");
    transform_.matrix.topRightCorner<3, 1>() = Eigen::Vector3d(t[0], t[1], t[2]);
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    const Eigen::Matrix3f R = transform_.matrix.topLeftCorner<3, 3>().cast<float>();
    const Eigen::Vector3f t = transform_.matrix.topRightCorner<3, 1>().cast<float>();
    PointCloud out;
    out.points.reserve(cloud.size());
    for (const auto& p : cloud.points) out.points.push_back(R * p + t);
    if (cloud.has_normals())
      for (const auto& n : cloud.normals) out.normals.push_back(R * n);
    context.output("out", std::move(out));
    context.output("transform", transform_);
  }

 private:
  Pose transform_;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(TransformCloud)
}  // namespace ladderflow
