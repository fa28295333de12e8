// Models through PCL: STL by its VTK bridge, PLY and OBJ by its readers,
// sampled and given normals by the same code as io.read_model.
#include "pcl_files.hpp"

#include "../io/cloud_file.hpp"
#include "../io/mesh_file.hpp"
#include "../io/obj_file.hpp"
#include "../io/ply_file.hpp"

#include <pcl/PolygonMesh.h>
#include <pcl/console/print.h>
#include <pcl/io/obj_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/io/vtk_lib_io.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace ladderflow {

namespace {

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

}  // namespace

PointCloud read_model_points_pcl(const std::string& path, std::size_t sample_count, std::uint64_t seed, std::string& how) {
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  require_regular_file(path);
  const std::string ext = lower_extension(path);
  pcl::PolygonMesh mesh;
  if (ext == ".stl") {
    check_stl_size(path);
    if (pcl::io::loadPolygonFileSTL(path, mesh) == 0 || mesh.polygons.empty())
      throw std::runtime_error(path + ": malformed or empty STL file");
  } else if (ext == ".obj") {
    // PCL 1.13's OBJReader reads past its arrays on a short 'v' line and
    // throws std::length_error on a short 'f' line: the own reader checks
    // the file first.
    if (read_obj_file(path).faces.empty()) throw std::runtime_error(path + ": malformed OBJ file, or one without faces");
    if (pcl::io::loadOBJFile(path, mesh) < 0) throw std::runtime_error(path + ": PCL's OBJReader cannot read the file");
  } else if (ext == ".ply") {
    // PCL allocates whatever count a header declares, lays some vertex
    // layouts out wrong and reads an ASCII body's words as NaN.
    check_ply_for_pcl(path, read_ply_header(path));
    if (pcl::io::loadPLYFile(path, mesh) < 0) throw std::runtime_error(path + ": malformed or unreadable PLY file");
  } else if (ext != ".pcd") {
    throw std::runtime_error(path + ": unsupported model format '" + ext + "' (expected .stl, .ply, .obj or .pcd)");
  }
  if (!mesh.polygons.empty()) {
    how = "sampled " + std::to_string(sample_count) + " points from " + std::to_string(mesh.polygons.size()) + " faces";
    std::vector<std::vector<std::int64_t>> faces;
    faces.reserve(mesh.polygons.size());
    for (const auto& polygon : mesh.polygons) faces.emplace_back(polygon.vertices.begin(), polygon.vertices.end());
    return sample_mesh(blob_points(path, mesh.cloud), faces, sample_count, seed, path);
  }
  std::size_t dropped = 0;
  return model_from_cloud(path, read_cloud_file_pcl(path, dropped), how);
}

}  // namespace ladderflow
