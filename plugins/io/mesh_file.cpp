#include "mesh_file.hpp"

#include <pcl/PolygonMesh.h>
#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>
#include <pcl/io/ply_io.h>
#include <pcl/io/vtk_lib_io.h>

#include <algorithm>
#include <cstring>
#include <fstream>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "cloud_file.hpp"
#include "obj_file.hpp"
#include "ply_file.hpp"

namespace fs = std::filesystem;

namespace ladderflow {

namespace {

using Faces = std::vector<std::vector<std::int64_t>>;

PointCloud sample_mesh(const std::vector<Eigen::Vector3f>& vertices, const Faces& faces, std::size_t count,
                       std::uint64_t seed, const std::string& path) {
  struct Triangle {
    Eigen::Vector3f a, b, c;
  };
  std::vector<Triangle> triangles;
  std::vector<double> cumulative;
  double total = 0;
  for (const auto& polygon : faces) {
    // Fan-triangulate polygons with more than three vertices.
    for (std::size_t k = 2; k < polygon.size(); ++k) {
      const auto i0 = polygon[0], i1 = polygon[k - 1], i2 = polygon[k];
      const auto missing = [&](auto i) { return i < 0 || static_cast<std::size_t>(i) >= vertices.size(); };
      if (missing(i0) || missing(i1) || missing(i2))
        throw std::runtime_error(path + ": a face refers to a vertex the file does not have");
      Triangle t{vertices[i0], vertices[i1], vertices[i2]};
      const double area = 0.5 * (t.b - t.a).cross(t.c - t.a).norm();
      if (!(area > 0) || !std::isfinite(area)) continue;
      total += area;
      triangles.push_back(t);
      cumulative.push_back(total);
    }
  }
  if (triangles.empty()) throw std::runtime_error(path + ": the mesh has no faces with an area");
  std::mt19937_64 rng(seed);
  auto unit = [&]() { return static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0); };
  PointCloud out;
  out.points.reserve(count);
  out.normals.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    const double pick = unit() * total;
    const std::size_t t = std::min<std::size_t>(
        std::lower_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin(), triangles.size() - 1);
    double u = unit(), v = unit();
    if (u + v > 1) u = 1 - u, v = 1 - v;  // fold back into the triangle
    const Triangle& tri = triangles[t];
    out.points.push_back(tri.a + static_cast<float>(u) * (tri.b - tri.a) + static_cast<float>(v) * (tri.c - tri.a));
    out.normals.push_back((tri.b - tri.a).cross(tri.c - tri.a).normalized());
  }
  return out;
}

// Normals from 12 neighbours, turned away from the cloud's centroid: for a
// model given as bare points, "outward" is the best guess there is.
void estimate_outward_normals(PointCloud& cloud) {
  auto pcl_cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : cloud.points) pcl_cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimation;
  estimation.setInputCloud(pcl_cloud);
  estimation.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  estimation.setKSearch(std::min<int>(12, static_cast<int>(cloud.size()) - 1));
  pcl::PointCloud<pcl::Normal> normals;
  estimation.compute(normals);
  Eigen::Vector3f centroid = Eigen::Vector3f::Zero();
  for (const auto& p : cloud.points) centroid += p;
  centroid /= static_cast<float>(cloud.size());
  cloud.normals.resize(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    Eigen::Vector3f n = normals[i].getNormalVector3fMap();
    if (!n.allFinite() || n.squaredNorm() < 0.5f) n = (cloud.points[i] - centroid).normalized();
    if (n.dot(cloud.points[i] - centroid) < 0) n = -n;
    cloud.normals[i] = n.normalized();
  }
}

// A binary STL's header declares its triangle count, which VTK's reader
// allocates for before reading a byte of them (gigabytes from a 100-byte
// file): the count must fit the file. VTK guesses binary from the share of
// bytes other than printable text, tabs and line ends in the first 256,
// even after "solid"; only a file with none is certain to be read as ASCII
// (which grows as it is read) and goes unchecked.
void check_stl_size(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char head[256] = {};
  in.read(head, sizeof head);
  const std::size_t got = static_cast<std::size_t>(in.gcount());
  bool text = true;
  for (std::size_t i = 0; i < got && text; ++i) {
    const unsigned char c = static_cast<unsigned char>(head[i]);
    text = (c >= 32 && c < 127) || c == '\n' || c == '\r' || c == '\t';
  }
  if (text) return;
  const std::uintmax_t size = fs::file_size(path);
  if (size < 84) throw std::runtime_error(path + ": malformed STL file (" + std::to_string(size) + " bytes, less than a binary STL's header)");
  std::uint32_t triangles = 0;
  std::memcpy(&triangles, head + 80, 4);  // little-endian, as the format and this machine are
  if (84 + 50 * std::uintmax_t(triangles) > size)
    throw std::runtime_error(path + ": the file is truncated: its header declares " + std::to_string(triangles) +
                             " triangles (" + std::to_string(84 + 50 * std::uintmax_t(triangles)) + " bytes) but it has " +
                             std::to_string(size) + " bytes");
}

// Vertices converted from whatever type the file stores (a PLY from CAD
// tools may hold doubles, which pcl::fromPCLPointCloud2 would leave at 0).
PointCloud sample_pcl_mesh(const pcl::PolygonMesh& mesh, std::size_t count, std::uint64_t seed, const std::string& path) {
  Faces faces;
  faces.reserve(mesh.polygons.size());
  for (const auto& polygon : mesh.polygons) faces.emplace_back(polygon.vertices.begin(), polygon.vertices.end());
  return sample_mesh(blob_points(path, mesh.cloud), faces, count, seed, path);
}

}  // namespace

PointCloud read_model_points(const std::string& path, std::size_t sample_count, std::uint64_t seed, std::string& how) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw std::runtime_error(path + ": no such file");
  if (!fs::is_regular_file(path, ec)) throw std::runtime_error(path + ": not a regular file");
  const std::string ext = lower_extension(path);
  pcl::PolygonMesh mesh;
  if (ext == ".stl") {
    check_stl_size(path);
    if (pcl::io::loadPolygonFileSTL(path, mesh) == 0 || mesh.polygons.empty())
      throw std::runtime_error(path + ": malformed or empty STL file");
  } else if (ext == ".obj") {
    const ObjMesh obj = read_obj_file(path);
    if (obj.faces.empty()) throw std::runtime_error(path + ": malformed OBJ file, or one without faces");
    how = "sampled " + std::to_string(sample_count) + " points from " + std::to_string(obj.faces.size()) + " faces";
    return sample_mesh(obj.vertices, obj.faces, sample_count, seed, path);
  } else if (ext == ".ply") {
    read_ply_header(path);  // PCL allocates whatever count a header declares
    if (pcl::io::loadPLYFile(path, mesh) < 0) throw std::runtime_error(path + ": malformed or unreadable PLY file");
  } else if (ext != ".pcd") {
    throw std::runtime_error(path + ": unsupported model format '" + ext + "' (expected .stl, .ply, .obj or .pcd)");
  }
  if (!mesh.polygons.empty()) {
    how = "sampled " + std::to_string(sample_count) + " points from " + std::to_string(mesh.polygons.size()) + " faces";
    return sample_pcl_mesh(mesh, sample_count, seed, path);
  }
  std::size_t dropped = 0;
  PointCloud cloud = read_cloud_file(path, dropped);
  if (cloud.size() < 3) throw std::runtime_error(path + ": the model has fewer than 3 points");
  how = "read " + std::to_string(cloud.size()) + " model points as they are";
  if (!cloud.has_normals()) {
    estimate_outward_normals(cloud);
    how += ", normals estimated";
  }
  return cloud;
}

}  // namespace ladderflow
