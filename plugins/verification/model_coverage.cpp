// verification.model_coverage: is there a ladder at this pose? The part of
// the posed model the sensor should see (view-aware: normals facing the
// sensor, inside its range) is compared with the scene: `coverage` is the
// share of those model points with a scene point within `inlier_m`. A
// ladder is declared found when enough of it is there, and the result says
// why not otherwise. This is what lets a graph say `found: false` for a
// scan with no ladder, instead of returning its best guess.
//
//   - id: verify
//     type: verification.model_coverage
//     params: {inlier_m: 0.03, min_coverage: 0.5}
#include <pcl/kdtree/kdtree_flann.h>

#include <cstdio>

#include "../common/pcl_conversions.hpp"
#include "../common/visible_model.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class ModelCoverage : public Node {
 public:
  static Contract contract() {
    Contract c("verification.model_coverage", "Found or not: the share of the visible posed model the scan confirms.");
    c.input("model", PortType::CloudNormals, "model points with outward normals, model frame");
    c.input("scene", PortType::Cloud, "scene points near the pose, sensor frame");
    c.input("pose", PortType::Pose, "the T_sensor_model to check");
    c.optional_input("hypothesis", PortType::Boolean, "false skips the check (no pose was found)");
    c.output("found", PortType::Boolean, "coverage and point count pass their thresholds");
    c.output("score", PortType::Scalar, "coverage, 0 to 1");
    c.output("reason", PortType::String, "why the ladder was or was not accepted");
    c.real("inlier_m", 0.03, "a model point is confirmed by a scene point this close").range(1e-4, 1).with_unit("m");
    c.real("min_coverage", 0.5, "share of visible model points that must be confirmed").range(0, 1);
    c.integer("min_visible", 150, "fewer visible model points is too little to judge").range(1, 1e9);
    c.real("max_range_m", 30, "model points beyond the sensor's range are not expected").range(0.1, 1e4).with_unit("m");
    return c;
  }

  void configure(const Params& p) override {
    inlier_ = p.real("inlier_m");
    min_coverage_ = p.real("min_coverage");
    min_visible_ = static_cast<std::size_t>(p.integer("min_visible"));
    max_range_ = p.real("max_range_m");
  }

  void process(ProcessContext& context) override {
    const auto& model = context.input<PointCloud>("model");
    const auto& scene = context.input<PointCloud>("scene");
    const Eigen::Matrix4d& pose = context.input<Pose>("pose").matrix;
    auto finish = [&](bool found, double score, std::string reason) {
      context.note(reason);
      context.output("found", found);
      context.output("score", score);
      context.output("reason", std::move(reason));
    };
    if (context.has_input("hypothesis") && !context.input<bool>("hypothesis"))
      return finish(false, 0.0, "no ladder-shaped cluster in the scan");
    const PosedPoints visible = visible_model_points(model, pose);
    std::vector<Eigen::Vector3f> expected;
    for (const auto& p : visible.points)
      if (p.norm() < max_range_) expected.push_back(p);
    if (expected.size() < min_visible_)
      return finish(false, 0.0, "only " + std::to_string(expected.size()) + " model points would be visible at this pose");
    if (scene.size() == 0) return finish(false, 0.0, "no scene points near the pose");
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(pcl_bridge::to_pcl(scene));
    std::size_t confirmed = 0;
    pcl::Indices index(1);
    std::vector<float> squared(1);
    for (const auto& p : expected) {
      if (tree.nearestKSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), 1, index, squared) > 0 && squared[0] <= inlier_ * inlier_)
        ++confirmed;
    }
    const double coverage = static_cast<double>(confirmed) / static_cast<double>(expected.size());
    char text[200];
    std::snprintf(text, sizeof(text), "%.0f%% of %zu visible model points confirmed within %.0f mm (need %.0f%%)",
                  100 * coverage, expected.size(), 1000 * inlier_, 100 * min_coverage_);
    finish(coverage >= min_coverage_, coverage, text);
  }

 private:
  double inlier_ = 0.03, min_coverage_ = 0.5, max_range_ = 30;
  std::size_t min_visible_ = 150;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(ModelCoverage)
}  // namespace ladderflow
