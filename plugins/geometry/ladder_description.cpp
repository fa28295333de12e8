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

#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

std::string vec(const Eigen::Vector3d& v) {
  char text[96];
  std::snprintf(text, sizeof(text), "[%.4f, %.4f, %.4f]", v.x(), v.y(), v.z());
  return text;
}

class LadderDescription : public Node {
 public:
  static Contract contract() {
    Contract c("geometry.ladder_description", "Foot, face normal, lean, width, rungs and pitch of a posed ladder model.");
    c.input("model", PortType::Model, "the ladder model (model frame of the conventions)");
    c.input("pose", PortType::Pose, "T_sensor_model");
    c.output("json", PortType::String, "the description, a JSON object");
    c.output("lean_deg", PortType::Scalar, "angle of the rails from vertical");
    c.real("bin_m", 0.01, "height bins for finding rungs").range(1e-4, 1).with_unit("m");
    return c;
  }

  void configure(const Params& p) override { bin_ = p.real("bin_m"); }

  void process(ProcessContext& context) override {
    const auto& model = context.input<Model>("model");
    const Eigen::Matrix4d& T = context.input<Pose>("pose").matrix;
    double max_x = 0;
    for (const auto& p : model.cloud.points) max_x = std::max(max_x, std::abs(static_cast<double>(p.x())));
    // Rails: the outermost fifth on each side; their mean |x| is the rail centre.
    double rail_sum = 0, rail_n = 0;
    for (const auto& p : model.cloud.points)
      if (std::abs(p.x()) > 0.8 * max_x) rail_sum += std::abs(p.x()), ++rail_n;
    const double rail_x = rail_n ? rail_sum / rail_n : max_x;
    // A rail reaches as far inside its centre as outside it.
    const double inner = std::max(0.0, 2 * rail_x - max_x);
    // Rungs: heights with points in the middle half between the rails.
    std::map<long, int> bins;
    for (const auto& p : model.cloud.points)
      if (std::abs(p.x()) < 0.5 * inner) ++bins[static_cast<long>(std::floor(p.z() / bin_))];
    std::vector<double> rungs;
    double sum = 0, weight = 0;
    long last = std::numeric_limits<long>::min();
    for (const auto& [bin, count] : bins) {
      if (bin != last + 1 && weight > 0) {
        rungs.push_back(sum / weight);
        sum = weight = 0;
      }
      sum += (bin + 0.5) * bin_ * count;
      weight += count;
      last = bin;
    }
    if (weight > 0) rungs.push_back(sum / weight);
    double pitch = 0;
    if (rungs.size() > 1) pitch = (rungs.back() - rungs.front()) / static_cast<double>(rungs.size() - 1);

    const Eigen::Matrix3d R = T.topLeftCorner<3, 3>();
    const Eigen::Vector3d foot = T.topRightCorner<3, 1>();
    const double lean = std::acos(std::clamp(R(2, 2), -1.0, 1.0)) * 180.0 / M_PI;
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
