// io.write_cloud: writes a cloud to PCD or PLY, atomically (temporary file,
// then rename), so an interrupted run never leaves a half-written file.
//
//   - id: save
//     type: io.write_cloud
//     params: {path: out/candidates.pcd, format: binary_compressed}
#include "cloud_file.hpp"
#include "file_nodes.hpp"

namespace ladderflow {
namespace {

struct Files {
  static constexpr const char* type = "io.write_cloud";
  static constexpr const char* doc = "Writes a cloud to a PCD or PLY file (by extension), atomically.";
  static void write(const std::string& path, const PointCloud& cloud, const std::string& format) {
    write_cloud_file(path, cloud, format);
  }
};

using WriteCloud = WriteCloudNode<Files>;

}  // namespace
LADDERFLOW_REGISTER_NODE(WriteCloud)
}  // namespace ladderflow
