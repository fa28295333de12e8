// What the tests of the io family against its PCL twins share
// (test_io_pcl.cpp, test_io_pcl_models.cpp): reading and writing through
// one node, sample clouds, STL files written byte for byte.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "../support/test_support.hpp"
#include "ladderflow/single_node.hpp"

namespace ladderflow::test {

class IoPcl : public ::testing::Test {
 protected:
  std::string dir_ = test::temporary_dir(std::string("io_pcl_") + ::testing::UnitTest::GetInstance()->current_test_info()->name());

  std::string write(const std::string& name, const std::string& bytes) const {
    std::ofstream(dir_ + "/" + name, std::ios::binary) << bytes;
    return dir_ + "/" + name;
  }
};

inline Params path_params(const std::string& path) {
  Params params;
  params.set("path", path);
  return params;
}

inline PointCloud read_with(const std::string& type, const std::string& path) {
  return run_single_node(test::registry(), type, path_params(path)).at("out").get<PointCloud>();
}

inline std::string error_of(const std::string& type, const std::string& path) {
  try {
    read_with(type, path);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "read";
}

inline void write_with(const std::string& type, const std::string& path, const PointCloud& cloud, const std::string& format) {
  Params params = path_params(path);
  params.set("format", format);
  run_single_node(test::registry(), type, params, {{"in", cloud.has_normals() ? Value::cloud_with_normals(cloud) : Value::of(cloud)}});
}

inline PointCloud model_with(const std::string& type, const std::string& path, std::int64_t points = 3000) {
  Params params = path_params(path);
  params.set("points", points);
  params.set("seed", std::int64_t{7});
  return run_single_node(test::registry(), type, params).at("cloud").get<PointCloud>();
}

inline void expect_same(const PointCloud& a, const PointCloud& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  ASSERT_EQ(a.has_normals(), b.has_normals()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.points[i], b.points[i]) << what << ": point " << i;
    if (a.has_normals()) {
      ASSERT_EQ(a.normals[i], b.normals[i]) << what << ": normal " << i;
    }
  }
}

// Points of every scale a scan has, and a share of repeats (a sensor's
// fixed rows), which LZF turns into back references.
inline PointCloud sample_cloud(std::size_t n, bool normals, std::uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> spread(-30.0f, 30.0f), unit(-1.0f, 1.0f);
  PointCloud cloud;
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3f p(spread(rng), spread(rng) * 1e-3f, spread(rng) * 1e2f);
    if (i % 7 == 3) p = cloud.points[i / 2];
    if (i % 11 == 5) p.z() = 0.1f;
    cloud.points.push_back(p);
    if (normals) cloud.normals.push_back(Eigen::Vector3f(unit(rng), unit(rng), 1.0f).normalized());
  }
  return cloud;
}

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

inline std::string plugin(const std::string& name) { return PluginRegistry::default_search_dirs()[0] + "/" + name; }

inline std::string shell(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  for (std::size_t got; (got = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, got);
  ::pclose(pipe);
  return out;
}

inline std::string u32(std::uint32_t value) { return std::string(reinterpret_cast<const char*>(&value), 4); }
inline std::string f32(float value) { return std::string(reinterpret_cast<const char*>(&value), 4); }

// A binary STL of `facets` (three corners each), normals left at 0 as
// many writers leave them.
inline std::string binary_stl(const std::vector<std::array<Eigen::Vector3f, 3>>& facets, const std::string& header = "binary") {
  std::string out = header + std::string(80 - header.size(), ' ') + u32(static_cast<std::uint32_t>(facets.size()));
  for (const auto& facet : facets) {
    out += f32(0) + f32(0) + f32(0);
    for (const auto& corner : facet) out += f32(corner.x()) + f32(corner.y()) + f32(corner.z());
    out += std::string(2, '\0');
  }
  return out;
}

inline std::string ascii_stl(const std::vector<std::array<Eigen::Vector3f, 3>>& facets) {
  std::ostringstream out;
  out.precision(9);
  out << "solid part\n";
  for (const auto& facet : facets) {
    out << "  facet normal 0 0 0\n    outer loop\n";
    for (const auto& c : facet) out << "      vertex " << c.x() << " " << c.y() << " " << c.z() << "\n";
    out << "    endloop\n  endfacet\n";
  }
  out << "endsolid part\n";
  return out.str();
}

// The bundled ladder's triangles, read from its binary STL by hand.
inline std::vector<std::array<Eigen::Vector3f, 3>> ladder_facets() {
  const std::string bytes = slurp(test::source_dir() + "/data/models/ladder.stl");
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  std::vector<std::array<Eigen::Vector3f, 3>> facets(count);
  for (std::uint32_t t = 0; t < count; ++t)
    for (int k = 0; k < 3; ++k) std::memcpy(facets[t][k].data(), bytes.data() + 84 + 50 * t + 12 + 12 * k, 12);
  return facets;
}

}  // namespace ladderflow::test
