// registration.ladder_axis: ladderflow's own global registration for a
// ladder, from the shape of the candidate clusters under the priors a robot
// has. A ladder is a flat cluster, much taller than wide, whose long axis
// is within `max_lean_deg` of the sensor's up (gravity), as wide as the
// model, and standing on the floor. Each cluster that fits gives a pose:
// z along its long axis, y out of its flat face toward the sensor (which
// settles the half-turn symmetry: the climbing face is taken to be the one
// the robot sees), x across; the origin where the rail axis meets the
// floor (`floor_z`, from filters.remove_planes), which settles the
// one-rung-pitch sliding ambiguity that key-point matching leaves open.
// Each hypothesis is scored by its shape and by the share of the model's
// visible side that candidate points confirm; the best is refined by
// registration.icp_cloud and judged by verification.model_coverage.
//
//   - id: hypotheses
//     type: registration.ladder_axis
//     params: {max_lean_deg: 30}
//   edges: [candidates.out -> hypotheses.candidates, model.model -> hypotheses.model,
//           planes.floor_z_m -> hypotheses.floor_z]
#include <cmath>
#include <limits>

#include <pcl/kdtree/kdtree_flann.h>

#include "../common/euclidean_clusters.hpp"
#include "../common/point_shape.hpp"
#include "../common/visible_model.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class LadderAxis : public Node {
 public:
  static Contract contract() {
    Contract c("registration.ladder_axis",
               "Ladder pose hypotheses from flat, upright, model-wide clusters standing on the floor.");
    c.input("candidates", PortType::Cloud, "candidate points (planes, drums and noise removed)");
    c.input("model", PortType::Model, "the ladder model (its width, depth and height are read from its points)");
    c.optional_input("floor_z", PortType::Scalar, "floor height in the sensor frame (NaN: unknown)");
    c.optional_input("planar", PortType::Cloud,
                     "more candidates, clustered on their own: the points of the planes plane removal kept "
                     "(a ladder whose cluster touches clutter is still alone on its plane)");
    c.output("pose", PortType::Pose, "T_sensor_model of the best hypothesis (identity if none)");
    c.output("score", PortType::Scalar, "its score: shape, times the share of the visible model the candidates confirm");
    c.output("found", PortType::Boolean, "whether any cluster fits");
    c.output("hypotheses", PortType::Integer, "clusters that fit");
    c.real("tolerance_m", 0.06, "Euclidean cluster distance").range(0.001, 10).with_unit("m");
    c.integer("min_points", 40, "smallest cluster considered").range(3, 1e9);
    c.real("max_lean_deg", 30, "largest angle between the ladder's long axis and up (gravity prior)").range(0, 90).with_unit("deg");
    c.real("width_tolerance", 0.35, "relative difference allowed between cluster and model width").range(0, 10);
    c.real("min_height_fraction", 0.3, "the cluster must be at least this share of the model's height").range(0, 10);
    c.real("max_floor_gap_m", 0.6, "the cluster's foot may be at most this far above the floor").range(0, 100).with_unit("m");
    return c;
  }

  void configure(const Params& p) override {
    tolerance_ = p.real("tolerance_m");
    min_points_ = static_cast<std::size_t>(p.integer("min_points"));
    max_lean_ = p.real("max_lean_deg") * M_PI / 180.0;
    width_tolerance_ = p.real("width_tolerance");
    min_height_fraction_ = p.real("min_height_fraction");
    max_floor_gap_ = p.real("max_floor_gap_m");
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("candidates");
    const auto& model = context.input<Model>("model");
    double floor_z = context.has_input("floor_z") ? context.input<double>("floor_z") : std::nan("");
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (const auto& p : model.cloud.points) lo = lo.cwiseMin(p.cast<double>()), hi = hi.cwiseMax(p.cast<double>());
    const double model_width = hi.x() - lo.x(), model_depth = hi.y() - lo.y(), model_height = hi.z();

    // Every candidate point, for confirming the posed model.
    PointCloud evidence = cloud;
    if (context.has_input("planar")) {
      const auto& planar = context.input<PointCloud>("planar");
      evidence.points.insert(evidence.points.end(), planar.points.begin(), planar.points.end());
    }
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    if (evidence.size()) tree.setInputCloud(pcl_bridge::to_pcl(evidence));
    const auto confirmed_share = [&](const Eigen::Matrix4d& T) {
      const PosedPoints visible = visible_model_points(model.cloud, T);
      if (visible.points.empty() || evidence.size() == 0) return 0.0;
      pcl::Indices index(1);
      std::vector<float> squared(1);
      std::size_t hits = 0;
      for (const auto& p : visible.points) {
        const double r = std::max(0.04, 0.8 * p.norm() * 0.6 * M_PI / 180.0);
        hits += tree.nearestKSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), 1, index, squared) > 0 && squared[0] <= r * r;
      }
      return static_cast<double>(hits) / static_cast<double>(visible.points.size());
    };

    Pose best_pose;
    double best_score = 0;
    std::int64_t fits = 0;
    std::vector<std::pair<const PointCloud*, std::vector<int>>> clusters;
    for (auto& c : euclidean_clusters(cloud, tolerance_, static_cast<int>(min_points_))) clusters.emplace_back(&cloud, std::move(c));
    if (context.has_input("planar")) {
      const auto& planar = context.input<PointCloud>("planar");
      for (auto& c : euclidean_clusters(planar, tolerance_, static_cast<int>(min_points_))) clusters.emplace_back(&planar, std::move(c));
    }
    for (const auto& [source, cluster] : clusters) {
      const PointCloud& cloud = *source;
      const PointShape shape = point_shape(cloud.points, cluster);
      Eigen::Vector3d up = shape.axes.col(0);
      if (up.z() < 0) up = -up;
      const double lean = std::acos(std::clamp(up.z(), -1.0, 1.0));
      if (lean > max_lean_) continue;
      // y: out of the flat face, toward the sensor (the origin).
      Eigen::Vector3d y = shape.axes.col(2);
      y = (y - y.dot(up) * up).normalized();
      if (y.dot(-shape.centroid) < 0) y = -y;
      const Eigen::Vector3d x = y.cross(up);
      // Robust extents across (x) and along (z) the ladder.
      std::vector<double> across, along;
      for (int i : cluster) {
        const Eigen::Vector3d d = cloud.points[i].cast<double>() - shape.centroid;
        across.push_back(d.dot(x));
        along.push_back(d.dot(up));
      }
      std::sort(across.begin(), across.end());
      std::sort(along.begin(), along.end());
      const auto q = [](const std::vector<double>& v, double f) { return v[static_cast<std::size_t>(f * (v.size() - 1))]; };
      const double width = q(across, 0.99) - q(across, 0.01);
      const double height = q(along, 0.995) - q(along, 0.005);
      if (std::abs(width - model_width) > width_tolerance_ * model_width) continue;
      if (height < min_height_fraction_ * model_height) continue;
      Eigen::Vector3d origin = shape.centroid + 0.5 * (q(across, 0.99) + q(across, 0.01)) * x;
      // The face seen is the front; the model's origin is mid-depth.
      origin -= 0.5 * model_depth * y;
      double foot_gap = 0;
      if (std::isfinite(floor_z)) {
        const Eigen::Vector3d bottom = origin + q(along, 0.005) * up;
        foot_gap = bottom.z() - floor_z;
        if (foot_gap > max_floor_gap_) continue;
        // Slide along the rails until the foot touches the floor.
        origin += ((floor_z - origin.z()) / up.z()) * up;
      } else {
        origin += q(along, 0.005) * up;
      }
      ++fits;
      // Flatter, closer in width, taller (up to the model) and nearer the
      // floor is more ladder-like.
      Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
      T.block<3, 1>(0, 0) = x;
      T.block<3, 1>(0, 1) = y;
      T.block<3, 1>(0, 2) = up;
      T.block<3, 1>(0, 3) = origin;
      const double shape_score = std::exp(-std::abs(width - model_width) / (0.1 * model_width)) *
                                 std::min(1.0, height / model_height) * std::exp(-std::max(0.0, foot_gap) / 0.2) *
                                 std::min(1.0, 0.05 / std::max(1e-3, robust_thickness(cloud.points, cluster, shape)));
      const double score = shape_score * (0.1 + confirmed_share(T));
      if (score > best_score) {
        best_score = score;
        best_pose.matrix = T;
      }
    }
    context.note(std::to_string(fits) + " cluster(s) fit a ladder");
    context.output("pose", best_pose);
    context.output("score", best_score);
    context.output("found", fits > 0);
    context.output("hypotheses", fits);
  }

 private:
  double tolerance_ = 0.06, max_lean_ = 0.5, width_tolerance_ = 0.35, min_height_fraction_ = 0.3, max_floor_gap_ = 0.6;
  std::size_t min_points_ = 40;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(LadderAxis)
}  // namespace ladderflow
