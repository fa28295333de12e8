#include "cloud_file.hpp"

#include "pcd_header_check.hpp"
#include "ply_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace fs = std::filesystem;

namespace ladderflow {

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

void require_regular_file(const std::string& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw std::runtime_error(path + ": no such file");
  if (!fs::is_regular_file(path, ec)) throw std::runtime_error(path + ": not a regular file");
}

void keep_finite_points(PointCloud& cloud, std::size_t& dropped) {
  const bool with_normals = cloud.normals.size() == cloud.points.size() && !cloud.normals.empty();
  const std::size_t n = cloud.points.size();
  // Most scans have none to drop: nothing moves before the first.
  std::size_t kept = 0;
  while (kept < n && cloud.points[kept].allFinite()) ++kept;
  for (std::size_t i = kept; i < n; ++i) {
    if (!cloud.points[i].allFinite()) continue;
    cloud.points[kept] = cloud.points[i];
    if (with_normals) cloud.normals[kept] = cloud.normals[i];
    ++kept;
  }
  dropped = n - kept;
  cloud.points.resize(kept);
  cloud.normals.resize(with_normals ? kept : 0);
  const bool normals_usable = std::all_of(cloud.normals.begin(), cloud.normals.end(), [](const Eigen::Vector3f& v) {
    return v.allFinite() && v.squaredNorm() > 0.5f;
  });
  if (!normals_usable) cloud.normals.clear();  // unusable normals: keep points only
}

std::vector<std::string> ply_point_properties(const std::string& path, const PlyHeader& header) {
  const PlyElement* vertex = header.element("vertex");
  if (!vertex) throw std::runtime_error(path + ": the file has no vertex element");
  std::string properties;
  for (const auto& p : vertex->properties) properties += (properties.empty() ? "" : " ") + p.name;
  for (const char* name : {"x", "y", "z"}) {
    const PlyProperty* p = vertex->property(name);
    if (!p)
      throw std::runtime_error(path + ": the vertex element has no '" + name + "' coordinate (its properties: " +
                               (properties.empty() ? "none" : properties) + ")");
    if (p->is_list)
      throw std::runtime_error(path + ": line " + std::to_string(p->line) + ": the vertex property '" + name +
                               "' is a list, not a coordinate");
  }
  auto scalar = [&](const char* name) { const PlyProperty* p = vertex->property(name); return p && !p->is_list; };
  // Open3D and MeshLab write nx ny nz, PCL normal_x ...
  std::vector<std::string> names = {"x", "y", "z"};
  if (scalar("nx") && scalar("ny") && scalar("nz")) names.insert(names.end(), {"nx", "ny", "nz"});
  else if (scalar("normal_x") && scalar("normal_y") && scalar("normal_z")) names.insert(names.end(), {"normal_x", "normal_y", "normal_z"});
  return names;
}

PointCloud read_ply_points(const std::string& path, std::vector<std::vector<std::int64_t>>* faces) {
  const PlyHeader header = read_ply_header(path);
  const std::vector<std::string> names = ply_point_properties(path, header);
  const auto columns = read_ply_vertex_columns(path, header, names, faces);
  PointCloud cloud;
  const std::size_t n = columns[0].size();
  cloud.points.resize(n);
  for (std::size_t i = 0; i < n; ++i) cloud.points[i] = Eigen::Vector3f(columns[0][i], columns[1][i], columns[2][i]);
  if (names.size() == 6) {
    cloud.normals.resize(n);
    for (std::size_t i = 0; i < n; ++i) cloud.normals[i] = Eigen::Vector3f(columns[3][i], columns[4][i], columns[5][i]);
  }
  return cloud;
}

PointCloud read_cloud_file(const std::string& path, std::size_t& dropped) {
  require_regular_file(path);
  const std::string ext = lower_extension(path);
  PointCloud cloud;
  if (ext == ".pcd") cloud = read_pcd_points(path);
  else if (ext == ".ply") cloud = read_ply_points(path);
  else throw std::runtime_error(path + ": unsupported cloud format '" + ext + "' (expected .pcd or .ply)");
  keep_finite_points(cloud, dropped);
  return cloud;
}

}  // namespace ladderflow
