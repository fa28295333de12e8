#include "mesh_file.hpp"

#include <pcl/PolygonMesh.h>
#include <pcl/conversions.h>
#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>
#include <pcl/io/obj_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/io/vtk_lib_io.h>

#include <algorithm>
#include <filesystem>
#include <random>
#include <stdexcept>

#include "cloud_file.hpp"

namespace fs = std::filesystem;

namespace ladderflow {

namespace {

PointCloud sample_mesh(const pcl::PolygonMesh& mesh, std::size_t count, std::uint64_t seed, const std::string& path) {
  pcl::PointCloud<pcl::PointXYZ> vertices;
  pcl::fromPCLPointCloud2(mesh.cloud, vertices);
  struct Triangle {
    Eigen::Vector3f a, b, c;
  };
  std::vector<Triangle> triangles;
  std::vector<double> cumulative;
  double total = 0;
  for (const auto& polygon : mesh.polygons) {
    // Fan-triangulate polygons with more than three vertices.
    for (std::size_t k = 2; k < polygon.vertices.size(); ++k) {
      const auto i0 = polygon.vertices[0], i1 = polygon.vertices[k - 1], i2 = polygon.vertices[k];
      const auto missing = [&](auto i) { return i < 0 || static_cast<std::size_t>(i) >= vertices.size(); };
      if (missing(i0) || missing(i1) || missing(i2))
        throw std::runtime_error(path + ": a face refers to a vertex the file does not have");
      Triangle t{vertices[i0].getVector3fMap(), vertices[i1].getVector3fMap(), vertices[i2].getVector3fMap()};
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

}  // namespace

PointCloud read_model_points(const std::string& path, std::size_t sample_count, std::uint64_t seed, std::string& how) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw std::runtime_error(path + ": no such file");
  if (!fs::is_regular_file(path, ec)) throw std::runtime_error(path + ": not a regular file");
  const std::string ext = lower_extension(path);
  pcl::PolygonMesh mesh;
  if (ext == ".stl") {
    if (pcl::io::loadPolygonFileSTL(path, mesh) == 0 || mesh.polygons.empty())
      throw std::runtime_error(path + ": malformed or empty STL file");
  } else if (ext == ".obj") {
    if (pcl::io::loadOBJFile(path, mesh) < 0 || mesh.polygons.empty())
      throw std::runtime_error(path + ": malformed OBJ file, or one without faces");
  } else if (ext == ".ply") {
    if (pcl::io::loadPLYFile(path, mesh) < 0) throw std::runtime_error(path + ": malformed or unreadable PLY file");
  } else if (ext != ".pcd") {
    throw std::runtime_error(path + ": unsupported model format '" + ext + "' (expected .stl, .ply, .obj or .pcd)");
  }
  if (!mesh.polygons.empty()) {
    how = "sampled " + std::to_string(sample_count) + " points from " + std::to_string(mesh.polygons.size()) + " faces";
    return sample_mesh(mesh, sample_count, seed, path);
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
