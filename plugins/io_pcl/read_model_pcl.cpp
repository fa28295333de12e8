// io.read_model_pcl: io.read_model through PCL's readers (STL by its VTK
// bridge, PLY and OBJ by PCL's own), for comparison and as a fallback: the
// same ports, parameters, sampling and symmetries. Loading it loads VTK
// (some 30 libraries); io.read_model does not.
//
//   - id: model
//     type: io.read_model_pcl
//     params: {path: "${model}", points: 20000, seed: 1}
#include "ladderflow/plugin.hpp"
#include "pcl_files.hpp"

namespace ladderflow {
namespace {

class ReadModelPcl : public Node {
 public:
  static Contract contract() {
    Contract c("io.read_model_pcl", "io.read_model through PCL's STL (VTK), PLY and OBJ readers.");
    c.output("model", PortType::Model, "the model with its symmetries (for scoring)");
    c.output("cloud", PortType::CloudNormals, "the model's points with outward normals (the mesh's, or estimated for a cloud without them)");
    c.string("path", std::nullopt, "STL, PLY, OBJ or PCD file, in metres, in the model frame");
    c.integer("points", 20000, "points sampled from a mesh").range(10, 1e8);
    c.string("symmetry", std::string("half_turn_z"), "half_turn_z (identity and a half turn about z) or none");
    c.integer("seed", 1, "random seed of the sampling").range(0, 4294967295.0);
    return c;
  }

  void configure(const Params& p) override {
    path_ = p.string("path");
    points_ = static_cast<std::size_t>(p.integer("points"));
    seed_ = static_cast<std::uint64_t>(p.integer("seed"));
    symmetry_ = p.string("symmetry");
    if (symmetry_ != "half_turn_z" && symmetry_ != "none")
      throw std::invalid_argument("symmetry must be half_turn_z or none, not '" + symmetry_ + "'");
  }

  void process(ProcessContext& context) override {
    Model model;
    model.name = path_;
    std::string how;
    model.cloud = read_model_points_pcl(path_, points_, seed_, how);
    context.note(how);
    if (symmetry_ == "half_turn_z") {
      Eigen::Matrix4d half = Eigen::Matrix4d::Identity();
      half(0, 0) = -1;
      half(1, 1) = -1;
      model.symmetries.push_back(half);
    }
    context.set_output("cloud", Value::cloud_with_normals(model.cloud));
    context.output("model", std::move(model));
  }

 private:
  std::string path_, symmetry_;
  std::size_t points_ = 20000;
  std::uint64_t seed_ = 1;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(ReadModelPcl)
}  // namespace ladderflow
