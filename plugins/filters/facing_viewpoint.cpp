// filters.facing_viewpoint: keeps the points whose normal faces a
// viewpoint (back-face culling). On a model sampled from a CAD mesh, whose
// normals point out of the solid, it leaves the side a sensor at that
// viewpoint could see, so the model's key-points are drawn from the same
// kind of surface as the scene's.
//
//   - id: visible_side
//     type: filters.facing_viewpoint
//     params: {viewpoint_m: [0, 10, 1.5]}
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class FacingViewpoint : public Node {
 public:
  static Contract contract() {
    Contract c("filters.facing_viewpoint", "Keeps the points whose normals face a viewpoint (back-face culling).");
    c.input("in", PortType::CloudNormals, "points with outward normals");
    c.output("out", PortType::CloudNormals, "the points facing the viewpoint");
    c.reals("viewpoint_m", {0, 10, 1.5}, "where the viewer stands, in the cloud's frame").size(3).with_unit("m");
    c.real("min_cosine", 0.0, "keep when cos(normal, direction to the viewpoint) exceeds this").range(-1, 1);
    return c;
  }

  void configure(const Params& p) override {
    const auto& v = p.reals("viewpoint_m");
    viewpoint_ = Eigen::Vector3f(v[0], v[1], v[2]);
    min_cosine_ = static_cast<float>(p.real("min_cosine"));
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    PointCloud out;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const Eigen::Vector3f to_viewer = (viewpoint_ - cloud.points[i]).normalized();
      if (cloud.normals[i].dot(to_viewer) > min_cosine_) {
        out.points.push_back(cloud.points[i]);
        out.normals.push_back(cloud.normals[i]);
      }
    }
    context.set_output("out", Value::cloud_with_normals(std::move(out)));
  }

 private:
  Eigen::Vector3f viewpoint_;
  float min_cosine_ = 0;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(FacingViewpoint)
}  // namespace ladderflow
