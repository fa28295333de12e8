// PCD files with coordinates of every datatype among other fields, in
// every encoding, read through io.read_cloud and the same through PCL's
// PCDReader (io.read_cloud_pcl), and the ASCII bodies PCL's PCDReader
// reads as zeros without a word.
#include <gtest/gtest.h>

#include <map>

#include "cloud_file_bytes.hpp"
#include "ladderflow/single_node.hpp"

using namespace ladderflow;
using namespace ladderflow::test;

namespace {

struct PcdField {
  std::string name, type;  // PCD TYPE letter and SIZE, "F8", "I2", "U1"
  std::vector<double> values;
};

std::string ply_type_of(const std::string& pcd) {
  static const std::map<std::string, std::string> names = {{"F4", "float"}, {"F8", "double"}, {"I1", "char"}, {"I2", "short"},
                                                           {"I4", "int"},   {"U1", "uchar"},  {"U2", "ushort"}, {"U4", "uint"}};
  return names.at(pcd);
}

// LZF as literal runs only (a control byte n < 32 followed by n + 1 bytes):
// valid input for PCL's decompressor without a compressor in the test.
std::string lzf_literals(const std::string& raw) {
  std::string out;
  for (std::size_t at = 0; at < raw.size(); at += 32) {
    const std::size_t n = std::min<std::size_t>(32, raw.size() - at);
    out += static_cast<char>(n - 1);
    out += raw.substr(at, n);
  }
  return out;
}

std::string pcd(const std::string& data, const std::vector<PcdField>& fields) {
  std::string names, sizes, types, counts;
  for (const auto& f : fields) {
    names += " " + f.name;
    sizes += std::string(" ") + f.type[1];
    types += std::string(" ") + f.type[0];
    counts += " 1";
  }
  const std::size_t n = fields[0].values.size();
  std::string out = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS" + names + "\nSIZE" + sizes + "\nTYPE" + types +
                    "\nCOUNT" + counts + "\nWIDTH " + std::to_string(n) + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " +
                    std::to_string(n) + "\nDATA " + data + "\n";
  std::string body;
  for (std::size_t i = 0; i < n && data != "binary_compressed"; ++i) {
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const std::string type = ply_type_of(fields[k].type);
      if (data == "ascii") body += (k ? " " : "") + ascii(type, fields[k].values[i]);
      else body += binary(type, fields[k].values[i], false);
    }
    if (data == "ascii") body += "\n";
  }
  if (data == "binary_compressed") {
    std::string raw;  // field after field, not point after point
    for (const auto& f : fields)
      for (double v : f.values) raw += binary(ply_type_of(f.type), v, false);
    const std::string packed = lzf_literals(raw);
    body = binary("uint", static_cast<double>(packed.size()), false) + binary("uint", static_cast<double>(raw.size()), false) + packed;
  }
  return out + body;
}

}  // namespace

class PcdFormats : public ::testing::TestWithParam<const char*> {
 protected:
  std::string dir_ = test::temporary_dir(std::string("pcd_") + GetParam() + "_" + own_name());
  std::string data_ = GetParam();
  std::string file(const std::string& name, const std::string& bytes) { return write(dir_, name, bytes); }
};

TEST_P(PcdFormats, DoubleCoordinatesAmongOtherFields) {
  const PointCloud cloud = read(file("d.pcd", pcd(data_, {{"rgb", "U4", constant(16711935)}, {"intensity", "F4", constant(0.5)},
                                                          {"x", "F8", kX}, {"y", "F8", kY}, {"z", "F8", kZ},
                                                          {"normal_x", "F4", kNx}, {"normal_y", "F4", kNy}, {"normal_z", "F4", kNz},
                                                          {"curvature", "F4", constant(0.01)}})));
  expect_points(cloud, kX, kY, kZ);
  ASSERT_TRUE(cloud.has_normals());
  EXPECT_EQ(cloud.normals[3], Eigen::Vector3f(0.6f, 0.8f, 0.f));
}

TEST_P(PcdFormats, FloatAndIntegerCoordinates) {
  expect_points(read(file("f.pcd", pcd(data_, {{"x", "F4", kX}, {"y", "F4", kY}, {"z", "F4", kZ}}))), kX, kY, kZ);
  const std::vector<double> a = {1, -70000, 5, 123456, -1}, b = {-3, 32000, -1, 0, -32768}, c = {200, 0, 7, 255, 1};
  expect_points(read(file("i.pcd", pcd(data_, {{"x", "I4", a}, {"y", "I2", b}, {"z", "U1", c}}))), a, b, c);
  const std::vector<double> d = {-128, 127, 0, 5, -5}, e = {65535, 0, 1, 2, 3}, f = {4000000000.0, 0, 1, 2, 3};
  expect_points(read(file("j.pcd", pcd(data_, {{"x", "I1", d}, {"y", "U2", e}, {"z", "U4", f}}))), d, e, f);
}

TEST_P(PcdFormats, MissingCoordinateIsAnErrorNamingTheFile) {
  expect_error(file("no_z.pcd", pcd(data_, {{"x", "F4", kX}, {"y", "F4", kY}, {"intensity", "F4", kZ}})),
               "the file has no 'z' coordinate (its fields: x y intensity)");
}

TEST_P(PcdFormats, PclReadsTheSamePoints) {
  const std::vector<double> a = {1, -70000, 5, 123456, -1}, b = {-3, 32000, -1, 0, -32768}, c = {200, 0, 7, 255, 1};
  const std::vector<std::string> files = {
      file("d.pcd", pcd(data_, {{"rgb", "U4", constant(16711935)}, {"x", "F8", kX}, {"y", "F8", kY}, {"z", "F8", kZ},
                                {"normal_x", "F4", kNx}, {"normal_y", "F4", kNy}, {"normal_z", "F4", kNz}, {"curvature", "F4", constant(0.01)}})),
      file("f.pcd", pcd(data_, {{"intensity", "F4", constant(0.5)}, {"x", "F4", kX}, {"y", "F4", kY}, {"z", "F4", kZ}})),
      file("i.pcd", pcd(data_, {{"x", "I4", a}, {"y", "I2", b}, {"z", "U1", c}}))};
  for (const auto& path : files) {
    Params params;
    params.set("path", path);
    const PointCloud by_pcl = run_single_node(test::registry(), "io.read_cloud_pcl", params).at("out").get<PointCloud>();
    const PointCloud own = read(path);
    ASSERT_EQ(by_pcl.size(), own.size()) << path;
    ASSERT_EQ(by_pcl.has_normals(), own.has_normals()) << path;
    for (std::size_t i = 0; i < own.size(); ++i) {
      EXPECT_EQ(by_pcl.points[i], own.points[i]) << path << " point " << i;
      if (own.has_normals()) {
        EXPECT_EQ(by_pcl.normals[i], own.normals[i]) << path << " normal " << i;
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Encodings, PcdFormats, ::testing::Values("ascii", "binary", "binary_compressed"));

TEST(AsciiPcd, WordsShortRowsAndMissingRowsAreErrorsWithTheLine) {
  const std::string dir = test::temporary_dir("ascii_pcd_errors");
  const std::string header = "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 3\nHEIGHT 1\n"
                             "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 3\nDATA ascii\n";
  expect_error(write(dir, "words.pcd", header + "1 2 3\nfoo bar baz\n4 5 6\n"), "malformed pcd file: line 12 (point 2): 'foo' is not a number (field 'x')");
  expect_error(write(dir, "glued.pcd", header + "1 2 3\n1.5abc 2 3\n4 5 6\n"), "line 12 (point 2): '1.5abc' is not a number (field 'x')");
  expect_error(write(dir, "short.pcd", header + "1 2 3\n2 3\n4 5 6\n"), "line 12 (point 2): too few values: none for field 'z'");
  expect_error(write(dir, "long.pcd", header + "1 2 3 7\n2 3 4\n4 5 6\n"), "line 11 (point 1): more values than the 3 a point has");
  expect_error(write(dir, "truncated.pcd", header + "1 2 3\n2 3 4\n"), "the file is truncated: it ends after 2 of the 3 points");
}

