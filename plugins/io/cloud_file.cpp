#include "cloud_file.hpp"

#include "pcd_header_check.hpp"
#include "ply_file.hpp"

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>  // getFieldSize
#include <pcl/console/print.h>
#include <pcl/io/pcd_io.h>  // the writer
#include <pcl/io/ply_io.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace fs = std::filesystem;

namespace ladderflow {

std::string lower_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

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

Columns read_pcd(const std::string& path) {
  const PcdCloud pcd = read_pcd_file(path);
  auto column = [&](const std::string& name) -> const std::vector<float>* {
    for (std::size_t k = 0; k < pcd.fields.size(); ++k) {
      if (pcd.fields[k] != name) continue;
      if (pcd.counts[k] != 1)
        throw std::runtime_error(path + ": field '" + name + "' holds " + std::to_string(pcd.counts[k]) +
                                 " values a point, not one coordinate");
      return &pcd.columns[k];
    }
    return nullptr;
  };
  Columns out;
  std::vector<float>* coordinates[3] = {&out.x, &out.y, &out.z};
  const char* names[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const std::vector<float>* values = column(names[i]);
    if (!values) {
      std::string all;
      for (const auto& f : pcd.fields) all += (all.empty() ? "" : " ") + f;
      throw std::runtime_error(path + ": the file has no '" + names[i] + "' coordinate (its fields: " + all + ")");
    }
    *coordinates[i] = *values;
  }
  const char* normal_names[3] = {"normal_x", "normal_y", "normal_z"};
  std::vector<float>* normals[3] = {&out.nx, &out.ny, &out.nz};
  bool all_normals = true;
  for (const char* name : normal_names) {
    bool single = false;
    for (std::size_t k = 0; k < pcd.fields.size(); ++k) single = single || (pcd.fields[k] == name && pcd.counts[k] == 1);
    all_normals = all_normals && single;
  }
  if (all_normals)
    for (int i = 0; i < 3; ++i) *normals[i] = *column(normal_names[i]);
  return out;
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

Columns read_ply(const std::string& path) {
  const PlyHeader header = read_ply_header(path);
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
  // Open3D and MeshLab write nx ny nz, PCL normal_x ... (PCL reads both as normal_x ...).
  std::vector<std::string> names = {"x", "y", "z"};
  if (scalar("nx") && scalar("ny") && scalar("nz")) names.insert(names.end(), {"nx", "ny", "nz"});
  else if (scalar("normal_x") && scalar("normal_y") && scalar("normal_z")) names.insert(names.end(), {"normal_x", "normal_y", "normal_z"});

  const bool pcl_right = pcl_lays_out_right(*vertex);
  Columns own;
  // PCL reads an ASCII body's words as NaN: every ASCII body is checked.
  if (header.format == PlyFormat::ascii || !pcl_right) {
    auto columns = read_ply_vertex_columns(path, header, names);
    own.x = std::move(columns[0]);
    own.y = std::move(columns[1]);
    own.z = std::move(columns[2]);
    if (names.size() == 6) {
      own.nx = std::move(columns[3]);
      own.ny = std::move(columns[4]);
      own.nz = std::move(columns[5]);
    }
  }
  if (!pcl_right) return own;
  pcl::PCLPointCloud2 blob;
  pcl::PLYReader reader;
  if (reader.read(path, blob) < 0) throw std::runtime_error(path + ": malformed or unreadable ply file");
  if (static_cast<std::int64_t>(blob.width) * blob.height != vertex->count)
    throw std::runtime_error(path + ": PCL read " + std::to_string(std::size_t(blob.width) * blob.height) +
                             " points where the header declares " + std::to_string(vertex->count));
  return blob_columns(path, blob);
}

}  // namespace

std::vector<Eigen::Vector3f> blob_points(const std::string& path, const pcl::PCLPointCloud2& blob) {
  const Columns columns = blob_columns(path, blob);
  std::vector<Eigen::Vector3f> points;
  points.reserve(columns.x.size());
  for (std::size_t i = 0; i < columns.x.size(); ++i) points.emplace_back(columns.x[i], columns.y[i], columns.z[i]);
  return points;
}

PointCloud read_cloud_file(const std::string& path, std::size_t& dropped) {
  // PCL prints its own messages; ours name the file and say what is wrong.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  std::error_code ec;
  if (!fs::exists(path, ec)) throw std::runtime_error(path + ": no such file");
  if (!fs::is_regular_file(path, ec)) throw std::runtime_error(path + ": not a regular file");
  const std::string ext = lower_extension(path);
  Columns columns;
  if (ext == ".pcd") columns = read_pcd(path);
  else if (ext == ".ply") columns = read_ply(path);
  else throw std::runtime_error(path + ": unsupported cloud format '" + ext + "' (expected .pcd or .ply)");

  PointCloud out;
  dropped = 0;
  const bool with_normals = !columns.nx.empty();
  out.points.reserve(columns.x.size());
  for (std::size_t i = 0; i < columns.x.size(); ++i) {
    const Eigen::Vector3f p(columns.x[i], columns.y[i], columns.z[i]);
    if (!p.allFinite()) {
      ++dropped;
      continue;
    }
    out.points.push_back(p);
    if (with_normals) out.normals.emplace_back(columns.nx[i], columns.ny[i], columns.nz[i]);
  }
  const bool normals_usable = std::all_of(out.normals.begin(), out.normals.end(), [](const Eigen::Vector3f& n) {
    return n.allFinite() && n.squaredNorm() > 0.5f;
  });
  if (!normals_usable) out.normals.clear();  // unusable normals: keep points only
  return out;
}

void write_cloud_file(const std::string& path, const PointCloud& cloud, const std::string& pcd_format) {
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error(path + ": the folder " + dir.string() + " does not exist");
  const std::string ext = lower_extension(path);
  // Same folder, so the rename is atomic; the extension is kept for PCL.
  const fs::path temporary = dir / ("." + target.stem().string() + ".tmp" + std::to_string(::getpid()) + ext);

  if (ext != ".pcd" && ext != ".ply")
    throw std::runtime_error(path + ": unsupported cloud format '" + ext + "' (expected .pcd or .ply)");

  int status = -1;
  if (cloud.size() == 0 && ext == ".pcd") {
    // PCL's writers refuse empty clouds; an empty result is still a result.
    std::ofstream out(temporary);
    out << pcl::PCDWriter::generateHeader(pcl::PointCloud<pcl::PointXYZ>()) << "DATA ascii\n";
    status = out.good() ? 0 : -1;
  } else if (cloud.has_normals()) {
    pcl::PointCloud<pcl::PointNormal> out;
    out.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      out.points[i].getVector3fMap() = cloud.points[i];
      out.points[i].getNormalVector3fMap() = cloud.normals[i];
    }
    if (ext == ".ply") status = pcl::io::savePLYFileBinary(temporary.string(), out);
    else if (pcd_format == "ascii") status = pcl::io::savePCDFileASCII(temporary.string(), out);
    else if (pcd_format == "binary_compressed") status = pcl::io::savePCDFileBinaryCompressed(temporary.string(), out);
    else status = pcl::io::savePCDFileBinary(temporary.string(), out);
  } else {
    pcl::PointCloud<pcl::PointXYZ> out;
    out.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) out.points[i].getVector3fMap() = cloud.points[i];
    if (ext == ".ply") status = pcl::io::savePLYFileBinary(temporary.string(), out);
    else if (pcd_format == "ascii") status = pcl::io::savePCDFileASCII(temporary.string(), out);
    else if (pcd_format == "binary_compressed") status = pcl::io::savePCDFileBinaryCompressed(temporary.string(), out);
    else status = pcl::io::savePCDFileBinary(temporary.string(), out);
  }
  if (status < 0) {
    fs::remove(temporary, ec);
    throw std::runtime_error(path + ": cannot write the cloud");
  }
  fs::rename(temporary, target, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw std::runtime_error(path + ": cannot move the written cloud into place: " + ec.message());
  }
}

}  // namespace ladderflow
