// filters.crop_box: the pass-through filter of the paper (section 2.2.1),
// in an oriented box. The box comes from the parameters, or from the
// optional `box` input when one is connected (step 2 of the ladder graphs,
// where geometry.box_from_pose places it from the rough pose).
//
//   - id: crop
//     type: filters.crop_box
//     params: {center_m: [1.25, 0, 0], size_m: [2.5, 5, 5]}
#include "../common/rotation.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class CropBox : public Node {
 public:
  static Contract contract() {
    Contract c("filters.crop_box", "Keeps the points inside an oriented box (the paper's pass-through filter).");
    c.input("in", PortType::Cloud, "the cloud to crop");
    c.optional_input("box", PortType::Box, "a box that replaces the one in the parameters");
    c.output("out", PortType::Cloud, "the points inside the box");
    c.output("indices", PortType::Indices, "their indices in the input");
    // Paper 2.2.1: 5 m by 5 m by 2.5 m, 2.5 m along the optical axis (x).
    c.reals("center_m", {1.25, 0.0, 0.0}, "box centre in the cloud's frame").size(3).with_unit("m");
    c.reals("size_m", {2.5, 5.0, 5.0}, "full edge lengths along the box axes").size(3).range(0.0, 1000.0).with_unit("m");
    c.reals("rpy_deg", {0.0, 0.0, 0.0}, "box orientation: roll, pitch, yaw").size(3).range(-360, 360).with_unit("deg");
    return c;
  }

  void configure(const Params& params) override {
    const auto& center = params.reals("center_m");
    const auto& size = params.reals("size_m");
    box_.center = Eigen::Vector3d(center[0], center[1], center[2]);
    box_.size = Eigen::Vector3d(size[0], size[1], size[2]);
    box_.rotation = rotation_from_rpy_deg(params.reals("rpy_deg"));
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    const OrientedBox& box = context.has_input("box") ? context.input<OrientedBox>("box") : box_;
    const Eigen::Matrix3f to_box = box.rotation.transpose().cast<float>();
    const Eigen::Vector3f center = box.center.cast<float>();
    const Eigen::Vector3f half = (0.5 * box.size).cast<float>();
    PointCloud out;
    Indices kept;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const Eigen::Vector3f local = to_box * (cloud.points[i] - center);
      if ((local.array().abs() <= half.array()).all()) kept.values.push_back(static_cast<int>(i));
    }
    out.points.reserve(kept.values.size());
    for (int i : kept.values) out.points.push_back(cloud.points[i]);
    if (cloud.has_normals())
      for (int i : kept.values) out.normals.push_back(cloud.normals[i]);
    context.output("out", std::move(out));
    context.output("indices", std::move(kept));
  }

 private:
  OrientedBox box_;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(CropBox)
}  // namespace ladderflow
