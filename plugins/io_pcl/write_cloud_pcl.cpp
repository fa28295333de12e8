// io.write_cloud_pcl: io.write_cloud through PCL's writers
// (pcl::io::savePCDFile*, savePLYFileBinary), atomically: the same ports
// and parameters. PCL writes ASCII floats with 8 digits, which do not
// always read back as the same float; io.write_cloud's do.
//
//   - id: save
//     type: io.write_cloud_pcl
//     params: {path: out/candidates.pcd, format: binary_compressed}
#include "pcl_files.hpp"
#include "../io/file_nodes.hpp"

namespace ladderflow {
namespace {

struct Files {
  static constexpr const char* type = "io.write_cloud_pcl";
  static constexpr const char* doc = "io.write_cloud through PCL's PCD and PLY writers, atomically.";
  static void write(const std::string& path, const PointCloud& cloud, const std::string& format) {
    write_cloud_file_pcl(path, cloud, format);
  }
};

using WriteCloudPcl = WriteCloudNode<Files>;

}  // namespace
LADDERFLOW_REGISTER_NODE(WriteCloudPcl)
}  // namespace ladderflow
