// Files found by the fuzz targets (fuzz/) to crash or exhaust the readers
// of io.read_cloud and io.read_model, each reduced to what triggers it, and
// a PLY model with double coordinates. Each must be an error that names
// the file and says what is wrong.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>

#include "../support/test_support.hpp"
#include "ladderflow/single_node.hpp"

using namespace ladderflow;

namespace {

class ReaderRegression : public ::testing::Test {
 protected:
  std::string dir_ = test::temporary_dir(std::string("reader_regressions_") +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());

  std::string write(const std::string& name, const std::string& bytes) {
    std::ofstream(dir_ + "/" + name, std::ios::binary) << bytes;
    return dir_ + "/" + name;
  }

  // The message of the error reading `path` as `type` ("io.read_cloud" or
  // "io.read_model"), or "read" when it was read.
  static std::string error_of(const std::string& type, const std::string& path) {
    Params params;
    params.set("path", path);
    try {
      run_single_node(test::registry(), type, params, {});
    } catch (const std::exception& e) {
      return e.what();
    }
    return "read";
  }
};

std::string u32(std::uint32_t value) { return std::string(reinterpret_cast<const char*>(&value), 4); }

std::string pcd_header(const std::string& count, int points, const std::string& data) {
  return "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT " + count + "\nWIDTH " + std::to_string(points) +
         "\nHEIGHT 1\nPOINTS " + std::to_string(points) + "\nDATA " + data + "\n";
}

}  // namespace

// PCL read the fields at the header's offsets past the end of the unpacked
// data (heap-buffer-overflow in PCDReader::readBodyBinary).
TEST_F(ReaderRegression, CompressedPcdWhoseBodyIsSmallerThanItsHeaderSays) {
  std::string raw(4 * 12, '\0');  // 4 points of x y z
  std::string packed;
  for (std::size_t at = 0; at < raw.size(); at += 32) packed += char(std::min<std::size_t>(32, raw.size() - at) - 1) + raw.substr(at, 32);
  const auto path = write("count2.pcd", pcd_header("1 2 1", 4, "binary_compressed") + u32(packed.size()) + u32(raw.size()) + packed);
  EXPECT_EQ(error_of("io.read_cloud", path), path + ": malformed pcd file: the compressed body unpacks to 48 bytes, not the 64 "
                                                    "that the header's 4 points take");
}

// PCL allocated the unpacked size a 100-byte file declares (out of memory).
TEST_F(ReaderRegression, CompressedPcdClaimingMoreThanLzfCanUnpack) {
  const auto path = write("claims.pcd", pcd_header("1 1 1", 1000000, "binary_compressed") + u32(8) + u32(12000000) + std::string(8, '\0'));
  EXPECT_EQ(error_of("io.read_cloud", path),
            path + ": malformed pcd file: the compressed body claims to unpack 8 bytes into 12000000, more than LZF can");
  const auto lying = write("lying.pcd", pcd_header("1 1 1", 4, "binary_compressed") + u32(99) + u32(48) + std::string(8, '\0'));
  EXPECT_EQ(error_of("io.read_cloud", lying),
            lying + ": malformed pcd file: the file is truncated: its compressed body declares 99 bytes but 8 follow it");
}

// PCL's header parser took each of these and then crashed (SEGV in
// PCDReader::read or readBodyBinary, a use after free, a std::string of
// 2^63 bytes) instead of refusing the file.
TEST_F(ReaderRegression, PcdHeadersPclMisreads) {
  const std::string body(4 * 12, '\0');
  const std::string fields = "FIELDS x y z\n";
  const std::string rest = "COUNT 1 1 1\nWIDTH 4\nHEIGHT 1\nPOINTS 4\nDATA binary\n";
  for (const auto& [header, problem] : std::vector<std::pair<std::string, std::string>>{
           {fields + "SIZE 2 4 4\nTYPE F F F\n" + rest, "field 'x' has TYPE F and SIZE 2, which PCD has not"},
           {fields + "SIZE 4 4 4\nTYPE IF F F\n" + rest, "field 'x' has TYPE IF and SIZE 4, which PCD has not"},
           {fields + "SIZE 4 4 4\nTYPE F F F\nCOUNT 0 1 1\nWIDTH 4\nHEIGHT 1\nPOINTS 4\nDATA binary\n",
            "field 'x' has a COUNT that is not a whole number from 1 to 100000"},
           {fields + "SIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4T 1\nHEIGHT 1\nPOINTS 4\nDATA binary\n",
            "the PCD header's WIDTH is not one whole number"},
           {fields + "SIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4\nHEIGHT 2\nPOINTS 4\nDATA binary\n",
            "the PCD header's WIDTH 4 times HEIGHT 2 is not its POINTS 4"},
           {"SIZE 4 4 4\n" + fields + "TYPE F F F\n" + rest, "line 1 of the header: SIZE before FIELDS"},
           {fields + "SIZE 4 4 4\nTYPE F F F\n FIELDS x\n" + rest, "line 4 of the header: it begins with a space"},
           {fields + "SIZE 4 4 4\nTYPE F F F\n\x01\n" + rest, "line 4 of the header: it holds a control character"},
           {fields + fields + "SIZE 4 4 4\nTYPE F F F\n" + rest, "line 2 of the header: FIELDS a second time"}}) {
    const auto path = write("header.pcd", header + body);
    EXPECT_EQ(error_of("io.read_cloud", path), path + ": malformed pcd file: " + problem);
  }
}

// An element of no properties and a count of 10^18: counted through one by
// one (a hang, libFuzzer's timeout).
TEST_F(ReaderRegression, PlyElementWithoutPropertiesAndAHugeCount) {
  const auto path = write("empty_element.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty float x\n"
                                               "property float y\nproperty float z\nelement face 1000000000000000000\n"
                                               "end_header\n" + std::string(12, '\0'));
  EXPECT_EQ(error_of("io.read_cloud", path),
            path + ": malformed ply file: element 'face' declares 1000000000000000000 items but no properties");
}

// An ASCII list length of 2e58 was cast to long long (undefined behaviour,
// UBSan in the fuzz target) before its check.
TEST_F(ReaderRegression, PlyAsciiListLengthBeyondAnyCount) {
  const auto path = write("long_list.ply", "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int vertex_indices\n"
                                           "element vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
                                           "end_header\n22222222222222222222222222222222222222222222222222222222222 1 2 3\n0 0 0\n");
  EXPECT_EQ(error_of("io.read_cloud", path),
            path + ": malformed ply file: line 10 (face 1 of 1): list 'vertex_indices' has a length that is not a whole number");
}

// Two 'x' columns were read as one of twice the length, and the points
// were then read past the end of 'y' (heap-buffer-overflow).
TEST_F(ReaderRegression, PlyPropertyDeclaredTwice) {
  std::string body;
  for (int i = 0; i < 3 * 4; ++i) body += std::string(4, '\0');
  const auto path = write("twice.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\n"
                                       "property float y\nproperty float x\nproperty float z\nend_header\n" + body);
  EXPECT_EQ(error_of("io.read_cloud", path), path + ": malformed ply file: line 6: property 'x' is declared twice in element 'vertex'");
}

// VTK's reader allocated 69 million triangles for a 284-byte file.
TEST_F(ReaderRegression, BinaryStlDeclaringMoreTrianglesThanItHolds) {
  const auto path = write("huge.stl", std::string(80, ' ') + u32(0x04202020) + std::string(200, '\0'));
  EXPECT_EQ(error_of("io.read_model", path), path + ": the file is truncated: its header declares 69214240 triangles "
                                                    "(3460712084 bytes) but it has 284 bytes");
  // "solid" and text, but a control character: VTK reads it as binary.
  const auto solid = write("solid.stl", "solid seed\n  facet normal 0 0 1\n    outer loop\n      ver\x06\x06tex 0 0 0\n" +
                                            std::string(80, '\x06') + "\n");
  EXPECT_NE(error_of("io.read_model", solid).find(solid + ": the file is truncated: its header declares "), std::string::npos)
      << error_of("io.read_model", solid);
  const auto tiny = write("tiny.stl", "\x01\x02");
  EXPECT_EQ(error_of("io.read_model", tiny), tiny + ": malformed STL file (2 bytes, less than a binary STL's header)");
}

// PCL's OBJ reader read past a short 'v' line (SEGV in boost's number
// parser) and threw std::length_error on a face of one vertex.
TEST_F(ReaderRegression, ObjShortVertexAndFaceLines) {
  const auto short_vertex = write("short_v.obj", "v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_EQ(error_of("io.read_model", short_vertex), short_vertex + ": line 2: a vertex needs three numbers, x y z");
  const auto word = write("word.obj", "v 0 zero 0\n");
  EXPECT_EQ(error_of("io.read_model", word), word + ": line 1: a vertex needs three numbers, x y z ('zero' is none)");
  const auto short_face = write("short_f.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nw 0 0 0\nf 1\n ");
  EXPECT_EQ(error_of("io.read_model", short_face), short_face + ": malformed OBJ file, or one without faces");
  const auto missing = write("missing.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n");
  EXPECT_EQ(error_of("io.read_model", missing), missing + ": a face refers to vertex 7 of 3");
  const auto zero = write("zero.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n");
  EXPECT_EQ(error_of("io.read_model", zero), zero + ": line 4: a face refers to vertex 0, which the file does not have");
}

TEST_F(ReaderRegression, ObjFacesWithTextureAndNormalIndicesAndNegativeIndices) {
  const auto path = write("square.obj", "o square\nv 0 0 0\nv 2 0 0\nv 2 0 2\nv 0 0 2\nvn 0 -1 0\nvt 0 0\n"
                                        "f 1/1/1 2/1/1 3/1/1\nf -4//1 -2//1 -1//1\n");
  Params params;
  params.set("path", path);
  params.set("points", std::int64_t{500});
  const Model model = run_single_node(test::registry(), "io.read_model", params, {}).at("model").get<Model>();
  ASSERT_EQ(model.cloud.size(), 500u);
  float top = 0, right = 0;
  for (const auto& p : model.cloud.points) top = std::max(top, p.z()), right = std::max(right, p.x());
  EXPECT_NEAR(top, 2.0f, 0.1f);  // both triangles sampled: the whole 2 m square
  EXPECT_NEAR(right, 2.0f, 0.1f);
}

// pcl::fromPCLPointCloud2 left double vertices at 0: every face had no
// area and the model was refused (or, mixed with float fields, flattened).
TEST_F(ReaderRegression, PlyModelWithDoubleCoordinates) {
  const double vertices[4][3] = {{0, 0, 0}, {1.5, 0, 0}, {0, 0.5, 0}, {0, 0, 3}};
  const int faces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  const std::string header = "element vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
                             "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
  std::string ascii = "ply\nformat ascii 1.0\n" + header, binary = "ply\nformat binary_little_endian 1.0\n" + header;
  for (const auto& v : vertices) {
    ascii += std::to_string(v[0]) + " " + std::to_string(v[1]) + " " + std::to_string(v[2]) + "\n";
    binary += std::string(reinterpret_cast<const char*>(v), sizeof v);
  }
  for (const auto& f : faces) {
    ascii += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) + "\n";
    binary += std::string(1, '\3') + std::string(reinterpret_cast<const char*>(f), sizeof f);
  }
  for (const auto& [name, bytes] : {std::pair{"ascii.ply", ascii}, std::pair{"binary.ply", binary}}) {
    Params params;
    params.set("path", write(name, bytes));
    params.set("points", std::int64_t{2000});
    const Model model = run_single_node(test::registry(), "io.read_model", params, {}).at("model").get<Model>();
    ASSERT_EQ(model.cloud.size(), 2000u) << name;
    // Sampled over the whole tetrahedron: out to its corners, never past.
    Eigen::Vector3f lowest = model.cloud.points[0], highest = lowest;
    for (const auto& p : model.cloud.points) highest = highest.cwiseMax(p), lowest = lowest.cwiseMin(p);
    EXPECT_GT(lowest.minCoeff(), -1e-4f) << name;
    EXPECT_TRUE((highest.array() <= Eigen::Array3f(1.5f, 0.5f, 3.0f) + 1e-4f).all()) << name << highest.transpose();
    EXPECT_TRUE((highest.array() > Eigen::Array3f(1.2f, 0.4f, 2.4f)).all()) << name << highest.transpose();
  }
}

// Hostile files (tests/hostile/) that made the rewritten readers read or
// write out of bounds or allocate without bound (AddressSanitizer, through
// the fuzz targets fuzz_ply and fuzz_pcd).

// A second vertex element was read into the first one's columns (and past
// the end of its property list): heap-buffer-overflow in read_ascii, and
// columns of unequal length read past their end (read_ply_points).
TEST_F(ReaderRegression, PlyWithASecondVertexElement) {
  const std::string path = test::source_dir() + "/tests/hostile/two_vertex_elements.ply";
  const std::string message = path + ": malformed ply file: line 7: element 'vertex' is declared twice";
  EXPECT_EQ(error_of("io.read_model", path), message);
  EXPECT_EQ(error_of("io.read_cloud", path), message);
}

// An ASCII row of more values than the reader keeps names for (100000):
// the fields after the cap were placed past the end of the row's tables
// (heap-buffer-overflow in ascii_body).
TEST_F(ReaderRegression, AsciiPcdWithMoreThan100000ValuesAPoint) {
  const std::string path = test::source_dir() + "/tests/hostile/ascii_row_of_100003_values.pcd";
  EXPECT_EQ(error_of("io.read_cloud", path),
            path + ": malformed pcd file: the header declares 100003 values a point, more than the 100000 an ASCII row may have");
}

// An ASCII body of one row whose header declares 10^14 points: the reader
// reserved room for all of them first (1.2 petabytes: std::bad_alloc,
// without the file's name).
TEST_F(ReaderRegression, AsciiPcdDeclaringFarMorePointsThanItHolds) {
  const std::string path = test::source_dir() + "/tests/hostile/ascii_declares_1e14_points.pcd";
  const std::string message =
      path + ": malformed pcd file: the file is truncated: it ends after 1 of the 99999999999999 points its header declares";
  EXPECT_EQ(error_of("io.read_cloud", path), message);
  EXPECT_EQ(error_of("io.read_model", path), message);
}

// A model of bare points 2.6e38 m out (a fuzz_pcd input): the k-d tree of
// its normal estimation overflowed its extents and recursed until the
// stack ran out.
TEST_F(ReaderRegression, AModelOfPointsNearFloatsLimit) {
  const std::string path = test::source_dir() + "/tests/hostile/model_coordinates_2e38.pcd";
  EXPECT_EQ(error_of("io.read_model", path),
            path + ": the model's points reach 2.62e+38 m from the origin (more than 1e9 m): not a model in metres");
}
