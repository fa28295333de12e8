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

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../common/depth_buffer.hpp"
#include "../common/nearest_distances.hpp"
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
    c.real("angular_step_deg", 0.6,
           "the sensor's coarsest angular step: far away its samples are sparser than inlier_m, so a model point "
           "is confirmed within 0.8 x range x this angle when that is larger")
        .range(0, 10).with_unit("deg");
    c.real("min_coverage", 0.5, "share of visible model points that must be confirmed").range(0, 1);
    c.integer("min_visible", 150, "fewer visible model points is too little to judge").range(1, 1e9);
    c.real("hole_grid_m", 0.03, "spacing of the samples of the model's holes").range(0.001, 1).with_unit("m");
    c.real("max_hole_occupancy", 0.25, "share of hole samples the scene may fill (a wall fills them all)").range(0, 1);
    c.integer("min_hole_samples", 60,
              "fewer hole samples left in view (the rest hidden by the model itself, near edge on) are too few to "
              "judge: the hole test is then skipped, and the result says so")
        .range(0, 1e9);
    c.real("max_range_m", 30, "model points beyond the sensor's range are not expected").range(0.1, 1e4).with_unit("m");
    return c;
  }

  void configure(const Params& p) override {
    inlier_ = p.real("inlier_m");
    angular_step_ = p.real("angular_step_deg") * M_PI / 180.0;
    min_coverage_ = p.real("min_coverage");
    min_visible_ = static_cast<std::size_t>(p.integer("min_visible"));
    max_range_ = p.real("max_range_m");
    hole_grid_ = p.real("hole_grid_m");
    max_hole_occupancy_ = p.real("max_hole_occupancy");
    min_hole_samples_ = static_cast<std::size_t>(p.integer("min_hole_samples"));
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
    const NearestDistances<pcl::PointXYZ> nearest(pcl_bridge::to_pcl(scene));
    const auto inlier_at = [&](const Eigen::Vector3d& p) { return std::max(inlier_, 0.8 * p.norm() * angular_step_); };
    std::size_t confirmed = 0;
    double widest = inlier_;
    const std::vector<float> expected_squared = nearest.squared_at(expected);
    for (std::size_t k = 0; k < expected.size(); ++k) {
      const double r = inlier_at(expected[k].cast<double>());
      widest = std::max(widest, r);
      confirmed += expected_squared[k] <= r * r;
    }
    const double coverage = static_cast<double>(confirmed) / static_cast<double>(expected.size());
    // The holes: scene points there mean a surface where the model is open.
    // Holes the model itself hides (behind the near rail, seen near edge
    // on) are not judged: the scan cannot show them open.
    const DepthBuffer model_depth(expected, hole_grid_ / std::max(0.1, pose.topRightCorner<3, 1>().norm()));
    std::vector<Eigen::Vector3d> holes_in_range;
    std::size_t hidden_holes = 0;
    for (const auto& h : hole_samples(model, widest)) {
      const Eigen::Vector3d p = (pose * h.cast<double>().homogeneous()).head<3>();
      if (p.norm() > max_range_) continue;
      if (model_depth.hidden(p.cast<float>(), 0.01f)) {
        ++hidden_holes;
        continue;
      }
      holes_in_range.push_back(p);
    }
    const std::size_t holes = holes_in_range.size();
    std::size_t filled = 0;
    const std::vector<float> hole_squared = nearest.squared_at(holes_in_range);
    for (std::size_t k = 0; k < holes; ++k) {
      const double r = inlier_at(holes_in_range[k]);
      filled += hole_squared[k] <= r * r;
    }
    const bool judge_holes = holes >= min_hole_samples_;
    const double occupancy = judge_holes ? static_cast<double>(filled) / static_cast<double>(holes) : 0.0;
    char coverage_text[160], holes_text[200];
    std::snprintf(coverage_text, sizeof(coverage_text),
                  "%.0f%% of %zu visible model points confirmed within %.0f mm or more with range (need %.0f%%); ",
                  100 * coverage, expected.size(), 1000 * inlier_, 100 * min_coverage_);
    if (judge_holes)
      std::snprintf(holes_text, sizeof(holes_text), "%.0f%% of %zu hole samples filled (allow %.0f%%; %zu hidden by the model)",
                    100 * occupancy, holes, 100 * max_hole_occupancy_, hidden_holes);
    else
      std::snprintf(holes_text, sizeof(holes_text), "holes not judged: %zu in view, %zu hidden by the model (seen near edge on)",
                    holes, hidden_holes);
    const bool found = coverage >= min_coverage_ && occupancy <= max_hole_occupancy_;
    finish(found, found ? coverage : std::min(coverage, 1.0 - occupancy), std::string(coverage_text) + holes_text);
  }

 private:
  // Grid points on the model's plane y = 0, inside its x-z extent, farther
  // than two grid steps (and than the widest inlier distance, plus a
  // centimetre) from every model point.
  std::vector<Eigen::Vector3f> hole_samples(const PointCloud& model, double inlier) const {
    std::vector<Eigen::Vector3f> samples;
    if (model.size() == 0) return samples;
    Eigen::Vector3f lo = model.points[0], hi = model.points[0];
    for (const auto& p : model.points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
    const NearestDistances<pcl::PointXYZ> nearest(pcl_bridge::to_pcl(model));
    const float step = static_cast<float>(hole_grid_);
    const float clearance = std::max(2 * step, static_cast<float>(inlier + 0.01));
    std::vector<Eigen::Vector3f> grid;
    for (float x = lo.x() + step; x < hi.x() - step; x += step)
      for (float z = lo.z() + step; z < hi.z() - step; z += step) grid.emplace_back(x, 0.f, z);
    const std::vector<float> squared = nearest.squared_at(grid);
    for (std::size_t k = 0; k < grid.size(); ++k)
      if (squared[k] > clearance * clearance) samples.push_back(grid[k]);
    return samples;
  }

  double inlier_ = 0.03, angular_step_ = 0.6 * M_PI / 180, min_coverage_ = 0.5, max_range_ = 30, hole_grid_ = 0.03,
         max_hole_occupancy_ = 0.25;
  std::size_t min_visible_ = 150, min_hole_samples_ = 60;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(ModelCoverage)
}  // namespace ladderflow
