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
// The best-scoring hypothesis is refined by registration.icp_cloud and
// judged by verification.model_coverage.
//
//   - id: hypotheses
//     type: registration.ladder_axis
//     params: {max_lean_deg: 30}
//   edges: [candidates.out -> hypotheses.candidates, model.model -> hypotheses.model,
//           planes.floor_z_m -> hypotheses.floor_z]
#include <cmath>
#include <limits>

#include "../common/euclidean_clusters.hpp"
#include "../common/point_shape.hpp"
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
    c.output("score", PortType::Scalar, "its shape score, 0 to 1");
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
      const double score = std::exp(-std::abs(width - model_width) / (0.1 * model_width)) *
                           std::min(1.0, height / model_height) * std::exp(-std::max(0.0, foot_gap) / 0.2) *
                           std::min(1.0, 0.05 / std::max(1e-3, robust_thickness(cloud.points, cluster, shape)));
      if (score > best_score) {
        best_score = score;
        best_pose.matrix.setIdentity();
        best_pose.matrix.block<3, 1>(0, 0) = x;
        best_pose.matrix.block<3, 1>(0, 1) = y;
        best_pose.matrix.block<3, 1>(0, 2) = up;
        best_pose.matrix.block<3, 1>(0, 3) = origin;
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
