#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "../support/test_support.hpp"

namespace fs = std::filesystem;
using namespace ladderflow;

namespace {
std::string read_graph(const std::string& path) {
  return "nodes:\n  - {id: read, type: io.read_cloud, params: {path: '" + path +
         "'}}\n  - {id: sink, type: testing.cloud_sink}\nedges: [read.out -> sink.in]\n"
         "outputs: {count: sink.count, dropped: read.dropped, centroid: sink.centroid, cloud: sink.cloud}\n";
}

std::string read_error(const std::string& path) {
  try {
    test::run_yaml(read_graph(path));
  } catch (const RunError& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

class CloudRoundTrip : public ::testing::TestWithParam<std::pair<const char*, const char*>> {};

TEST_P(CloudRoundTrip, WrittenCloudReadsBackTheSame) {
  const auto [file, format] = GetParam();
  const std::string dir = test::temporary_dir(std::string("roundtrip_") + format);
  const std::string path = dir + "/" + file;
  const auto written = test::run_yaml(R"(nodes:
  - {id: source, type: testing.synthetic_cloud, params: {count: 2500, shape: sphere, center_m: [1, 2, 3], seed: 9}}
  - {id: save, type: io.write_cloud, params: {path: ")" + path + R"(", format: )" + format + R"(}}
  - {id: sink, type: testing.cloud_sink}
edges: [source.out -> save.in, source.out -> sink.in]
outputs: {centroid: sink.centroid, count: save.count}
)");
  EXPECT_EQ(written.output("count").get<std::int64_t>(), 2500);
  const auto read = test::run_yaml(read_graph(path));
  EXPECT_EQ(read.output("count").get<std::int64_t>(), 2500);
  EXPECT_EQ(read.output("dropped").get<std::int64_t>(), 0);
  const double tolerance = std::string(format) == "ascii" ? 1e-6 : 1e-9;
  EXPECT_TRUE(read.output("centroid").get<Pose>().matrix.isApprox(written.output("centroid").get<Pose>().matrix, tolerance));
}

INSTANTIATE_TEST_SUITE_P(Formats, CloudRoundTrip,
                         ::testing::Values(std::make_pair("c.pcd", "binary"), std::make_pair("c.pcd", "binary_compressed"),
                                           std::make_pair("c.pcd", "ascii"), std::make_pair("c.ply", "binary")),
                         [](const auto& info) {
                           return std::string(info.param.second) + (std::string(info.param.first) == "c.ply" ? "_ply" : "_pcd");
                         });

TEST(ReadCloud, DropsAndCountsNaNPoints) {
  const std::string dir = test::temporary_dir("nan");
  std::ofstream(dir + "/n.pcd") << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4\nHEIGHT 1\n"
                                   "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n1 2 3\nnan nan nan\n4 5 6\n7 nan 9\n";
  const auto run = test::run_yaml(read_graph(dir + "/n.pcd"));
  EXPECT_EQ(run.output("count").get<std::int64_t>(), 2);
  EXPECT_EQ(run.output("dropped").get<std::int64_t>(), 2);
  EXPECT_EQ(run.result.passes[0].runs[0].notes, (std::vector<std::string>{"dropped 2 NaN points"}));
}

TEST(ReadCloud, MissingFileNamesIt) {
  EXPECT_EQ(read_error("/nonexistent/scan.pcd"),
            "inline.yaml: node 'read' (io.read_cloud) failed in pass 1: /nonexistent/scan.pcd: no such file");
}

TEST(ReadCloud, MalformedFileNamesIt) {
  const std::string dir = test::temporary_dir("malformed");
  std::ofstream(dir + "/bad.pcd") << "this is not a point cloud\n";
  EXPECT_NE(read_error(dir + "/bad.pcd").find(dir + "/bad.pcd: malformed pcd file: not a PCD header (unexpected 'this')"), std::string::npos);
  std::ofstream(dir + "/bad.ply") << "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n1\n";
  EXPECT_NE(read_error(dir + "/bad.ply").find(dir + "/bad.ply: "), std::string::npos);
  std::ofstream(dir + "/scan.xyz") << "1 2 3\n";
  EXPECT_NE(read_error(dir + "/scan.xyz").find("unsupported cloud format '.xyz' (expected .pcd or .ply)"), std::string::npos);
  EXPECT_NE(read_error(dir).find(dir + ": not a regular file"), std::string::npos);
}

TEST(ReadCloud, TruncatedBinaryFileIsAnError) {
  const std::string dir = test::temporary_dir("truncated");
  std::ofstream out(dir + "/t.pcd", std::ios::binary);
  out << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 100\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
         "POINTS 100\nDATA binary\n";
  const float some[6] = {1, 2, 3, 4, 5, 6};
  out.write(reinterpret_cast<const char*>(some), sizeof(some));
  out.close();
  EXPECT_NE(read_error(dir + "/t.pcd").find(dir + "/t.pcd: malformed pcd file: the file is truncated: its header declares 100 points (1200 bytes) but 24 bytes follow it"), std::string::npos) << read_error(dir + "/t.pcd");
}

TEST(ReadCloud, ReadsPclTestScans) {
  const std::string dir = test::shared_dir() + "/data/pcl";
  LADDERFLOW_REQUIRE_SHARED(dir + "/milk_cartoon_all_small_clorox.pcd");
  // binary_compressed, organised 640 x 480 with NaN for missing returns.
  const auto scene = test::run_yaml(read_graph(dir + "/milk_cartoon_all_small_clorox.pcd"));
  const auto count = scene.output("count").get<std::int64_t>();
  const auto dropped = scene.output("dropped").get<std::int64_t>();
  EXPECT_EQ(count + dropped, 307200);
  EXPECT_GT(count, 100000);
  // ascii with normals: kept as a cloud with normals.
  const auto bunny = test::run_yaml(read_graph(dir + "/bun0.pcd"));
  EXPECT_EQ(bunny.output("count").get<std::int64_t>(), 397);
  EXPECT_EQ(bunny.output("cloud").type(), PortType::CloudNormals);
  const auto milk = test::run_yaml(read_graph(dir + "/milk.pcd"));
  EXPECT_EQ(milk.output("count").get<std::int64_t>(), 13704);
}

TEST(WriteCloud, MissingFolderIsAnErrorAndLeavesNothing) {
  const std::string dir = test::temporary_dir("write_missing");
  try {
    test::run_yaml("nodes:\n  - {id: s, type: testing.synthetic_cloud}\n  - {id: w, type: io.write_cloud, params: {path: '" +
                   dir + "/no/such/c.pcd'}}\nedges: [s.out -> w.in]\n");
    FAIL();
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find(dir + "/no/such/c.pcd: the folder " + dir + "/no/such does not exist"),
              std::string::npos)
        << e.what();
  }
  EXPECT_TRUE(fs::is_empty(dir));
}
