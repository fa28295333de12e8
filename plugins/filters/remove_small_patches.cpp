// filters.remove_small_patches: the paper's small planar patch removal
// (section 2.2.2): what plane removal leaves of box faces, shelf edges and
// wall fragments are flat clusters far smaller than a ladder. Clusters
// shorter than `min_extent_m` along their longest side, or with fewer than
// `min_points`, are removed.
//
// Close up, the field of view cuts a ladder short: a 45 deg lidar 0.9 m
// from a fixed ladder sees 0.75 m of it. Given the whole scan (`view`) and
// the level frame (`sensor_from_level`), a cluster reaching the top or the
// bottom of what the sensor sees is cut by the field of view, not short,
// and needs only `cut_min_extent_m`: a box seen whole is still removed.
//
//   - id: patches
//     type: filters.remove_small_patches
//     params: {tolerance_m: 0.05, min_extent_m: 1.0, cut_min_extent_m: 0.4}
//   edges: [scan.out -> patches.view, level.sensor_from_level -> patches.sensor_from_level]
#include <algorithm>
#include <cmath>
#include <limits>

#include "../common/cluster_filter.hpp"
#include "../common/parallel.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class RemoveSmallPatches : public Node {
 public:
  static Contract contract() {
    Contract c("filters.remove_small_patches", "Removes small Euclidean clusters (planar patches left by plane removal).");
    c.input("in", PortType::Cloud, "the cloud");
    c.output("out", PortType::Cloud, "the points of the clusters kept");
    c.output("removed", PortType::Integer, "clusters removed");
    ClusterTolerance::declare(c, 0.05);
    // A ladder a robot climbs is well over a metre long; box faces are not.
    c.real("min_extent_m", 1.0, "clusters whose longest side is shorter are removed").range(0, 100).with_unit("m");
    c.integer("min_points", 30, "clusters with fewer points are removed").range(1, 1e9);
    c.optional_input("view", PortType::Cloud, "the whole scan, sensor frame: where its field of view ends");
    c.optional_input("sensor_from_level", PortType::Pose, "T_sensor_level, when `in` is in the level frame");
    c.real("cut_min_extent_m", 0, "with `view`: the least extent of a cluster reaching the field of view's top or bottom (0: off)")
        .range(0, 100)
        .with_unit("m");
    c.real("fov_margin_deg", 1.0, "a cluster within this of the highest or lowest return's elevation is cut by the field of view")
        .range(0, 90)
        .with_unit("deg");
    return c;
  }

  void configure(const Params& p) override {
    tolerance_ = ClusterTolerance::read(p);
    min_extent_ = p.real("min_extent_m");
    min_points_ = static_cast<std::size_t>(p.integer("min_points"));
    cut_min_extent_ = p.real("cut_min_extent_m");
    fov_margin_ = p.real("fov_margin_deg") * M_PI / 180;
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    const bool judge_cuts = cut_min_extent_ > 0 && cut_min_extent_ < min_extent_ && context.has_input("view");
    const Elevations fov = judge_cuts ? elevations(context.input<PointCloud>("view")) : Elevations{};
    Eigen::Matrix3f to_sensor = Eigen::Matrix3f::Identity();
    if (context.has_input("sensor_from_level"))
      to_sensor = context.input<Pose>("sensor_from_level").matrix.topLeftCorner<3, 3>().cast<float>();
    const auto cut_by_view = [&](const std::vector<int>& cluster) {
      for (int i : cluster) {
        const Eigen::Vector3f p = to_sensor * cloud.points[i];
        const double e = std::atan2(p.z(), std::hypot(p.x(), p.y()));
        if (e > fov.highest - fov_margin_ || e < fov.lowest + fov_margin_) return true;
      }
      return false;
    };
    auto result = filter_clusters(cloud, tolerance_, [&](const std::vector<int>& cluster, const PointShape& shape) {
      if (cluster.size() < min_points_) return true;
      if (shape.extent[0] >= min_extent_) return false;
      return !(judge_cuts && fov.valid() && shape.extent[0] >= cut_min_extent_ && cut_by_view(cluster));
    }, worker_threads(context));
    context.output("out", std::move(result.kept));
    context.output("removed", result.removed);
  }

 private:
  // The elevations of the scan's highest and lowest returns, sensor frame.
  struct Elevations {
    double lowest = std::numeric_limits<double>::infinity(), highest = -std::numeric_limits<double>::infinity();
    bool valid() const { return lowest < highest; }
  };
  static Elevations elevations(const PointCloud& view) {
    // Slopes z / r, one atan at the end: the pass stays a few multiplies a point.
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const auto& p : view.points) {
      const double r = std::hypot(p.x(), p.y());
      if (!(r > 0.05) || !std::isfinite(p.z())) continue;
      const double slope = p.z() / r;
      low = std::min(low, slope), high = std::max(high, slope);
    }
    Elevations e;
    if (low <= high) e.lowest = std::atan(low), e.highest = std::atan(high);
    return e;
  }

  ClusterTolerance tolerance_;
  double min_extent_ = 1.0, cut_min_extent_ = 0, fov_margin_ = M_PI / 180;
  std::size_t min_points_ = 30;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(RemoveSmallPatches)
}  // namespace ladderflow
