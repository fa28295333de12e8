// io.read_model: the ladder model. A CAD mesh (STL, PLY with faces, OBJ)
// is sampled to points, uniformly by area and seeded, as the paper did
// with CloudCompare; a point cloud (PCD, PLY without faces) is used as it
// is. The model declares its symmetries, which travel with it into
// scoring: by default the identity and the half turn about its z axis (a
// straight ladder with rungs midway in its rails looks the same turned
// round).
//
//   - id: model
//     type: io.read_model
//     params: {path: "${model}", points: 20000, seed: 1}
#include "mesh_file.hpp"
#include "file_nodes.hpp"

namespace ladderflow {
namespace {

struct Files {
  static constexpr const char* type = "io.read_model";
  static constexpr const char* doc = "Reads a model: a CAD mesh (STL, PLY, OBJ) sampled to points, or a point cloud (PCD, PLY).";
  static PointCloud read(const std::string& path, std::size_t points, std::uint64_t seed, std::string& how) {
    return read_model_points(path, points, seed, how);
  }
};

using ReadModel = ReadModelNode<Files>;

}  // namespace
LADDERFLOW_REGISTER_NODE(ReadModel)
}  // namespace ladderflow
