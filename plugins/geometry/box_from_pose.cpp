// geometry.box_from_pose: the step-2 pass-through box of the paper
// (section 2.3): 0.9 m along the optical axis, 0.9 m horizontal, 5 m
// vertical, placed at the rough pose. Without a pose (pass 1 of a two-pass
// graph, where the feedback edge has no first-pass value) it gives the
// step-1 box instead, so one crop node serves both passes.
//
//   - id: roi
//     type: geometry.box_from_pose
//     params: {size_m: [0.9, 0.9, 5.0]}
//   edges:
//     - {from: icp.pose, to: roi.pose, feedback: true, initial: null}
#include <algorithm>

#include "../common/rotation.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class BoxFromPose : public Node {
 public:
  static Contract contract() {
    Contract c("geometry.box_from_pose",
               "A box placed at a pose (step 2), or a fixed box when no pose is given (step 1).");
    c.optional_input("pose", PortType::Pose, "T_sensor_model of the rough estimate");
    c.optional_input("model", PortType::Cloud,
                     "the model's points: when given, the box reaches along the model's z from its lowest to its highest "
                     "point, `model_margin_m` beyond each (a tall fixed ladder is not cut off at size_m)");
    c.output("box", PortType::Box, "the box, in the sensor frame");
    c.reals("size_m", {0.9, 0.9, 5.0}, "edge lengths: along the optical axis, horizontal, vertical")
        .size(3).range(0.0, 1000.0).with_unit("m");
    c.reals("center_in_model_m", {0.0, 0.0, 2.5},
            "the model-frame point the box is centred on (2.5 m up: a 5 m box from the floor)")
        .size(3).with_unit("m");
    c.boolean("follow_yaw", false,
              "turn the box with the pose's yaw; false keeps it square to the sensor as in the paper");
    c.boolean("follow_pose", false,
              "turn the box with the whole pose, lean included (box axes: the model's x, y, z): a leaning ladder then "
              "fits a box as thin as the ladder is deep, and less of the wall behind it comes along");
    c.real("model_margin_m", 0.5, "with `model`: how far the box reaches beyond the model's ends (room for the checks "
           "of the pose a rung pitch up or down)").range(0, 100).with_unit("m");
    c.reals("fallback_center_m", {1.25, 0.0, 0.0}, "box centre when no pose is given (step 1)").size(3).with_unit("m");
    c.reals("fallback_size_m", {2.5, 5.0, 5.0}, "box size when no pose is given (step 1)")
        .size(3).range(0.0, 1000.0).with_unit("m");
    return c;
  }

  void configure(const Params& params) override {
    auto vec = [&](const char* name) {
      const auto& v = params.reals(name);
      return Eigen::Vector3d(v[0], v[1], v[2]);
    };
    size_ = vec("size_m");
    center_in_model_ = vec("center_in_model_m");
    follow_yaw_ = params.boolean("follow_yaw");
    follow_pose_ = params.boolean("follow_pose");
    if (follow_yaw_ && follow_pose_) throw std::invalid_argument("follow_yaw and follow_pose exclude each other");
    model_margin_ = params.real("model_margin_m");
    fallback_.center = vec("fallback_center_m");
    fallback_.size = vec("fallback_size_m");
  }

  void process(ProcessContext& context) override {
    if (!context.has_input("pose")) {
      context.output("box", fallback_);
      return;
    }
    const Eigen::Matrix4d& T = context.input<Pose>("pose").matrix;
    OrientedBox box;
    Eigen::Vector3d center = center_in_model_;
    box.size = size_;
    if (context.has_input("model") && context.input<PointCloud>("model").size() > 0) {
      double lo = 1e300, hi = -1e300;
      for (const auto& p : context.input<PointCloud>("model").points) lo = std::min(lo, double(p.z())), hi = std::max(hi, double(p.z()));
      center.z() = 0.5 * (lo + hi);
      box.size.z() = hi - lo + 2 * model_margin_;
    }
    box.center = T.topLeftCorner<3, 3>() * center + T.topRightCorner<3, 1>();
    if (follow_pose_) {
      box.rotation = T.topLeftCorner<3, 3>();
    } else if (follow_yaw_) {
      const Eigen::Vector3d x_axis = T.topLeftCorner<3, 3>().col(0);
      const double yaw = std::atan2(x_axis.y(), x_axis.x());
      box.rotation = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    }
    context.output("box", box);
  }

 private:
  Eigen::Vector3d size_, center_in_model_;
  bool follow_yaw_ = false, follow_pose_ = false;
  double model_margin_ = 0.5;
  OrientedBox fallback_;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(BoxFromPose)
}  // namespace ladderflow
