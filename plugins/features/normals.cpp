// features.normals: a normal per point from the plane fitted to its
// neighbours (PCL's computePointNormal, as NormalEstimation and the
// paper's section 2.2.3 do),
// turned toward a viewpoint so normals of one surface agree in sign, which
// the 3D Vector Pair features (dot products of normals) depend on.
//
// With a radius the neighbours come from a grid (common/radius_grid.hpp:
// FLANN's lists, in FLANN's order, so the same sums and the same normals),
// each point's on the run's workers; `search: flann` keeps PCL's k-d tree.
//
//   - id: normals
//     type: features.normals
//     params: {radius_m: 0.03, viewpoint_m: [0, 0, 0]}
#include <pcl/features/normal_3d.h>
#include <pcl/search/flann_search.h>
#include <pcl/search/impl/flann_search.hpp>

#include "../common/parallel.hpp"
#include "../common/pcl_conversions.hpp"
#include "../common/radius_grid.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class Normals : public Node {
 public:
  static Contract contract() {
    Contract c("features.normals", "Normals from local plane fits (PCL computePointNormal), turned toward a viewpoint.");
    c.input("in", PortType::Cloud, "the cloud");
    c.output("out", PortType::CloudNormals, "the points with their normals (points without enough neighbours dropped)");
    c.real("radius_m", 0.03, "neighbourhood radius; 0 uses k neighbours instead").range(0, 10).with_unit("m");
    c.integer("k", 10, "neighbours when radius_m is 0").range(3, 10000);
    c.reals("viewpoint_m", {0, 0, 0}, "normals are turned to face this point (the sensor: the origin)").size(3).with_unit("m");
    c.string("search", std::string("grid"),
             "grid or flann: the radius neighbours from a grid (the same lists) or from FLANN's k-d tree; k "
             "neighbours always come from the tree");
    return c;
  }

  void configure(const Params& p) override {
    radius_ = p.real("radius_m");
    k_ = static_cast<int>(p.integer("k"));
    const auto& v = p.reals("viewpoint_m");
    viewpoint_ = Eigen::Vector3f(v[0], v[1], v[2]);
    const std::string search = p.string("search");
    if (search != "grid" && search != "flann") throw std::invalid_argument("search must be grid or flann, not '" + search + "'");
    grid_ = search == "grid";
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    PointCloud out;
    if (cloud.size() >= 3) {
      // PCL's NormalEstimation, with the neighbour search done for all
      // points at once (a grid, or FLANN in one batch: see
      // common/nearest_distances.hpp for why): the same plane fit and
      // viewpoint flip per point.
      const auto pcl_cloud = pcl_bridge::to_pcl(cloud);
      // Each point's normal, or NaN when it has none.
      std::vector<Eigen::Vector3f> normal(cloud.size(), Eigen::Vector3f::Constant(std::nanf("")));
      const auto fit = [&](std::size_t i, const pcl::Indices& near) {
        Eigen::Vector4f plane;
        float curvature = 0;
        if (near.size() < 3 || !pcl::computePointNormal(*pcl_cloud, near, plane, curvature)) return;
        pcl::flipNormalTowardsViewpoint((*pcl_cloud)[i], viewpoint_.x(), viewpoint_.y(), viewpoint_.z(), plane);
        const Eigen::Vector3f n = plane.head<3>();
        if (n.allFinite() && n.squaredNorm() >= 0.5f) normal[i] = n.normalized();
      };
      if (grid_ && radius_ > 0) {
        visit_neighbourhoods(cloud.points, radius_, worker_threads(context), fit);
      } else {
        pcl::search::FlannSearch<pcl::PointXYZ> index;
        index.setInputCloud(pcl_cloud);
        std::vector<pcl::Indices> neighbours;
        std::vector<std::vector<float>> squared;
        if (radius_ > 0) index.radiusSearch(*pcl_cloud, pcl::Indices(), radius_, neighbours, squared);
        else index.nearestKSearch(*pcl_cloud, pcl::Indices(), k_, neighbours, squared);
        for (std::size_t i = 0; i < cloud.size(); ++i) fit(i, neighbours[i]);
      }
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        if (!normal[i].allFinite()) continue;
        out.points.push_back(cloud.points[i]);
        out.normals.push_back(normal[i]);
      }
    }
    if (out.size() < cloud.size()) context.note(std::to_string(cloud.size() - out.size()) + " points without a normal dropped");
    // Tagged explicitly: an empty result is still a cloud with normals.
    context.set_output("out", Value::cloud_with_normals(std::move(out)));
  }

 private:
  double radius_ = 0.03;
  int k_ = 10;
  Eigen::Vector3f viewpoint_ = Eigen::Vector3f::Zero();
  bool grid_ = true;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(Normals)
}  // namespace ladderflow
