// The io family's own cloud readers and writers against PCL's (the io_pcl
// library, io.*_pcl): the same points from the same files, files each
// writes read by the other, the same contracts; and the own library free
// of PCL's io, VTK and Qt, in its links and in a process that runs it.
// The models: test_io_pcl_models.cpp.
#include "io_pcl_support.hpp"

using namespace ladderflow;
using namespace ladderflow::test;

TEST(IoLibraries, OwnLibraryLinksNoPclIoVtkOrQt) {
  const std::string own = shell("ldd " + plugin("libladderflow_io.so") + " 2>&1");
  ASSERT_NE(own.find("libladderflow_framework"), std::string::npos) << own;
  for (const char* library : {"libpcl_io", "libvtk", "libQt", "libOpenNI"})
    EXPECT_EQ(own.find(library), std::string::npos) << library << " in\n" << own;
  // ... and the check would see them: the PCL twin links them.
  const std::string twin = shell("ldd " + plugin("libladderflow_io_pcl.so") + " 2>&1");
  EXPECT_NE(twin.find("libpcl_io"), std::string::npos) << twin;
  EXPECT_NE(twin.find("libvtk"), std::string::npos) << twin;
}

TEST_F(IoPcl, GraphOfOwnIoLoadsNoVtkInItsProcess) {
  const std::string scan = dir_ + "/scan.pcd";
  write_with("io.write_cloud", scan, sample_cloud(50, false, 1), "binary");
  const std::string stl = write("part.stl", binary_stl(ladder_facets()));
  auto graph = [&](const std::string& suffix) {
    const std::string path = dir_ + "/g" + suffix + ".yaml";
    std::ofstream(path) << "nodes:\n  - {id: read, type: io.read_cloud" << suffix << ", params: {path: '" << scan
                        << "'}}\n  - {id: model, type: io.read_model" << suffix << ", params: {path: '" << stl
                        << "', points: 100}}\n  - {id: save, type: io.write_cloud" << suffix << ", params: {path: '" << dir_
                        << "/out" << suffix << ".pcd'}}\nedges: [read.out -> save.in]\n";
    return path;
  };
  // The dynamic loader names every library it maps.
  const auto own = test::run_cli_in(dir_, "run " + graph("") + " --quiet --output " + dir_ + "/r.json", "LD_DEBUG=files");
  ASSERT_EQ(own.status, 0) << own.output.substr(0, 3000);
  EXPECT_NE(own.output.find("libladderflow_io.so"), std::string::npos);
  for (const char* library : {"libladderflow_io_pcl", "libpcl_io", "libvtk", "libQt"})
    EXPECT_EQ(own.output.find(library), std::string::npos) << library << " was loaded";
  const auto twin = test::run_cli_in(dir_, "run " + graph("_pcl") + " --quiet --output " + dir_ + "/r_pcl.json", "LD_DEBUG=files");
  ASSERT_EQ(twin.status, 0) << twin.output.substr(0, 3000);
  EXPECT_NE(twin.output.find("libvtk"), std::string::npos);
}

TEST(IoContracts, PclTwinsHaveTheSamePortsAndParameters) {
  for (const std::string type : {"io.read_cloud", "io.read_model", "io.write_cloud"}) {
    const NodeType* own = test::registry().find(type);
    const NodeType* twin = test::registry().find(type + "_pcl");
    ASSERT_TRUE(own && twin) << type;
    auto ports = [](const std::vector<PortSpec>& list) {
      std::vector<std::string> out;
      for (const auto& p : list) out.push_back(p.name + ":" + port_type_name(p.type) + ":" + p.doc);
      return out;
    };
    EXPECT_EQ(ports(own->contract.inputs), ports(twin->contract.inputs)) << type;
    EXPECT_EQ(ports(own->contract.outputs), ports(twin->contract.outputs)) << type;
    ASSERT_EQ(own->contract.params.size(), twin->contract.params.size()) << type;
    for (std::size_t i = 0; i < own->contract.params.size(); ++i) {
      const ParamSpec &a = own->contract.params[i], &b = twin->contract.params[i];
      EXPECT_EQ(a.name, b.name) << type;
      EXPECT_EQ(a.type, b.type) << type << " " << a.name;
      EXPECT_EQ(a.default_value, b.default_value) << type << " " << a.name;
      EXPECT_EQ(a.min, b.min) << type << " " << a.name;
      EXPECT_EQ(a.max, b.max) << type << " " << a.name;
    }
    EXPECT_EQ(own->contract.reuse_across_passes, twin->contract.reuse_across_passes) << type;
  }
}

// The bundled scan (binary_compressed, written by PCL) and its copies in
// every encoding, each read by both readers.
TEST_F(IoPcl, BundledScanReadsTheSameThroughBoth) {
  const std::string scan = test::source_dir() + "/data/scans/pattern1.pcd";
  const PointCloud original = read_with("io.read_cloud", scan);
  ASSERT_GT(original.size(), 200000u);
  expect_same(original, read_with("io.read_cloud_pcl", scan), "pattern1.pcd");
  for (const std::string format : {"binary", "binary_compressed", "ascii"}) {
    for (const std::string writer : {"io.write_cloud", "io.write_cloud_pcl"}) {
      const std::string copy = dir_ + "/" + format + (writer == "io.write_cloud" ? "_own" : "_pcl") + ".pcd";
      write_with(writer, copy, original, format);
      const PointCloud own = read_with("io.read_cloud", copy), by_pcl = read_with("io.read_cloud_pcl", copy);
      expect_same(own, by_pcl, copy);
      // PCL writes 8 digits of an ASCII float, which is not always enough.
      if (format != "ascii" || writer == "io.write_cloud") expect_same(own, original, copy);
    }
  }
}

TEST_F(IoPcl, WrittenCloudsReadBackExactlyThroughBoth) {
  for (const bool normals : {false, true}) {
    const PointCloud cloud = sample_cloud(5000, normals, normals ? 2 : 3);
    for (const std::string format : {"binary", "binary_compressed", "ascii", "ply"}) {
      const std::string tag = format + (normals ? "_normals" : "");
      const std::string own = dir_ + "/" + tag + "_own" + (format == "ply" ? ".ply" : ".pcd");
      const std::string by_pcl = dir_ + "/" + tag + "_pcl" + (format == "ply" ? ".ply" : ".pcd");
      write_with("io.write_cloud", own, cloud, format == "ply" ? "binary" : format);
      write_with("io.write_cloud_pcl", by_pcl, cloud, format == "ply" ? "binary" : format);
      expect_same(read_with("io.read_cloud", own), cloud, tag + " own, read by own");
      expect_same(read_with("io.read_cloud_pcl", own), cloud, tag + " own, read by PCL");
      const PointCloud pcl_written = read_with("io.read_cloud", by_pcl);
      expect_same(read_with("io.read_cloud_pcl", by_pcl), pcl_written, tag + " PCL's, read by both");
      if (format == "ascii") {
        ASSERT_EQ(pcl_written.size(), cloud.size());
        for (std::size_t i = 0; i < cloud.size(); ++i)
          ASSERT_LE((pcl_written.points[i] - cloud.points[i]).norm(), 1e-7 * cloud.points[i].norm()) << tag << " point " << i;
      } else {
        expect_same(pcl_written, cloud, tag + " PCL's, read by own");
      }
      // The same layout as PCL's, byte for byte.
      if (format == "binary") {
        EXPECT_EQ(slurp(own), slurp(by_pcl)) << tag;
      }
      if (format == "binary_compressed") {
        EXPECT_LT(slurp(own).size(), cloud.size() * (normals ? 28 : 12)) << tag << ": not compressed";
      }
    }
  }
}

// Runs of one byte and long repeats: LZF's longest references (264
// bytes), those that overlap what they copy, and a body of one value.
TEST_F(IoPcl, CompressedBodiesOfRepeatsReadByPcl) {
  PointCloud same, steps;
  for (int i = 0; i < 20000; ++i) same.points.emplace_back(1.5f, 1.5f, 1.5f);
  for (int i = 0; i < 20000; ++i) steps.points.emplace_back(float(i % 3), float((i / 400) % 5), 0.25f * float(i % 1000 == 0));
  for (const auto& [name, cloud] : {std::pair{"same", same}, std::pair{"steps", steps}}) {
    const std::string path = dir_ + "/" + name + ".pcd";
    write_with("io.write_cloud", path, cloud, "binary_compressed");
    EXPECT_LT(slurp(path).size(), 20000u) << name;
    expect_same(read_with("io.read_cloud_pcl", path), cloud, name);
    expect_same(read_with("io.read_cloud", path), cloud, name);
  }
}

TEST_F(IoPcl, EmptyCloudsReadThroughBoth) {
  for (const std::string format : {"binary", "binary_compressed", "ascii", "ply"}) {
    const std::string path = dir_ + "/empty_" + format + (format == "ply" ? ".ply" : ".pcd");
    write_with("io.write_cloud", path, PointCloud(), format == "ply" ? "binary" : format);
    EXPECT_EQ(read_with("io.read_cloud", path).size(), 0u) << format;
    EXPECT_EQ(read_with("io.read_cloud_pcl", path).size(), 0u) << format;
  }
}

