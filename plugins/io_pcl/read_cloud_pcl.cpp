// io.read_cloud_pcl: io.read_cloud through PCL's readers (pcl::PCDReader,
// pcl::PLYReader), for comparison and as a fallback: the same ports,
// parameters and errors. Files PCL 1.13 would crash on or misread are
// refused first (see pcl_files.hpp); io.read_cloud is the faster and the
// one that reads every layout.
//
//   - id: read
//     type: io.read_cloud_pcl
//     params: {path: "${scene}"}
//
// out: cloud (sensor frame). dropped: integer (NaN points removed).
#include "pcl_files.hpp"
#include "../io/file_nodes.hpp"

namespace ladderflow {
namespace {

struct Files {
  static constexpr const char* type = "io.read_cloud_pcl";
  static constexpr const char* doc = "io.read_cloud through PCL's PCD and PLY readers; NaN points are dropped and counted.";
  static PointCloud read(const std::string& path, std::size_t& dropped) { return read_cloud_file_pcl(path, dropped); }
};

using ReadCloudPcl = ReadCloudNode<Files>;

}  // namespace
LADDERFLOW_REGISTER_NODE(ReadCloudPcl)
}  // namespace ladderflow
