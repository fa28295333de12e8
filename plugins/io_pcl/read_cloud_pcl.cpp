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
#include "ladderflow/plugin.hpp"
#include "pcl_files.hpp"

namespace ladderflow {
namespace {

class ReadCloudPcl : public Node {
 public:
  static Contract contract() {
    Contract c("io.read_cloud_pcl", "io.read_cloud through PCL's PCD and PLY readers; NaN points are dropped and counted.");
    c.output("out", PortType::Cloud, "the points, in the file's frame");
    c.output("dropped", PortType::Integer, "points dropped for a NaN or infinite coordinate");
    c.string("path", std::nullopt, "the PCD or PLY file");
    return c;
  }

  void configure(const Params& params) override { path_ = params.string("path"); }

  void process(ProcessContext& context) override {
    std::size_t dropped = 0;
    PointCloud cloud = read_cloud_file_pcl(path_, dropped);
    if (dropped) context.note("dropped " + std::to_string(dropped) + " NaN points");
    context.output("out", std::move(cloud));
    context.output("dropped", static_cast<std::int64_t>(dropped));
  }

 private:
  std::string path_;
};

}  // namespace
LADDERFLOW_REGISTER_NODE(ReadCloudPcl)
}  // namespace ladderflow
