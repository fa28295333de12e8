#include "mesh_file.hpp"

// PCL's normal estimation and k-d tree compiled here from its templates
// rather than taken from libpcl_features, whose 116 000 symbol references
// the loader would resolve in every process that reads a file (35 ms).
#define PCL_NO_PRECOMPILE
#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <stdexcept>

#include "cloud_file.hpp"
#include "obj_file.hpp"
#include "ply_file.hpp"
#include "stl_file.hpp"

namespace ladderflow {

namespace {

using Faces = std::vector<std::vector<std::int64_t>>;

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

PointCloud sample_mesh(const std::vector<Eigen::Vector3f>& vertices, const std::vector<std::vector<std::int64_t>>& faces,
                       std::size_t count, std::uint64_t seed, const std::string& path) {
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

PointCloud model_from_cloud(const std::string& path, PointCloud cloud, std::string& how) {
  if (cloud.size() < 3) throw std::runtime_error(path + ": the model has fewer than 3 points");
  // A model is metres across; coordinates near float's limit overflow the
  // k-d tree's extents below, which then recurses without end (fuzz_pcd).
  float farthest = 0;
  for (const auto& p : cloud.points) farthest = std::max(farthest, p.cwiseAbs().maxCoeff());
  if (farthest > 1e9f) {
    char text[112];
    std::snprintf(text, sizeof(text), ": the model's points reach %.3g m from the origin (more than 1e9 m): not a model in metres",
                  static_cast<double>(farthest));
    throw std::runtime_error(path + text);
  }
  how = "read " + std::to_string(cloud.size()) + " model points as they are";
  if (!cloud.has_normals()) {
    estimate_outward_normals(cloud);
    how += ", normals estimated";
  }
  return cloud;
}

PointCloud read_model_points(const std::string& path, std::size_t sample_count, std::uint64_t seed, std::string& how) {
  require_regular_file(path);
  const std::string ext = lower_extension(path);
  auto sampled = [&](const std::vector<Eigen::Vector3f>& vertices, const Faces& faces) {
    how = "sampled " + std::to_string(sample_count) + " points from " + std::to_string(faces.size()) + " faces";
    return sample_mesh(vertices, faces, sample_count, seed, path);
  };
  if (ext == ".stl") {
    const StlMesh stl = read_stl_file(path);
    if (stl.faces.empty()) throw std::runtime_error(path + ": malformed or empty STL file");
    return sampled(stl.vertices, stl.faces);
  }
  if (ext == ".obj") {
    const ObjMesh obj = read_obj_file(path);
    if (obj.faces.empty()) throw std::runtime_error(path + ": malformed OBJ file, or one without faces");
    return sampled(obj.vertices, obj.faces);
  }
  std::size_t dropped = 0;
  if (ext == ".ply") {
    Faces faces;
    PointCloud vertices = read_ply_points(path, &faces);
    if (!faces.empty()) return sampled(vertices.points, faces);
    // A cloud: the points read as io.read_cloud reads them.
    keep_finite_points(vertices, dropped);
    return model_from_cloud(path, std::move(vertices), how);
  }
  if (ext != ".pcd")
    throw std::runtime_error(path + ": unsupported model format '" + ext + "' (expected .stl, .ply, .obj or .pcd)");
  return model_from_cloud(path, read_cloud_file(path, dropped), how);
}

}  // namespace ladderflow
