// The io family's own model readers against PCL's (io.read_model against
// io.read_model_pcl, STL through VTK): the same samples from STL, PLY and
// OBJ meshes and from bare points; the own STL reader's errors; and what
// the PCL twins refuse rather than misread.
#include "io_pcl_support.hpp"

using namespace ladderflow;
using namespace ladderflow::test;

// VTK gives PCL the facets in file order with their corners in order:
// the own reader's samples are PCL's, point for point.
TEST_F(IoPcl, StlModelsSampleTheSameThroughBoth) {
  const auto facets = ladder_facets();
  ASSERT_GT(facets.size(), 100u);
  const std::string bundled = test::source_dir() + "/data/models/ladder.stl";
  expect_same(model_with("io.read_model", bundled), model_with("io.read_model_pcl", bundled), "ladder.stl");
  const std::string ascii = write("ladder_ascii.stl", ascii_stl(facets));
  expect_same(model_with("io.read_model", ascii), model_with("io.read_model_pcl", ascii), "ASCII");
  expect_same(model_with("io.read_model", ascii), model_with("io.read_model", bundled), "ASCII against binary");
  // A binary STL whose header begins with "solid", as some CAD tools write.
  const std::string solid = write("solid_binary.stl", binary_stl(facets, "solid ladder"));
  expect_same(model_with("io.read_model", solid), model_with("io.read_model", bundled), "binary beginning with solid");
}

TEST_F(IoPcl, StlFacetsWithoutAreaOrWithNaNAreLeftOutAsBefore) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  std::vector<std::array<Eigen::Vector3f, 3>> facets = {
      {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(0, 1, 0)},
      {Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(2, 0, 0)},  // a line
      {Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(0, 1, 1)},  // two corners one
      {Eigen::Vector3f(nan, 0, 0), Eigen::Vector3f(1, 0, 2), Eigen::Vector3f(0, 1, 2)},
      {Eigen::Vector3f(0, 0, 3), Eigen::Vector3f(2, 0, 3), Eigen::Vector3f(0, 2, 3)}};
  for (const auto& [name, bytes] : {std::pair{"mixed.stl", binary_stl(facets)}, std::pair{"mixed_ascii.stl", ascii_stl(facets)}}) {
    const std::string path = write(name, bytes);
    const PointCloud own = model_with("io.read_model", path);
    expect_same(own, model_with("io.read_model_pcl", path), name);
    for (const auto& p : own.points) ASSERT_TRUE(p.allFinite() && (std::abs(p.z()) < 1e-6f || std::abs(p.z() - 3) < 1e-6f)) << name << " " << p.transpose();
  }
  const std::string none = write("no_area.stl", binary_stl({facets[1], facets[2], facets[3]}));
  EXPECT_EQ(error_of("io.read_model", none).find(none + ": "), 0u) << error_of("io.read_model", none);
}

TEST_F(IoPcl, AsciiStlStatementsOutOfPlaceAreErrorsWithTheLine) {
  const std::string good = ascii_stl({{Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(0, 1, 0)}});
  auto model_error = [&](const std::string& name, const std::string& bytes) {
    const std::string path = write(name, bytes);
    try {
      model_with("io.read_model", path);
    } catch (const std::exception& e) {
      return std::string(e.what());
    }
    return std::string("read");
  };
  std::string word = good;
  word.replace(word.find("vertex 1"), 8, "vertex one");
  EXPECT_NE(model_error("word.stl", word).find("word.stl: line 5: 'vertex' needs three numbers"), std::string::npos) << model_error("word.stl", word);
  EXPECT_NE(model_error("cut.stl", good.substr(0, good.find("endloop"))).find("cut.stl: the file ends at line 7 inside a solid (no 'endsolid')"),
            std::string::npos);
  std::string four = good;
  four.insert(four.find("    endloop"), "      vertex 1 1 0\n");
  EXPECT_NE(model_error("four.stl", four).find("four.stl: line 7: 'vertex' where an ASCII STL has 'endloop'"), std::string::npos)
      << model_error("four.stl", four);
  EXPECT_NE(model_error("empty_solid.stl", "solid nothing\nendsolid nothing\n").find("malformed or empty STL file"), std::string::npos);
  EXPECT_EQ(model_error("upper.stl", "SOLID X\nFACET NORMAL 0 0 1\nOUTER LOOP\nVERTEX 0 0 0\nVERTEX 1 0 0\nVERTEX 0 1 0\nENDLOOP\nENDFACET\nENDSOLID X\n"), "read");
}

TEST_F(IoPcl, PlyAndObjMeshesSampleTheSameThroughBoth) {
  const auto facets = ladder_facets();
  // Shared corners, as a PLY or OBJ exporter writes them.
  std::vector<Eigen::Vector3f> vertices;
  std::vector<std::array<int, 3>> faces;
  for (const auto& facet : facets) {
    std::array<int, 3> face{};
    for (int k = 0; k < 3; ++k) {
      auto found = std::find(vertices.begin(), vertices.end(), facet[k]);
      face[k] = static_cast<int>(found - vertices.begin());
      if (found == vertices.end()) vertices.push_back(facet[k]);
    }
    faces.push_back(face);
  }
  for (const std::string format : {"ascii", "binary_little_endian", "binary_big_endian"}) {
    std::ostringstream out;
    out.precision(9);
    out << "ply\nformat " << format << " 1.0\nelement vertex " << vertices.size()
        << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << faces.size()
        << "\nproperty list uchar int vertex_indices\nend_header\n";
    auto put = [&](const void* value, std::size_t size) {
      std::string bytes(static_cast<const char*>(value), size);
      if (format == "binary_big_endian") std::reverse(bytes.begin(), bytes.end());
      out << bytes;
    };
    for (const auto& v : vertices) {
      if (format == "ascii") out << v.x() << " " << v.y() << " " << v.z() << "\n";
      else for (int a = 0; a < 3; ++a) put(&v[a], 4);
    }
    for (const auto& f : faces) {
      if (format == "ascii") out << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
      else {
        out << '\3';
        for (int k = 0; k < 3; ++k) put(&f[k], 4);
      }
    }
    const std::string path = write("ladder_" + format + ".ply", out.str());
    const PointCloud own = model_with("io.read_model", path);
    expect_same(own, model_with("io.read_model_pcl", path), format);
    expect_same(own, model_with("io.read_model", test::source_dir() + "/data/models/ladder.stl"), format + " against the STL");
  }
  std::ostringstream obj;
  obj.precision(9);
  obj << "# ladder\no ladder\n";
  for (const auto& v : vertices) obj << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
  for (const auto& f : faces) obj << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
  const std::string path = write("ladder.obj", obj.str());
  expect_same(model_with("io.read_model", path), model_with("io.read_model_pcl", path), "OBJ");
}

TEST_F(IoPcl, PointCloudModelsGetTheSameNormalsThroughBoth) {
  const std::string path = dir_ + "/model.pcd";
  PointCloud sphere;
  std::mt19937 rng(4);
  std::normal_distribution<float> gauss;
  for (int i = 0; i < 800; ++i) sphere.points.push_back(Eigen::Vector3f(gauss(rng), gauss(rng), gauss(rng)).normalized());
  write_with("io.write_cloud", path, sphere, "binary");
  expect_same(model_with("io.read_model", path), model_with("io.read_model_pcl", path), "bare points");
}

TEST_F(IoPcl, PclTwinRefusesWhatPclWouldMisread) {
  // Colours between the coordinates: PCL 1.13 shifts every value after them.
  std::string ply = "ply\nformat binary_little_endian 1.0\nelement vertex 1\nproperty uchar red\nproperty float x\n"
                    "property float y\nproperty float z\nend_header\n";
  ply += std::string(1, '\7') + f32(1) + f32(2) + f32(3);
  const std::string path = write("red_first.ply", ply);
  EXPECT_EQ(read_with("io.read_cloud", path).points.at(0), Eigen::Vector3f(1, 2, 3));
  EXPECT_NE(error_of("io.read_cloud_pcl", path).find(path + ": PCL 1.13's PLYReader misplaces the values of this vertex element"),
            std::string::npos)
      << error_of("io.read_cloud_pcl", path);
  // A word in an ASCII body: PCL reads NaN; both say where it is.
  const std::string words = write("words.pcd", "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\n"
                                               "POINTS 1\nDATA ascii\n1 two 3\n");
  EXPECT_EQ(error_of("io.read_cloud", words), error_of("io.read_cloud_pcl", words));
  EXPECT_NE(error_of("io.read_cloud_pcl", words).find("line 10 (point 1): 'two' is not a number (field 'y')"), std::string::npos);
}
