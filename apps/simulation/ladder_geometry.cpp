#include "ladder_geometry.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace ladderflow::sim {

std::vector<double> rung_heights(const LadderSpec& spec) {
  std::vector<double> heights;
  for (double z = spec.first_rung_m; z <= spec.height_m - 0.5 * spec.rung_diameter_m + 1e-9; z += spec.rung_pitch_m)
    heights.push_back(z);
  return heights;
}

std::vector<Primitive> ladder_primitives(const LadderSpec& spec) {
  std::vector<Primitive> parts;
  const double rail_x = 0.5 * (spec.inner_width_m + spec.rail_width_m);
  for (double side : {-1.0, 1.0}) {
    Primitive rail;
    rail.kind = Primitive::Kind::Box;
    rail.pose.translation() = Eigen::Vector3d(side * rail_x, 0.0, 0.5 * spec.height_m);
    rail.half_size = Eigen::Vector3d(0.5 * spec.rail_width_m, 0.5 * spec.rail_depth_m, 0.5 * spec.height_m);
    parts.push_back(rail);
  }
  for (double z : rung_heights(spec)) {
    Primitive rung;
    rung.pose.translation() = Eigen::Vector3d(0.0, 0.0, z);
    if (spec.square_rungs) {
      rung.kind = Primitive::Kind::Box;
      rung.half_size = Eigen::Vector3d(0.5 * spec.inner_width_m, 0.5 * spec.rung_diameter_m, 0.5 * spec.rung_diameter_m);
    } else {
      rung.kind = Primitive::Kind::Cylinder;
      rung.pose.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();  // local z -> x
      rung.radius = 0.5 * spec.rung_diameter_m;
      rung.half_length = 0.5 * spec.inner_width_m;
    }
    parts.push_back(rung);
  }
  return parts;
}

namespace {

void add_box(Mesh& mesh, const Primitive& box) {
  const int base = static_cast<int>(mesh.vertices.size());
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner((i & 1 ? 1 : -1) * box.half_size.x(), (i & 2 ? 1 : -1) * box.half_size.y(),
                                 (i & 4 ? 1 : -1) * box.half_size.z());
    mesh.vertices.push_back((box.pose * corner).cast<float>());
  }
  // Two triangles per face, wound so normals point outwards.
  const int faces[6][4] = {{0, 4, 6, 2}, {1, 3, 7, 5}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 2, 3, 1}, {4, 5, 7, 6}};
  for (const auto& f : faces) {
    mesh.triangles.emplace_back(base + f[0], base + f[1], base + f[2]);
    mesh.triangles.emplace_back(base + f[0], base + f[2], base + f[3]);
  }
}

void add_cylinder(Mesh& mesh, const Primitive& cyl, int segments) {
  const int base = static_cast<int>(mesh.vertices.size());
  for (int end = 0; end < 2; ++end) {
    const double z = end ? cyl.half_length : -cyl.half_length;
    for (int s = 0; s < segments; ++s) {
      const double a = 2 * M_PI * s / segments;
      mesh.vertices.push_back((cyl.pose * Eigen::Vector3d(cyl.radius * std::cos(a), cyl.radius * std::sin(a), z)).cast<float>());
    }
    mesh.vertices.push_back((cyl.pose * Eigen::Vector3d(0, 0, z)).cast<float>());
  }
  const int stride = segments + 1;
  for (int s = 0; s < segments; ++s) {
    const int a = s, b = (s + 1) % segments;
    mesh.triangles.emplace_back(base + a, base + b, base + stride + b);  // side
    mesh.triangles.emplace_back(base + a, base + stride + b, base + stride + a);
    mesh.triangles.emplace_back(base + segments, base + b, base + a);                      // bottom cap
    mesh.triangles.emplace_back(base + stride + segments, base + stride + a, base + stride + b);  // top cap
  }
}

std::filesystem::path temporary_beside(const std::string& path) {
  const std::filesystem::path target(path);
  const auto dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error(path + ": the folder " + dir.string() + " does not exist");
  return dir / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
}

void commit(const std::filesystem::path& temporary, const std::string& path, bool ok) {
  std::error_code ec;
  if (!ok) {
    std::filesystem::remove(temporary, ec);
    throw std::runtime_error(path + ": cannot write the file");
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) throw std::runtime_error(path + ": cannot move the file into place: " + ec.message());
}

}  // namespace

Mesh triangulate(const std::vector<Primitive>& primitives, int cylinder_segments) {
  Mesh mesh;
  for (const auto& p : primitives) {
    if (p.kind == Primitive::Kind::Box) add_box(mesh, p);
    else if (p.kind == Primitive::Kind::Cylinder) add_cylinder(mesh, p, cylinder_segments);
  }
  return mesh;
}

void write_binary_stl(const std::string& path, const Mesh& mesh) {
  const auto temporary = temporary_beside(path);
  std::ofstream out(temporary, std::ios::binary);
  char header[80] = "ladderflow parametric ladder (metres, model frame)";
  out.write(header, 80);
  const std::uint32_t count = static_cast<std::uint32_t>(mesh.triangles.size());
  out.write(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3f &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Eigen::Vector3f n = (b - a).cross(c - a).normalized();
    float record[12] = {n.x(), n.y(), n.z(), a.x(), a.y(), a.z(), b.x(), b.y(), b.z(), c.x(), c.y(), c.z()};
    out.write(reinterpret_cast<const char*>(record), sizeof(record));
    const std::uint16_t attributes = 0;
    out.write(reinterpret_cast<const char*>(&attributes), 2);
  }
  out.close();
  commit(temporary, path, static_cast<bool>(out));
}

void write_ascii_ply(const std::string& path, const Mesh& mesh) {
  const auto temporary = temporary_beside(path);
  std::ofstream out(temporary);
  out << "ply\nformat ascii 1.0\ncomment ladderflow parametric ladder (metres, model frame)\n"
      << "element vertex " << mesh.vertices.size() << "\nproperty float x\nproperty float y\nproperty float z\n"
      << "element face " << mesh.triangles.size() << "\nproperty list uchar int vertex_indices\nend_header\n";
  out.precision(9);
  for (const auto& v : mesh.vertices) out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : mesh.triangles) out << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  out.close();
  commit(temporary, path, static_cast<bool>(out));
}

}  // namespace ladderflow::sim

namespace ladderflow::sim {

void write_obj(const std::string& path, const Mesh& mesh) {
  const auto temporary = temporary_beside(path);
  std::ofstream out(temporary);
  out << "# ladderflow parametric ladder (metres, model frame)\n";
  out.precision(9);
  for (const auto& v : mesh.vertices) out << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : mesh.triangles) out << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  out.close();
  commit(temporary, path, static_cast<bool>(out));
}

}  // namespace ladderflow::sim
