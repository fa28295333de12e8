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
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class ReadCloud : public Node {
 public:
  static Contract contract() {
    Contract c("io.read_cloud", "Reads a point cloud from a PCD or PLY file; NaN points are dropped and counted.");
    c.output("out", PortType::Cloud, "the points, in the file's frame");
    c.output("dropped", PortType::Integer, "points dropped for a NaN or infinite coordinate");
    c.string("path", std::nullopt, "the PCD or PLY file");
    return c;
  }

  void configure(const Params& params) override { path_ = params.string("path"); }

  void process(ProcessContext& context) override {
    std::size_t dropped = 0;
    PointCloud cloud = read_cloud_file(path_, dropped);
    if (dropped) context.note("dropped " + std::to_string(dropped) + " NaN points");
    context.output("out", std::move(cloud));
    context.output("dropped", static_cast<std::int64_t>(dropped));
  }

 private:
  std::string path_;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(ReadCloud)
}  // namespace ladderflow
