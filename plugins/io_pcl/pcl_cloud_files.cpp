#include "pcl_files.hpp"

#include "../io/cloud_file.hpp"
#include "../io/pcd_header_check.hpp"
#include "../io/ply_file.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>  // getFieldSize
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <stdexcept>

namespace ladderflow {

namespace {

// What a cloud file gives: one column a coordinate, normals empty when the
// file has none.
struct Columns {
  std::vector<float> x, y, z, nx, ny, nz;
};

const pcl::PCLPointField* find_field(const pcl::PCLPointCloud2& blob, const std::string& name) {
  for (const auto& f : blob.fields)
    if (f.name == name) return &f;
  return nullptr;
}

std::string field_names(const pcl::PCLPointCloud2& blob) {
  std::string names;
  for (const auto& f : blob.fields) names += (names.empty() ? "" : " ") + f.name;
  return names.empty() ? "none" : names;
}

template <typename T>
float load(const std::uint8_t* bytes) {
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return static_cast<float>(value);
}

// One field of every point, converted from whatever datatype the reader
// kept: pcl::fromPCLPointCloud2 leaves a float field untouched (at 0) when
// the file's is a double or an integer.
std::vector<float> blob_column(const std::string& path, const pcl::PCLPointCloud2& blob, const pcl::PCLPointField& field) {
  using F = pcl::PCLPointField;
  const std::size_t size = pcl::getFieldSize(field.datatype);
  if (size == 0 || field.datatype < F::INT8 || field.datatype > F::FLOAT64)
    throw std::runtime_error(path + ": field '" + field.name + "' has a datatype that cannot be read (PCL's code " +
                             std::to_string(static_cast<int>(field.datatype)) + ")");
  if (field.count < 1 || field.offset + size > blob.point_step)
    throw std::runtime_error(path + ": field '" + field.name + "' lies outside its point (malformed file)");
  const std::uint16_t one = 1;
  std::uint8_t first = 0;
  std::memcpy(&first, &one, 1);
  const bool swap = static_cast<bool>(blob.is_bigendian) == (first == 1);
  std::vector<float> out;
  out.reserve(static_cast<std::size_t>(blob.width) * blob.height);
  std::uint8_t bytes[8];
  for (std::size_t row = 0; row < blob.height; ++row) {
    for (std::size_t column = 0; column < blob.width; ++column) {
      std::memcpy(bytes, &blob.data[row * blob.row_step + column * blob.point_step + field.offset], size);
      if (swap) std::reverse(bytes, bytes + size);
      switch (field.datatype) {
        case F::INT8: out.push_back(load<std::int8_t>(bytes)); break;
        case F::UINT8: out.push_back(load<std::uint8_t>(bytes)); break;
        case F::INT16: out.push_back(load<std::int16_t>(bytes)); break;
        case F::UINT16: out.push_back(load<std::uint16_t>(bytes)); break;
        case F::INT32: out.push_back(load<std::int32_t>(bytes)); break;
        case F::UINT32: out.push_back(load<std::uint32_t>(bytes)); break;
        case F::FLOAT32: out.push_back(load<float>(bytes)); break;
        default: out.push_back(load<double>(bytes)); break;
      }
    }
  }
  return out;
}

// Coordinates (and normals, when all three are there) from what PCL read.
Columns blob_columns(const std::string& path, const pcl::PCLPointCloud2& blob) {
  const std::size_t rows_needed = blob.height == 0 ? 0 : (blob.height - 1) * std::size_t(blob.row_step) + std::size_t(blob.width) * blob.point_step;
  if (blob.data.size() < rows_needed || blob.row_step < std::size_t(blob.width) * blob.point_step)
    throw std::runtime_error(path + ": the file is truncated (fewer bytes than its header declares)");
  Columns out;
  std::vector<float>* coordinates[3] = {&out.x, &out.y, &out.z};
  const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const pcl::PCLPointField* field = find_field(blob, names[i]);
    if (!field)
      throw std::runtime_error(path + ": the file has no '" + names[i] + "' coordinate (its fields: " + field_names(blob) + ")");
    if (field->count != 1)
      throw std::runtime_error(path + ": field '" + names[i] + "' holds " + std::to_string(field->count) + " values a point, not one coordinate");
    *coordinates[i] = blob_column(path, blob, *field);
  }
  const pcl::PCLPointField* normal[3] = {find_field(blob, "normal_x"), find_field(blob, "normal_y"), find_field(blob, "normal_z")};
  if (normal[0] && normal[1] && normal[2]) {
    out.nx = blob_column(path, blob, *normal[0]);
    out.ny = blob_column(path, blob, *normal[1]);
    out.nz = blob_column(path, blob, *normal[2]);
  }
  return out;
}


PointCloud to_cloud(Columns columns) {
  PointCloud cloud;
  cloud.points.resize(columns.x.size());
  for (std::size_t i = 0; i < columns.x.size(); ++i) cloud.points[i] = Eigen::Vector3f(columns.x[i], columns.y[i], columns.z[i]);
  if (!columns.nx.empty()) {
    cloud.normals.resize(columns.nx.size());
    for (std::size_t i = 0; i < columns.nx.size(); ++i) cloud.normals[i] = Eigen::Vector3f(columns.nx[i], columns.ny[i], columns.nz[i]);
  }
  return cloud;
}

PointCloud read_pcd(const std::string& path) {
  // PCL's PCDReader crashes on the headers this refuses, and reads an
  // ASCII body's words as 0.
  const std::string problem = pcd_header_problem(path);
  if (!problem.empty()) throw std::runtime_error(path + ": malformed pcd file: " + problem);
  pcl::PCLPointCloud2 blob;
  pcl::PCDReader reader;
  if (reader.read(path, blob) < 0) throw std::runtime_error(path + ": PCL's PCDReader cannot read the file");
  return to_cloud(blob_columns(path, blob));
}

bool is_colour(const std::string& name) {
  for (const char* c : {"red", "green", "blue", "alpha", "diffuse_red", "diffuse_green", "diffuse_blue", "diffuse_alpha"})
    if (name == c) return true;
  return false;
}

// PCL 1.13's PLYReader lays the vertex element out wrong, shifting every
// value after the fault, when the element holds a list property, or colour
// properties other than one run of uchar red green blue [alpha] (a lone
// red, red ... alpha without green and blue, colours between the
// coordinates). Such files are read by read_ply_vertex_columns instead.
bool pcl_lays_out_right(const PlyElement& vertex) {
  std::vector<std::string> colours;
  std::size_t first = 0, last = 0;
  for (std::size_t i = 0; i < vertex.properties.size(); ++i) {
    const PlyProperty& p = vertex.properties[i];
    if (p.is_list) return false;
    if (!is_colour(p.name)) continue;
    if (p.type != PlyType::uint8) return false;
    if (colours.empty()) first = i;
    last = i;
    colours.push_back(p.name);
  }
  if (colours.empty()) return true;
  if (last - first + 1 != colours.size()) return false;
  const std::string prefix = colours[0].rfind("diffuse_", 0) == 0 ? "diffuse_" : "";
  std::vector<std::string> expected = {prefix + "red", prefix + "green", prefix + "blue", prefix + "alpha"};
  expected.resize(colours.size() == 4 ? 4 : 3);
  return colours == expected;
}


}  // namespace

void check_ply_for_pcl(const std::string& path, const PlyHeader& header) {
  const PlyElement* vertex = header.element("vertex");
  if (!vertex) throw std::runtime_error(path + ": the file has no vertex element");
  if (!pcl_lays_out_right(*vertex))
    throw std::runtime_error(path + ": PCL 1.13's PLYReader misplaces the values of this vertex element (a list property, or "
                                    "colours other than one run of uchar red green blue [alpha]); io.read_cloud reads it");
  // The own reader's errors for a missing coordinate; and, since PCL reads
  // an ASCII body's words as NaN, its check of every ASCII value.
  const std::vector<std::string> names = ply_point_properties(path, header);
  PlyFaces faces;
  if (header.format == PlyFormat::ascii) read_ply_vertex_columns(path, header, names, &faces);
}

namespace {

PointCloud read_ply(const std::string& path) {
  const PlyHeader header = read_ply_header(path);
  check_ply_for_pcl(path, header);
  const PlyElement* vertex = header.element("vertex");
  pcl::PCLPointCloud2 blob;
  pcl::PLYReader reader;
  if (reader.read(path, blob) < 0) throw std::runtime_error(path + ": malformed or unreadable ply file");
  if (static_cast<std::int64_t>(blob.width) * blob.height != vertex->count)
    throw std::runtime_error(path + ": PCL read " + std::to_string(std::size_t(blob.width) * blob.height) +
                             " points where the header declares " + std::to_string(vertex->count));
  return to_cloud(blob_columns(path, blob));
}

}  // namespace

std::vector<Eigen::Vector3f> blob_points(const std::string& path, const pcl::PCLPointCloud2& blob) {
  const Columns columns = blob_columns(path, blob);
  std::vector<Eigen::Vector3f> points;
  points.reserve(columns.x.size());
  for (std::size_t i = 0; i < columns.x.size(); ++i) points.emplace_back(columns.x[i], columns.y[i], columns.z[i]);
  return points;
}

PointCloud read_cloud_file_pcl(const std::string& path, std::size_t& dropped) {
  // PCL prints its own messages; ours name the file and say what is wrong.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  require_regular_file(path);
  const std::string ext = lower_extension(path);
  PointCloud cloud;
  if (ext == ".pcd") cloud = read_pcd(path);
  else if (ext == ".ply") cloud = read_ply(path);
  else throw std::runtime_error(path + ": unsupported cloud format '" + ext + "' (expected .pcd or .ply)");
  keep_finite_points(cloud, dropped);
  return cloud;
}

void write_cloud_file_pcl(const std::string& path, const PointCloud& cloud, const std::string& pcd_format) {
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  const std::string ext = lower_extension(path);
  if (ext != ".pcd" && ext != ".ply")
    throw std::runtime_error(path + ": unsupported cloud format '" + ext + "' (expected .pcd or .ply)");
  auto save = [&](const std::string& temporary, const auto& out) {
    if (ext == ".ply") return pcl::io::savePLYFileBinary(temporary, out);
    if (pcd_format == "ascii") return pcl::io::savePCDFileASCII(temporary, out);
    if (pcd_format == "binary_compressed") return pcl::io::savePCDFileBinaryCompressed(temporary, out);
    return pcl::io::savePCDFileBinary(temporary, out);
  };
  write_atomically(path, [&](const std::string& temporary) {
    if (cloud.size() == 0 && ext == ".pcd") {
      // PCL's writers refuse empty clouds; an empty result is still a result.
      std::ofstream out(temporary);
      out << pcl::PCDWriter::generateHeader(pcl::PointCloud<pcl::PointXYZ>()) << "DATA ascii\n";
      return out.good();
    }
    if (cloud.has_normals()) {
      pcl::PointCloud<pcl::PointNormal> out;
      out.resize(cloud.size());
      for (std::size_t i = 0; i < cloud.size(); ++i) {
        out.points[i].getVector3fMap() = cloud.points[i];
        out.points[i].getNormalVector3fMap() = cloud.normals[i];
      }
      return save(temporary, out) >= 0;
    }
    pcl::PointCloud<pcl::PointXYZ> out;
    out.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) out.points[i].getVector3fMap() = cloud.points[i];
    return save(temporary, out) >= 0;
  });
}

}  // namespace ladderflow
