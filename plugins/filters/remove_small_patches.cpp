// filters.remove_small_patches: the paper's small planar patch removal
// (section 2.2.2): what plane removal leaves of box faces, shelf edges and
// wall fragments are flat clusters far smaller than a ladder. Clusters
// shorter than `min_extent_m` along their longest side, or with fewer than
// `min_points`, are removed.
//
//   - id: patches
//     type: filters.remove_small_patches
//     params: {tolerance_m: 0.05, min_extent_m: 1.0}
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
    return c;
  }

  void configure(const Params& p) override {
    tolerance_ = ClusterTolerance::read(p);
    min_extent_ = p.real("min_extent_m");
    min_points_ = static_cast<std::size_t>(p.integer("min_points"));
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    auto result = filter_clusters(cloud, tolerance_, [&](const std::vector<int>& cluster, const PointShape& shape) {
      return cluster.size() < min_points_ || shape.extent[0] < min_extent_;
    }, worker_threads(context));
    context.output("out", std::move(result.kept));
    context.output("removed", result.removed);
  }

 private:
  ClusterTolerance tolerance_;
  double min_extent_ = 1.0;
  std::size_t min_points_ = 30;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(RemoveSmallPatches)
}  // namespace ladderflow
