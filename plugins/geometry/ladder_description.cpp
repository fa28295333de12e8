// geometry.ladder_description: what a climbing planner needs, in the
// sensor frame: the foot point on the floor, the climbing face's normal,
// the lean from vertical, the width between the rails, and every rung's
// centre and the pitch between them. Rungs and rails are found in the
// model's own points (rungs: the heights where points lie between the
// rails; rails: the two sides of the model), so a model the user brings
// with another pitch or width is described as it is. The JSON text goes
// into the result file as an object.
//
//   - id: describe
//     type: geometry.ladder_description
//   outputs: {ladder: describe.json}
#include <cmath>
#include <cstdio>
#include <map>

#include "../common/ladder_dimensions.hpp"
#include "../common/json_text.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

std::string vec(const Eigen::Vector3d& v) { return json_vector(v, 4); }

class LadderDescription : public Node {
 public:
  static Contract contract() {
    Contract c("geometry.ladder_description", "Foot, face normal, lean, width, rungs and pitch of a posed ladder model.");
    c.input("model", PortType::Model, "the ladder model (model frame of the conventions)");
    c.input("pose", PortType::Pose, "T_sensor_model");
    c.optional_input("level_from_sensor", PortType::Pose,
                     "T_level_sensor (geometry.gravity_frame): the lean is then from gravity, not from the sensor's z");
    c.output("json", PortType::String, "the description, a JSON object");
    c.output("lean_deg", PortType::Scalar, "angle of the rails from vertical");
    c.real("bin_m", 0.01, "height bins for finding rungs").range(1e-4, 1).with_unit("m");
    return c;
  }

  void configure(const Params& p) override { bin_ = p.real("bin_m"); }

  void process(ProcessContext& context) override {
    const auto& model = context.input<Model>("model");
    const Eigen::Matrix4d& T = context.input<Pose>("pose").matrix;
    const LadderDimensions dims = ladder_dimensions(model.cloud.points, bin_);
    const double rail_x = dims.rail_x, inner = dims.inner, pitch = dims.pitch;
    const std::vector<double>& rungs = dims.rungs;

    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
    const Eigen::Vector3d foot = T.topRightCorner<3, 1>();
    const Eigen::Vector3d up = context.has_input("level_from_sensor")
                                   ? Eigen::Vector3d(context.input<Pose>("level_from_sensor").matrix.block<1, 3>(2, 0).transpose())
                                   : Eigen::Vector3d::UnitZ();
    const double lean = std::acos(std::clamp(up.dot(R.col(2)), -1.0, 1.0)) * 180.0 / M_PI;
    std::string json = "{\"foot_point_m\": " + vec(foot) + ", \"face_normal\": " + vec(R.col(1)) +
                       ", \"up_axis\": " + vec(R.col(2)) + ", \"lean_deg\": " + std::to_string(lean) +
                       ", \"width_between_rail_centres_m\": " + std::to_string(2 * rail_x) +
                       ", \"clear_width_m\": " + std::to_string(2 * inner) + ", \"rung_pitch_m\": " + std::to_string(pitch) +
                       ", \"rungs_m\": [";
    for (std::size_t i = 0; i < rungs.size(); ++i)
      json += (i ? ", " : "") + vec((T * Eigen::Vector4d(0, 0, rungs[i], 1)).head<3>());
    json += "]}";
    context.output("json", json);
    context.output("lean_deg", lean);
  }

 private:
  double bin_ = 0.01;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(LadderDescription)
}  // namespace ladderflow
