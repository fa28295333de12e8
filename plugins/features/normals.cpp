// features.normals: a normal per point from the plane fitted to its
// neighbours (PCL NormalEstimation, as the paper's section 2.2.3 says),
// turned toward a viewpoint so normals of one surface agree in sign, which
// the 3D Vector Pair features (dot products of normals) depend on.
//
//   - id: normals
//     type: features.normals
//     params: {radius_m: 0.03, viewpoint_m: [0, 0, 0]}
#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>

#include "../common/pcl_conversions.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class Normals : public Node {
 public:
  static Contract contract() {
    Contract c("features.normals", "Normals from local plane fits (PCL NormalEstimation), turned toward a viewpoint.");
    c.input("in", PortType::Cloud, "the cloud");
    c.output("out", PortType::CloudNormals, "the points with their normals (points without enough neighbours dropped)");
    c.real("radius_m", 0.03, "neighbourhood radius; 0 uses k neighbours instead").range(0, 10).with_unit("m");
    c.integer("k", 10, "neighbours when radius_m is 0").range(3, 10000);
    c.reals("viewpoint_m", {0, 0, 0}, "normals are turned to face this point (the sensor: the origin)").size(3).with_unit("m");
    return c;
  }

  void configure(const Params& p) override {
    radius_ = p.real("radius_m");
    k_ = static_cast<int>(p.integer("k"));
    const auto& v = p.reals("viewpoint_m");
    viewpoint_ = Eigen::Vector3f(v[0], v[1], v[2]);
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    PointCloud out;
    if (cloud.size() >= 3) {
      const auto pcl_cloud = pcl_bridge::to_pcl(cloud);
      pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
      estimation.setInputCloud(pcl_cloud);
      estimation.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
      if (radius_ > 0) estimation.setRadiusSearch(radius_);
      else estimation.setKSearch(k_);
      estimation.setViewPoint(viewpoint_.x(), viewpoint_.y(), viewpoint_.z());
      pcl::PointCloud<pcl::Normal> normals;
      estimation.compute(normals);
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        const Eigen::Vector3f n = normals.points[i].getNormalVector3fMap();
        if (!n.allFinite() || n.squaredNorm() < 0.5f) continue;
        out.points.push_back(cloud.points[i]);
        out.normals.push_back(n.normalized());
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
};

}  // namespace
LADDERFLOW_REGISTER_NODE(Normals)
}  // namespace ladderflow
