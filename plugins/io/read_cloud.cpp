// io.read_cloud: reads a scan from a PCD (ascii, binary, binary_compressed)
// or PLY (ascii, binary little or big endian) file. x y z, and normals
// (normal_x ... or nx ...) when the file has all three, are read exactly
// whatever their stored type (float, double, integers); every other
// property and element is skipped. Points with a NaN or infinite
// coordinate are dropped and counted (organised scans mark missing returns
// that way). A file that cannot give exact points (a coordinate missing,
// a word in an ASCII row, a header declaring more than the file holds) is
// an error naming the file (see docs/cli.md, "Cloud files").
//
//   - id: read
//     type: io.read_cloud
//     params: {path: "${scene}"}
//
// out: cloud (sensor frame). dropped: integer (NaN points removed).
#include "cloud_file.hpp"
#include "file_nodes.hpp"

namespace ladderflow {
namespace {

struct Files {
  static constexpr const char* type = "io.read_cloud";
  static constexpr const char* doc = "Reads a point cloud from a PCD or PLY file; NaN points are dropped and counted.";
  static PointCloud read(const std::string& path, std::size_t& dropped) { return read_cloud_file(path, dropped); }
};

using ReadCloud = ReadCloudNode<Files>;

}  // namespace
LADDERFLOW_REGISTER_NODE(ReadCloud)
}  // namespace ladderflow
