// io.read_model_pcl: io.read_model through PCL's readers (STL by its VTK
// bridge, PLY and OBJ by PCL's own), for comparison and as a fallback: the
// same ports, parameters, sampling and symmetries. Loading it loads VTK
// (some 30 libraries); io.read_model does not.
//
//   - id: model
//     type: io.read_model_pcl
//     params: {path: "${model}", points: 20000, seed: 1}
#include "pcl_files.hpp"
#include "../io/file_nodes.hpp"

namespace ladderflow {
namespace {

struct Files {
  static constexpr const char* type = "io.read_model_pcl";
  static constexpr const char* doc = "io.read_model through PCL's STL (VTK), PLY and OBJ readers.";
  static PointCloud read(const std::string& path, std::size_t points, std::uint64_t seed, std::string& how) {
    return read_model_points_pcl(path, points, seed, how);
  }
};

using ReadModelPcl = ReadModelNode<Files>;

}  // namespace
LADDERFLOW_REGISTER_NODE(ReadModelPcl)
}  // namespace ladderflow
