// Cloud files as other tools write them, byte for byte, read through
// io.read_cloud: every PLY encoding and PCD encoding, coordinates of every
// datatype, extra properties before and after them, and the malformed
// files that must be an error naming the file rather than a wrong cloud.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "../../plugins/io/ply_file.hpp"
#include "../support/test_support.hpp"

using namespace ladderflow;

namespace {

// One property of a hand-written file: its PLY type name and, for each
// point, its value.
struct Column {
  std::string type, name;
  std::vector<double> values;
};

const std::vector<double> kX = {1.25, -0.002, 100.5, 0.001, -7.75};
const std::vector<double> kY = {-3.5, 2.75, -0.125, 0.004, 3.0e-3};
const std::vector<double> kZ = {0.001, 0.007, 3.0, -12.5, 0.1};
const std::vector<double> kNx = {0, 0, 1, 0.6, 0}, kNy = {0, 1, 0, 0.8, 0}, kNz = {1, 0, 0, 0, -1};
const std::vector<double> kRed = {255, 0, 128, 7, 1}, kGreen = {0, 2, 64, 8, 2}, kBlue = {10, 3, 32, 9, 3}, kAlpha = {200, 4, 16, 10, 4};

std::vector<double> constant(double value) { return std::vector<double>(kX.size(), value); }

std::size_t type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "double" || t == "float64") return 8;
  return 4;
}

// `value` stored as PLY type `t`, in the byte order asked for.
std::string binary(const std::string& t, double value, bool big_endian) {
  char bytes[8];
  auto store = [&](auto v) { std::memcpy(bytes, &v, sizeof v); };
  if (t == "char" || t == "int8") store(static_cast<std::int8_t>(value));
  else if (t == "uchar" || t == "uint8") store(static_cast<std::uint8_t>(value));
  else if (t == "short" || t == "int16") store(static_cast<std::int16_t>(value));
  else if (t == "ushort" || t == "uint16") store(static_cast<std::uint16_t>(value));
  else if (t == "int" || t == "int32") store(static_cast<std::int32_t>(value));
  else if (t == "uint" || t == "uint32") store(static_cast<std::uint32_t>(value));
  else if (t == "float" || t == "float32") store(static_cast<float>(value));
  else store(value);
  const std::size_t size = type_size(t);
  if (big_endian) std::reverse(bytes, bytes + size);  // the tests run on a little-endian machine
  return std::string(bytes, size);
}

std::string ascii(const std::string& t, double value) {
  std::ostringstream out;
  out.precision(t == "float" || t == "float32" ? 9 : 17);
  out << value;
  return out.str();
}

// A PLY file: `comments` after the format line, one vertex element of
// `columns`, then `more_elements` (header lines) whose body is `more_body`.
std::string ply(const std::string& format, const std::vector<Column>& columns, const std::string& comments = "",
                const std::string& more_elements = "", const std::string& more_body = "") {
  std::string out = "ply\nformat " + format + " 1.0\n" + comments + "element vertex " +
                    std::to_string(columns[0].values.size()) + "\n";
  for (const auto& c : columns) out += "property " + c.type + " " + c.name + "\n";
  out += more_elements + "end_header\n";
  for (std::size_t i = 0; i < columns[0].values.size(); ++i) {
    for (std::size_t k = 0; k < columns.size(); ++k) {
      if (format == "ascii") out += (k ? " " : "") + ascii(columns[k].type, columns[k].values[i]);
      else out += binary(columns[k].type, columns[k].values[i], format == "binary_big_endian");
    }
    if (format == "ascii") out += "\n";
  }
  return out + more_body;
}

std::vector<Column> xyz(const std::string& type) { return {{type, "x", kX}, {type, "y", kY}, {type, "z", kZ}}; }

std::string write(const std::string& dir, const std::string& name, const std::string& bytes) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

std::string read_graph(const std::string& path) {
  return "nodes:\n  - {id: read, type: io.read_cloud, params: {path: '" + path +
         "'}}\n  - {id: sink, type: testing.cloud_sink}\nedges: [read.out -> sink.in]\noutputs: {cloud: sink.cloud}\n";
}

PointCloud read(const std::string& path) { return test::run_yaml(read_graph(path)).output("cloud").get<PointCloud>(); }

std::string read_error(const std::string& path) {
  try {
    read(path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

// The points read are the values written, each rounded to float once.
void expect_points(const PointCloud& cloud, const std::vector<double>& x, const std::vector<double>& y,
                   const std::vector<double>& z) {
  ASSERT_EQ(cloud.size(), x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_EQ(cloud.points[i].x(), static_cast<float>(x[i])) << "point " << i;
    EXPECT_EQ(cloud.points[i].y(), static_cast<float>(y[i])) << "point " << i;
    EXPECT_EQ(cloud.points[i].z(), static_cast<float>(z[i])) << "point " << i;
  }
}

void expect_error(const std::string& path, const std::string& reason) {
  const std::string message = read_error(path);
  EXPECT_EQ(message.find(path + ": "), message.find(path)) << message;
  EXPECT_NE(message.find(path + ": "), std::string::npos) << message;
  EXPECT_NE(message.find(reason), std::string::npos) << message;
}

const char* kPclComments =
    "comment PCL generated\nobj_info is_cyberware_data 0\nobj_info is_mesh 0\nobj_info is_warped 0\n"
    "obj_info is_interlaced 1\nobj_info num_cols 5\nobj_info num_rows 1\n";

// PCL's writer follows the vertices with its camera: 19 floats and 2 ints
// in PCL's order (viewport between centre and distortion).
std::string pcl_camera_header() {
  std::string out = "element camera 1\n";
  for (const char* name : {"view_px", "view_py", "view_pz", "x_axisx", "x_axisy", "x_axisz", "y_axisx", "y_axisy",
                           "y_axisz", "z_axisx", "z_axisy", "z_axisz", "focal", "scalex", "scaley", "centerx", "centery"})
    out += std::string("property float ") + name + "\n";
  return out + "property int viewportx\nproperty int viewporty\nproperty float k1\nproperty float k2\n";
}

std::string pcl_camera_body(const std::string& format) {
  std::string out;
  const bool big = format == "binary_big_endian";
  for (int i = 0; i < 21; ++i) {
    const std::string type = i == 17 || i == 18 ? "int" : "float";
    const double value = i == 17 ? 5 : i == 18 ? 1 : 0.5;
    out += format == "ascii" ? (i ? " " : "") + ascii(type, value) : binary(type, value, big);
  }
  return format == "ascii" ? out + "\n" : out;
}

// A triangle list: `list uchar int vertex_indices`, as MeshLab writes faces.
std::string faces_body(const std::string& format) {
  if (format == "ascii") return "3 0 1 2\n3 2 3 4\n";
  const bool big = format == "binary_big_endian";
  std::string out;
  for (int face : {0, 2}) {
    out += binary("uchar", 3, big);
    for (int k = 0; k < 3; ++k) out += binary("int", face + k, big);
  }
  return out;
}

const char* kFacesHeader = "element face 2\nproperty list uchar int vertex_indices\n";

}  // namespace

class PlyFormats : public ::testing::TestWithParam<const char*> {
 protected:
  std::string dir_ = test::temporary_dir(std::string("ply_") + GetParam());
  std::string format_ = GetParam();
  std::string file(const std::string& name, const std::string& bytes) { return write(dir_, name, bytes); }
};

TEST_P(PlyFormats, FloatCoordinatesAreExact) { expect_points(read(file("f.ply", ply(format_, xyz("float")))), kX, kY, kZ); }

TEST_P(PlyFormats, DoubleCoordinatesWithFloatNormalsAndColoursAsOpen3DWrites) {
  auto columns = xyz("double");
  columns.insert(columns.end(), {{"float", "nx", kNx}, {"float", "ny", kNy}, {"float", "nz", kNz},
                                 {"uchar", "red", kRed}, {"uchar", "green", kGreen}, {"uchar", "blue", kBlue}});
  const PointCloud cloud = read(file("open3d.ply", ply(format_, columns)));
  expect_points(cloud, kX, kY, kZ);
  ASSERT_TRUE(cloud.has_normals());
  for (std::size_t i = 0; i < kNx.size(); ++i)
    EXPECT_EQ(cloud.normals[i], Eigen::Vector3f(float(kNx[i]), float(kNy[i]), float(kNz[i]))) << "point " << i;
}

TEST_P(PlyFormats, IntegerCoordinatesOfEveryWidth) {
  const std::vector<double> a = {1, -70000, 5, 123456, -1}, b = {-3, 32000, -1, 0, -32768}, c = {200, 0, 7, 255, 1};
  expect_points(read(file("i.ply", ply(format_, {{"int", "x", a}, {"short", "y", b}, {"uchar", "z", c}}))), a, b, c);
  const std::vector<double> d = {-128, 127, 0, 5, -5}, e = {65535, 0, 1, 2, 3}, f = {4000000000.0, 0, 1, 2, 3};
  expect_points(read(file("j.ply", ply(format_, {{"int8", "x", d}, {"uint16", "y", e}, {"uint32", "z", f}}))), d, e, f);
}

TEST_P(PlyFormats, PclCommentsAndCameraElement) {
  const std::string bytes = ply(format_, xyz("float"), kPclComments, pcl_camera_header(), pcl_camera_body(format_));
  expect_points(read(file("pcl.ply", bytes)), kX, kY, kZ);
}

TEST_P(PlyFormats, CloudCompareScalarFields) {
  auto columns = xyz("double");
  columns.insert(columns.end(), {{"float", "scalar_Intensity", constant(0.25)}, {"float", "scalar_Classification", constant(2)}});
  expect_points(read(file("cc.ply", ply(format_, columns, "comment Created by CloudCompare v2.12\n"))), kX, kY, kZ);
}

TEST_P(PlyFormats, MeshLabColoursAndFaces) {
  auto columns = xyz("float");
  columns.insert(columns.end(), {{"uchar", "red", kRed}, {"uchar", "green", kGreen}, {"uchar", "blue", kBlue}, {"uchar", "alpha", kAlpha}});
  expect_points(read(file("meshlab.ply", ply(format_, columns, "comment VCGLIB generated\n", kFacesHeader, faces_body(format_)))), kX, kY, kZ);
}

// Layouts PCL 1.13's PLYReader shifts values in (it reads the first as
// x = -3.5, y = 0.001, z = 0): read by ladderflow's own reader.
TEST_P(PlyFormats, PropertiesPclMisplacesDoNotDisturbTheCoordinates) {
  const std::vector<std::vector<Column>> layouts = {
      {{"uchar", "red", kRed}, {"float", "x", kX}, {"float", "y", kY}, {"float", "z", kZ}},
      {{"uchar", "red", kRed}, {"float", "intensity", constant(0.5)}, {"double", "x", kX}, {"double", "y", kY},
       {"double", "z", kZ}, {"uchar", "alpha", kAlpha}},
      {{"uchar", "red", kRed}, {"float", "x", kX}, {"uchar", "green", kGreen}, {"float", "y", kY},
       {"uchar", "blue", kBlue}, {"float", "z", kZ}},
      {{"float", "x", kX}, {"float", "y", kY}, {"float", "z", kZ}, {"float", "red", constant(0.5)},
       {"float", "green", constant(0.25)}, {"float", "blue", constant(1)}}};
  for (std::size_t i = 0; i < layouts.size(); ++i) {
    SCOPED_TRACE("layout " + std::to_string(i));
    expect_points(read(file("layout" + std::to_string(i) + ".ply", ply(format_, layouts[i]))), kX, kY, kZ);
  }
  // A list property inside the vertex element, before the coordinates.
  const bool big = format_ == "binary_big_endian";
  std::string bytes = "ply\nformat " + format_ + " 1.0\nelement vertex 5\nproperty list uchar int ids\n"
                      "property float x\nproperty float y\nproperty float z\nend_header\n";
  for (std::size_t i = 0; i < kX.size(); ++i) {
    if (format_ == "ascii") bytes += "2 7 8 " + ascii("float", kX[i]) + " " + ascii("float", kY[i]) + " " + ascii("float", kZ[i]) + "\n";
    else bytes += binary("uchar", 2, big) + binary("int", 7, big) + binary("int", 8, big) + binary("float", kX[i], big) +
                  binary("float", kY[i], big) + binary("float", kZ[i], big);
  }
  expect_points(read(file("list.ply", bytes)), kX, kY, kZ);
}

// Where PCL lays a file out right, ladderflow's own reader (used where it
// does not) gives the very same values.
TEST_P(PlyFormats, OwnReaderAgreesWithPcl) {
  auto open3d = xyz("double");
  open3d.insert(open3d.end(), {{"float", "nx", kNx}, {"uchar", "red", kRed}, {"uchar", "green", kGreen}, {"uchar", "blue", kBlue}});
  const std::vector<std::string> files = {
      file("a.ply", ply(format_, xyz("float"), kPclComments, pcl_camera_header(), pcl_camera_body(format_))),
      file("b.ply", ply(format_, open3d, "", kFacesHeader, faces_body(format_))),
      file("c.ply", ply(format_, {{"float", "intensity", constant(3)}, {"short", "x", {1, 2, 3, 4, 5}},
                                  {"uint", "y", {9, 8, 7, 6, 5}}, {"char", "z", {-1, -2, -3, -4, -5}}}))};
  for (const auto& path : files) {
    const PointCloud by_pcl = read(path);
    const auto own = read_ply_vertex_columns(path, read_ply_header(path), {"x", "y", "z"});
    ASSERT_EQ(by_pcl.size(), own[0].size()) << path;
    for (std::size_t i = 0; i < own[0].size(); ++i)
      EXPECT_EQ(by_pcl.points[i], Eigen::Vector3f(own[0][i], own[1][i], own[2][i])) << path << " point " << i;
  }
}

TEST_P(PlyFormats, UnreadableCoordinatesAreAnErrorNamingTheFile) {
  expect_error(file("no_z.ply", ply(format_, {{"float", "x", kX}, {"float", "y", kY}, {"float", "intensity", kZ}})),
               "the vertex element has no 'z' coordinate (its properties: x y intensity)");
  std::string list_x = "ply\nformat " + format_ + " 1.0\nelement vertex 0\nproperty list uchar float x\n"
                       "property float y\nproperty float z\nend_header\n";
  expect_error(file("list_x.ply", list_x), "line 4: the vertex property 'x' is a list, not a coordinate");
  auto half = xyz("float");
  half[0].type = "float16";
  expect_error(file("half.ply", ply("ascii", half)), "line 4: property 'x' of element 'vertex' has a type PLY does not know: 'float16'");
}

TEST_P(PlyFormats, ImpossibleCountsAreAnErrorBeforeAnythingIsAllocated) {
  const std::string header = "ply\nformat " + format_ + " 1.0\nelement vertex -5\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  expect_error(file("negative.ply", header + std::string(60, '1')), "line 3: element 'vertex' declares a negative count (-5)");
  std::string huge = "ply\nformat " + format_ + " 1.0\nelement vertex 99999999999\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  huge += std::string(64, format_ == "ascii" ? '1' : '\0');
  expect_error(file("huge.ply", huge), "the file is truncated: its header declares element vertex 99999999999");
  expect_error(file("huge.ply", huge), "but 64 bytes follow it");
}

INSTANTIATE_TEST_SUITE_P(Encodings, PlyFormats, ::testing::Values("ascii", "binary_little_endian", "binary_big_endian"));

TEST(AsciiPly, WordsShortRowsAndMissingRowsAreErrorsWithTheLine) {
  const std::string dir = test::temporary_dir("ascii_ply_errors");
  const std::string header = "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  expect_error(write(dir, "words.ply", header + "1 2 3\nfoo bar baz\n4 5 6\n"), "line 9 (vertex 2 of 3): 'foo' is not a number (property 'x')");
  expect_error(write(dir, "glued.ply", header + "1 2 3\n1 2.5cm 3\n4 5 6\n"), "line 9 (vertex 2 of 3): '2.5cm' is not a number (property 'y')");
  expect_error(write(dir, "short.ply", header + "1.5 2.5 3.5\n4.5 5.5\n6 7 8\n"), "line 9 (vertex 2 of 3): too few values: none for property 'z'");
  expect_error(write(dir, "long.ply", header + "1 2 3 4\n4 5 6\n6 7 8\n"), "line 8 (vertex 1 of 3): more values than the 3 properties");
  expect_error(write(dir, "truncated.ply", header + "1.25 2.5 3.75\n4.125 5.5 6.25\n"),
               "the file ends at line 9, before vertex 3 of 3 its header declares");
  // Too short to hold 3 vertices at all: found from its size alone.
  expect_error(write(dir, "tiny.ply", header + "1 2 3\n4 5 6\n"),
               "the file is truncated: its header declares element vertex 3 (at least 17 bytes) but 12 bytes follow it");
  // NaN marks a missing return: a number, dropped and counted.
  EXPECT_EQ(read(write(dir, "nan.ply", header + "1 2 3\nnan nan nan\n4 5 6\n")).size(), 2u);
}

TEST(Ply, FileWithoutVerticesOrMagicIsAnError) {
  const std::string dir = test::temporary_dir("ply_structure");
  expect_error(write(dir, "points.ply", "ply\nformat ascii 1.0\nelement point 1\nproperty float x\nend_header\n1\n"),
               "the file has no vertex element");
  expect_error(write(dir, "magic.ply", "PLY\nformat ascii 1.0\nend_header\n"), "not a PLY file");
  expect_error(write(dir, "endless.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"), "no end_header");
}

// PCD ---------------------------------------------------------------------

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
  std::string dir_ = test::temporary_dir(std::string("pcd_") + GetParam());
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

TEST(CliReadsClouds, DoublePlyThroughRunGivesItsPoints) {
  const std::string dir = test::temporary_dir("cli_double_ply");
  const std::string scan = write(dir, "scan.ply", ply("binary_little_endian", xyz("double")));
  std::ofstream(dir + "/g.yaml") << "params: {scene: none.ply}\nnodes:\n  - {id: read, type: io.read_cloud, params: {path: \"${scene}\"}}\n"
                                    "  - {id: sink, type: testing.cloud_sink}\nedges: [read.out -> sink.in]\n"
                                    "outputs: {count: sink.count, centroid: sink.centroid}\n";
  const auto run = test::run_cli("run " + dir + "/g.yaml --quiet --param scene=" + scan + " --output " + dir + "/r.json");
  ASSERT_EQ(run.status, 0) << run.output;
  std::ifstream in(dir + "/r.json");
  const auto json = nlohmann::json::parse(in);
  EXPECT_EQ(json["outputs"]["count"], 5);
  const auto& centroid = json["outputs"]["centroid"];
  const std::vector<double>* axes[3] = {&kX, &kY, &kZ};
  for (int a = 0; a < 3; ++a) {
    double sum = 0;
    for (double v : *axes[a]) sum += static_cast<float>(v);
    EXPECT_NEAR(centroid[a][3].get<double>(), sum / 5, 1e-9) << "axis " << a;
  }
}
