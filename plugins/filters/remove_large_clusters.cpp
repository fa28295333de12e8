// filters.remove_large_clusters: the paper's non-planar large-cluster
// removal (section 2.2.2): Euclidean clusters too thick across their
// best-fit plane to be a ladder (drums, crates seen on two faces) and large
// enough to matter are removed. A ladder is one flat cluster: its thickness
// is its rail depth, a few centimetres against metres of height. The
// thickness is a quantile, not the covariance, so that mixed pixels strung
// behind the rails do not make a ladder look thick.
//
//   - id: nonplanar
//     type: filters.remove_large_clusters
//     params: {tolerance_m: 0.05, max_thickness_m: 0.10, min_extent_m: 0.3}
#include <cmath>

#include "../common/cluster_filter.hpp"
#include "../common/parallel.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class RemoveLargeClusters : public Node {
 public:
  static Contract contract() {
    Contract c("filters.remove_large_clusters", "Removes large non-planar Euclidean clusters (drums, crates).");
    c.input("in", PortType::Cloud, "the cloud");
    c.optional_input("surface", PortType::Indices,
                     "the points to measure thickness on (filters.remove_veil_points: the cloud less its veil of mixed "
                     "pixels, which makes a ladder before a wall as thick as the gap); all when absent");
    c.optional_input("noise_sigma", PortType::Scalar, "measured range noise: widens max_thickness_m by 3.3 sigma (NaN: none)");
    c.output("out", PortType::Cloud, "the points of the clusters kept");
    c.output("removed", PortType::Integer, "clusters removed");
    c.output("removed_points", PortType::Cloud,
             "the points of the clusters removed (a ladder bolted to a curved wall is in the wall's cluster: "
             "registration.ladder_axis can split them along their planes)");
    ClusterTolerance::declare(c, 0.05);
    c.real("max_thickness_m", 0.10,
           "a cluster is non-planar when it is thicker than this across its best-fit plane (twice the 90th percentile distance)")
        .range(0, 100).with_unit("m");
    c.real("min_extent_m", 0.3, "a cluster is large when its longest side reaches this").range(0, 100).with_unit("m");
    return c;
  }

  void configure(const Params& p) override {
    tolerance_ = ClusterTolerance::read(p);
    max_thickness_ = p.real("max_thickness_m");
    min_extent_ = p.real("min_extent_m");
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    double max_thickness = max_thickness_;
    if (context.has_input("noise_sigma") && std::isfinite(context.input<double>("noise_sigma")))
      max_thickness += 3.3 * context.input<double>("noise_sigma");  // both 90th percentiles of the noise
    std::vector<char> on_surface;
    if (context.has_input("surface")) {
      on_surface.assign(cloud.size(), 0);
      for (int i : context.input<Indices>("surface").values)
        if (i >= 0 && static_cast<std::size_t>(i) < cloud.size()) on_surface[i] = 1;
    }
    auto result = filter_clusters(cloud, tolerance_, [&](const std::vector<int>& cluster, const PointShape& shape) {
      double thickness = 0;
      std::vector<int> surface;
      if (!on_surface.empty())
        for (int i : cluster)
          if (on_surface[i]) surface.push_back(i);
      if (on_surface.empty() || surface.size() < 3) thickness = robust_thickness(cloud.points, cluster, shape);
      else thickness = robust_thickness(cloud.points, surface, point_shape(cloud.points, surface));
      const bool non_planar = thickness > max_thickness;
      const bool large = shape.extent[0] >= min_extent_;
      return non_planar && large && cluster.size() >= 3;
    }, worker_threads(context));
    context.output("removed_points", select(cloud, result.removed_points));
    context.output("out", std::move(result.kept));
    context.output("removed", result.removed);
  }

 private:
  ClusterTolerance tolerance_;
  double max_thickness_ = 0.10, min_extent_ = 0.3;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(RemoveLargeClusters)
}  // namespace ladderflow
