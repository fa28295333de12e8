// testing.cloud_sink: the in-memory sink of graph tests. It keeps what it
// received (readable from the run's outputs in every pass) and summarises
// it, so a test asserts on counts and centroids without writing files.
//
//   - id: sink
//     type: testing.cloud_sink
//   outputs: {count: sink.count}
#include "ladderflow/plugin.hpp"

namespace ladderflow {
namespace {

class CloudSink : public Node {
 public:
  static Contract contract() {
    Contract c("testing.cloud_sink", "Keeps the cloud it receives and reports its size and centroid.");
    c.input("in", PortType::Cloud, "the cloud");
    c.output("cloud", PortType::Cloud, "the same cloud");
    c.output("count", PortType::Integer, "its number of points");
    c.output("centroid", PortType::Pose, "a pose whose translation is the centroid (identity if empty)");
    return c;
  }

  void process(ProcessContext& context) override {
    const Value& in = context.input_value("in");
    const auto& cloud = in.get<PointCloud>();
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const auto& p : cloud.points) sum += p.cast<double>();
    Pose centroid;
    if (cloud.size()) centroid.matrix.topRightCorner<3, 1>() = sum / static_cast<double>(cloud.size());
    context.set_output("cloud", in);
    context.output("count", static_cast<std::int64_t>(cloud.size()));
    context.output("centroid", centroid);
  }
};

}  // namespace
LADDERFLOW_REGISTER_NODE(CloudSink)
}  // namespace ladderflow
