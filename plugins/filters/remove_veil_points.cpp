// filters.remove_veil_points: removes the veil of mixed pixels a scanner
// strings along its beams behind every depth edge (a beam that grazes a
// rail returns a range between the rail and the wall behind). A veil is a
// sheet that contains the beams, so its normals are square to the line of
// sight; a real surface seen that edge-on gives too little to use either.
// Close to a ladder the veil can be a third of its cluster's points, and
// makes a ladder in front of a wall look as thick as the gap.
// PCL's ShadowPoints does the test, on the points' directions from the
// sensor (its own test multiplies the cosine by the range).
//
//   - id: veil
//     type: filters.remove_veil_points
//     params: {max_cosine: 0.2}
//   edges: [veil_normals.out -> veil.in]
#include <pcl/filters/shadowpoints.h>

#include <cmath>
#include <cstdio>

#include "../common/cloud_ops.hpp"
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class RemoveVeilPoints : public Node {
 public:
  static Contract contract() {
    Contract c("filters.remove_veil_points", "Removes mixed pixels strung along the beams behind depth edges (veil points).");
    c.input("in", PortType::CloudNormals, "points with normals, sensor at the origin");
    c.output("out", PortType::Cloud, "the points whose surface faces the sensor by more than max_cosine");
    c.output("removed", PortType::Integer, "points removed");
    c.real("max_cosine", 0.2, "a point goes when |cos(normal, line of sight)| is below this").range(0, 1);
    return c;
  }

  void configure(const Params& p) override { max_cosine_ = static_cast<float>(p.real("max_cosine")); }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    auto directions = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
    auto normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
    directions->resize(cloud.size());
    normals->resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const float range = cloud.points[i].norm();
      (*directions)[i].getVector3fMap() = range > 0 ? Eigen::Vector3f(cloud.points[i] / range) : Eigen::Vector3f::Zero();
      (*normals)[i].getNormalVector3fMap() = cloud.normals[i];
    }
    pcl::ShadowPoints<pcl::PointXYZ, pcl::Normal> shadow(true);
    shadow.setInputCloud(directions);
    shadow.setNormals(normals);
    shadow.setThreshold(max_cosine_);
    pcl::Indices kept;
    shadow.filter(kept);
    PointCloud out;
    out.points.reserve(kept.size());
    for (int i : kept) out.points.push_back(cloud.points[i]);
    const std::int64_t removed = static_cast<std::int64_t>(cloud.size() - kept.size());
    char line[96];
    std::snprintf(line, sizeof(line), "%lld veil points removed of %zu", static_cast<long long>(removed), cloud.size());
    context.note(line);
    context.output("out", std::move(out));
    context.output("removed", removed);
  }

 private:
  float max_cosine_ = 0.2f;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(RemoveVeilPoints)
}  // namespace ladderflow
