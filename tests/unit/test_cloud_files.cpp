// PLY files as Open3D, PCL, CloudCompare and MeshLab write them, byte for
// byte, in every encoding, read through io.read_cloud (and, where PCL
// lays them out right, the same through io.read_cloud_pcl); the layouts
// PCL's PLYReader gets wrong; and the malformed files that must be an
// error naming the file rather than a wrong cloud.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "../../plugins/io/ply_file.hpp"
#include "cloud_file_bytes.hpp"
#include "ladderflow/single_node.hpp"

using namespace ladderflow;
using namespace ladderflow::test;

namespace {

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

// `path` read by the node `type` alone (io.read_cloud or io.read_cloud_pcl).
PointCloud read_with(const std::string& type, const std::string& path) {
  Params params;
  params.set("path", path);
  return run_single_node(test::registry(), type, params).at("out").get<PointCloud>();
}

}  // namespace

class PlyFormats : public ::testing::TestWithParam<const char*> {
 protected:
  std::string dir_ = test::temporary_dir(std::string("ply_") + GetParam() + "_" + own_name());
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

// Where PCL lays a file out right, io.read_cloud_pcl (PCL's PLYReader)
// gives the very values of io.read_cloud (ladderflow's own reader), and
// read_ply_vertex_columns beneath it.
TEST_P(PlyFormats, OwnReaderAgreesWithPcl) {
  auto open3d = xyz("double");
  open3d.insert(open3d.end(), {{"float", "nx", kNx}, {"float", "ny", kNy}, {"float", "nz", kNz},
                               {"uchar", "red", kRed}, {"uchar", "green", kGreen}, {"uchar", "blue", kBlue}});
  const std::vector<std::string> files = {
      file("a.ply", ply(format_, xyz("float"), kPclComments, pcl_camera_header(), pcl_camera_body(format_))),
      file("b.ply", ply(format_, open3d, "", kFacesHeader, faces_body(format_))),
      file("c.ply", ply(format_, {{"float", "intensity", constant(3)}, {"short", "x", {1, 2, 3, 4, 5}},
                                  {"uint", "y", {9, 8, 7, 6, 5}}, {"char", "z", {-1, -2, -3, -4, -5}}}))};
  for (const auto& path : files) {
    const PointCloud own = read(path), by_pcl = read_with("io.read_cloud_pcl", path);
    const auto columns = read_ply_vertex_columns(path, read_ply_header(path), {"x", "y", "z"});
    ASSERT_EQ(by_pcl.size(), own.size()) << path;
    ASSERT_EQ(columns[0].size(), own.size()) << path;
    ASSERT_EQ(by_pcl.has_normals(), own.has_normals()) << path;
    for (std::size_t i = 0; i < own.size(); ++i) {
      EXPECT_EQ(by_pcl.points[i], own.points[i]) << path << " point " << i;
      EXPECT_EQ(Eigen::Vector3f(columns[0][i], columns[1][i], columns[2][i]), own.points[i]) << path << " point " << i;
      if (own.has_normals()) {
        EXPECT_EQ(by_pcl.normals[i], own.normals[i]) << path << " normal " << i;
      }
    }
  }
}

// Where PCL lays a file out wrong, io.read_cloud_pcl says so rather than
// give shifted values.
TEST_P(PlyFormats, PclTwinRefusesTheLayoutsPclMisplaces) {
  const std::string path = file("red_first.ply", ply(format_, {{"uchar", "red", kRed}, {"float", "x", kX}, {"float", "y", kY}, {"float", "z", kZ}}));
  expect_points(read(path), kX, kY, kZ);
  try {
    read_with("io.read_cloud_pcl", path);
    ADD_FAILURE() << "read";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(path + ": PCL 1.13's PLYReader misplaces the values"), std::string::npos) << e.what();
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
