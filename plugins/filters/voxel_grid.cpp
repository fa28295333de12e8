// filters.voxel_grid: down-sampling (paper 2.2.2): one point, the
// centroid, per occupied voxel. `method: own` (the default) computes PCL
// VoxelGrid's voxels in its order several times faster, on the run's
// workers (common/voxel_downsample.hpp); `method: scan_order` sums each
// voxel's points in the scan's order instead of the order PCL's sort
// leaves, which costs a stable radix sort instead of that sort (ladder.yaml's
// 3 cm grid over a whole scan); `method: pcl` is PCL's VoxelGrid.
//
//   - id: downsample
//     type: filters.voxel_grid
//     params: {leaf_m: 0.01}
#include <pcl/filters/voxel_grid.h>

#include <limits>

#include "../common/parallel.hpp"
#include "../common/pcl_conversions.hpp"
#include "../common/voxel_downsample.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class VoxelGrid : public Node {
 public:
  static Contract contract() {
    Contract c("filters.voxel_grid", "Down-samples a cloud to one centroid per voxel (PCL VoxelGrid's voxels).");
    c.input("in", PortType::Cloud, "the cloud");
    c.output("out", PortType::Cloud, "one point per occupied voxel");
    // 1 cm keeps a 25 mm rail at two to three points across at 2 m.
    c.real("leaf_m", 0.01, "voxel edge length").range(0.0005, 10.0).with_unit("m");
    c.string("method", std::string("own"),
             "own (PCL's voxels, order and centroids, bit for bit, faster), scan_order (the same voxels in the same order, each "
             "centroid summed in the scan's order, faster again; one of three points or more may differ from PCL's in its last "
             "bits) or pcl (PCL's VoxelGrid)");
    return c;
  }

  void configure(const Params& params) override {
    leaf_ = static_cast<float>(params.real("leaf_m"));
    const std::string method = params.string("method");
    if (method != "own" && method != "scan_order" && method != "pcl")
      throw std::invalid_argument("method must be own, scan_order or pcl, not '" + method + "'");
    own_ = method != "pcl";
    order_ = method == "scan_order" ? VoxelOrder::scan : VoxelOrder::pcl;
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    if (cloud.size() == 0) {
      context.output("out", PointCloud{});
      return;
    }
    // PCL silently returns the input unchanged when the voxel count would
    // overflow its 32-bit index; say so instead.
    Eigen::Vector3f lo = cloud.points[0], hi = cloud.points[0];
    for (const auto& p : cloud.points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Eigen::Array3d cells = ((hi - lo).cast<double>().array() / leaf_).floor() + 1.0;
    if (cells.prod() > static_cast<double>(std::numeric_limits<std::int32_t>::max()))
      throw std::runtime_error("leaf_m " + std::to_string(leaf_) + " is too small for a cloud spanning " +
                               std::to_string((hi - lo).maxCoeff()) + " m (more than 2^31 voxels)");
    if (own_) {
      PointCloud out;
      out.points = voxel_centroids(cloud.points, leaf_, worker_threads(context), order_);
      context.output("out", std::move(out));
      return;
    }
    pcl::VoxelGrid<pcl::PointXYZ> grid;
    grid.setInputCloud(pcl_bridge::to_pcl(cloud));
    grid.setLeafSize(leaf_, leaf_, leaf_);
    pcl::PointCloud<pcl::PointXYZ> out;
    grid.filter(out);
    context.output("out", pcl_bridge::from_pcl(out));
  }

 private:
  float leaf_ = 0.01f;
  bool own_ = true;
  VoxelOrder order_ = VoxelOrder::pcl;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(VoxelGrid)
}  // namespace ladderflow
