// registration.centroid: a user's own registrator, built outside the tree.
// It aligns the centroids of two key-point sets (no rotation) - a stand-in
// for whatever registration you bring; the contract and the one
// registration line are all ladderflow needs.
//
//   - id: align
//     type: registration.centroid
//     params: {offset_m: [0, 0, 0]}
#include <ladderflow/plugin.hpp>

namespace {

Eigen::Vector3d centroid(const std::vector<Eigen::Vector3f>& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& p : points) sum += p.cast<double>();
  return points.empty() ? sum : Eigen::Vector3d(sum / static_cast<double>(points.size()));
}

class CentroidRegistration : public ladderflow::Node {
 public:
  static ladderflow::Contract contract() {
    ladderflow::Contract c("registration.centroid", "Translation that moves the source centroid onto the target's.");
    c.input("source", ladderflow::PortType::Keypoints, "model key-points");
    c.input("target", ladderflow::PortType::Keypoints, "scene key-points");
    c.output("pose", ladderflow::PortType::Pose, "T_target_source (translation only)");
    c.reals("offset_m", {0, 0, 0}, "added to the translation").size(3).with_unit("m");
    return c;
  }

  void configure(const ladderflow::Params& params) override {
    const auto& o = params.reals("offset_m");
    offset_ = Eigen::Vector3d(o[0], o[1], o[2]);
  }

  void process(ladderflow::ProcessContext& context) override {
    const auto& source = context.input<ladderflow::KeypointSet>("source");
    const auto& target = context.input<ladderflow::KeypointSet>("target");
    if (source.size() == 0 || target.size() == 0) throw std::runtime_error("empty key-point set");
    ladderflow::Pose pose;
    pose.matrix.topRightCorner<3, 1>() = centroid(target.points) - centroid(source.points) + offset_;
    context.output("pose", pose);
  }

 private:
  Eigen::Vector3d offset_ = Eigen::Vector3d::Zero();
};

}  // namespace

LADDERFLOW_REGISTER_NODE(CentroidRegistration)
