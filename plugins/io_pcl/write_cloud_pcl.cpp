// io.write_cloud_pcl: io.write_cloud through PCL's writers
// (pcl::io::savePCDFile*, savePLYFileBinary), atomically: the same ports
// and parameters. PCL writes ASCII floats with 8 digits, which do not
// always read back as the same float; io.write_cloud's do.
//
//   - id: save
//     type: io.write_cloud_pcl
//     params: {path: out/candidates.pcd, format: binary_compressed}
#include "ladderflow/plugin.hpp"
#include "pcl_files.hpp"

namespace ladderflow {
namespace {

class WriteCloudPcl : public Node {
 public:
  static Contract contract() {
    Contract c("io.write_cloud_pcl", "io.write_cloud through PCL's PCD and PLY writers, atomically.");
    c.runs_every_pass();
    c.input("in", PortType::Cloud, "the cloud to write");
    c.output("count", PortType::Integer, "points written");
    c.string("path", std::nullopt, "the file to write (.pcd or .ply); {pass} is replaced by the pass number");
    c.string("format", std::string("binary"), "PCD encoding: binary, binary_compressed or ascii");
    return c;
  }

  void configure(const Params& params) override {
    path_ = params.string("path");
    format_ = params.string("format");
    if (format_ != "binary" && format_ != "binary_compressed" && format_ != "ascii")
      throw std::invalid_argument("format must be binary, binary_compressed or ascii, not '" + format_ + "'");
  }

  void process(ProcessContext& context) override {
    const auto& cloud = context.input<PointCloud>("in");
    std::string path = path_;
    const auto at = path.find("{pass}");
    if (at != std::string::npos) path.replace(at, 6, std::to_string(context.pass()));
    write_cloud_file_pcl(path, cloud, format_);
    context.output("count", static_cast<std::int64_t>(cloud.size()));
  }

 private:
  std::string path_, format_;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(WriteCloudPcl)
}  // namespace ladderflow
