// The writers of io.write_cloud: PCD in its three encodings and binary PLY,
// laid out as PCL lays out pcl::PointXYZ and pcl::PointNormal clouds, so
// that what was written through PCL before reads the same now (PCL's
// reader included: tests/unit/test_io_pcl.cpp).
#include "cloud_file.hpp"

#include "lzf.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>
#include <unistd.h>

namespace fs = std::filesystem;

namespace ladderflow {

namespace {

// A point's fields as PCL's PointNormal gives them to its writers; the
// curvature is unknown, written as PCL writes a fresh point's: 0.
constexpr const char* kNormalFields[] = {"x", "y", "z", "normal_x", "normal_y", "normal_z", "curvature"};

std::size_t field_count(const PointCloud& cloud) { return cloud.has_normals() ? 7 : 3; }

float field(const PointCloud& cloud, std::size_t i, std::size_t f) {
  if (f < 3) return cloud.points[i][f];
  if (f < 6) return cloud.normals[i][f - 3];
  return 0.0f;
}

std::string pcd_header(const PointCloud& cloud, const std::string& data) {
  const std::size_t fields = field_count(cloud);
  std::string names, sizes, types, counts;
  for (std::size_t f = 0; f < fields; ++f) {
    names += std::string(" ") + kNormalFields[f];
    sizes += " 4", types += " F", counts += " 1";
  }
  const std::string n = std::to_string(cloud.size());
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS" + names + "\nSIZE" + sizes + "\nTYPE" + types +
         "\nCOUNT" + counts + "\nWIDTH " + n + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA " + data + "\n";
}

// The shortest text that reads back as the same float: PCL writes 8
// digits, which does not always.
void append_float(std::string& out, float value) {
  if (std::isnan(value)) {
    out += "nan";
    return;
  }
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  out.append(text, result.ptr);
}

std::string pcd_ascii(const PointCloud& cloud) {
  const std::size_t fields = field_count(cloud);
  std::string body;
  body.reserve(cloud.size() * fields * 12);
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    for (std::size_t f = 0; f < fields; ++f) {
      if (f) body += ' ';
      append_float(body, field(cloud, i, f));
    }
    body += '\n';
  }
  return body;
}

// Point after point, each field's float as it lies in memory (PCL writes
// the machine's order, and its readers assume it).
std::string pcd_binary(const PointCloud& cloud) {
  const std::size_t fields = field_count(cloud);
  std::string body(cloud.size() * fields * 4, '\0');
  if (fields == 3) {
    // An empty cloud has no first point to take the address of.
    if (!cloud.points.empty()) std::memcpy(body.data(), cloud.points.front().data(), body.size());
    return body;
  }
  char* out = body.data();
  for (std::size_t i = 0; i < cloud.size(); ++i, out += 28) {
    std::memcpy(out, cloud.points[i].data(), 12);
    std::memcpy(out + 12, cloud.normals[i].data(), 12);
    std::memset(out + 24, 0, 4);
  }
  return body;
}

// Field after field (every x, then every y ...), LZF-packed, after the
// packed and unpacked sizes as 32-bit numbers.
std::string pcd_compressed(const std::string& path, const PointCloud& cloud) {
  const std::size_t fields = field_count(cloud), n = cloud.size();
  const std::size_t bytes = n * fields * 4;
  // The sizes are 32-bit; LZF's positions here too.
  if (bytes >= std::numeric_limits<std::uint32_t>::max() / 2)
    throw std::runtime_error(path + ": " + std::to_string(n) + " points are too many for binary_compressed (use binary)");
  std::vector<float> planes(n * fields);
  for (std::size_t f = 0; f < fields; ++f)
    for (std::size_t i = 0; i < n; ++i) planes[f * n + i] = field(cloud, i, f);
  std::string body(8 + lzf_packed_bound(bytes), '\0');
  const std::uint32_t packed = static_cast<std::uint32_t>(
      lzf_pack(reinterpret_cast<const unsigned char*>(planes.data()), bytes, reinterpret_cast<unsigned char*>(body.data()) + 8));
  const std::uint32_t unpacked = static_cast<std::uint32_t>(bytes);
  std::memcpy(body.data(), &packed, 4);
  std::memcpy(body.data() + 4, &unpacked, 4);
  body.resize(8 + packed);
  return body;
}

// Only the vertex element, of floats: what every PLY reader reads. Normals
// under the names Open3D, MeshLab and CloudCompare read (PCL reads them
// too).
std::string ply_binary(const PointCloud& cloud) {
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  std::string out = std::string("ply\nformat ") + (first == 1 ? "binary_little_endian" : "binary_big_endian") +
                    " 1.0\ncomment written by ladderflow\nelement vertex " + std::to_string(cloud.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\n";
  if (cloud.has_normals()) out += "property float nx\nproperty float ny\nproperty float nz\n";
  out += "end_header\n";
  const std::size_t header = out.size();
  const std::size_t stride = cloud.has_normals() ? 24 : 12;
  out.resize(header + cloud.size() * stride);
  char* at = out.data() + header;
  for (std::size_t i = 0; i < cloud.size(); ++i, at += stride) {
    std::memcpy(at, cloud.points[i].data(), 12);
    if (cloud.has_normals()) std::memcpy(at + 12, cloud.normals[i].data(), 12);
  }
  return out;
}

}  // namespace

void write_atomically(const std::string& path, const std::function<bool(const std::string& temporary)>& write) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw std::runtime_error(path + ": the folder " + dir.string() + " does not exist");
  // Same folder, so the rename is atomic; the extension is kept for
  // writers that go by it.
  const fs::path temporary =
      dir / ("." + target.stem().string() + ".tmp" + std::to_string(::getpid()) + target.extension().string());
  bool written = false;
  try {
    written = write(temporary.string());
  } catch (...) {
    fs::remove(temporary, ec);
    throw;
  }
  if (!written) {
    fs::remove(temporary, ec);
    throw std::runtime_error(path + ": cannot write the cloud");
  }
  fs::rename(temporary, target, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw std::runtime_error(path + ": cannot move the written cloud into place: " + ec.message());
  }
}

void write_cloud_file(const std::string& path, const PointCloud& cloud, const std::string& pcd_format) {
  const std::string ext = lower_extension(path);
  if (ext != ".pcd" && ext != ".ply")
    throw std::runtime_error(path + ": unsupported cloud format '" + ext + "' (expected .pcd or .ply)");
  std::error_code ec;
  const fs::path dir = fs::path(path).has_parent_path() ? fs::path(path).parent_path() : fs::path(".");
  if (!fs::is_directory(dir, ec)) throw std::runtime_error(path + ": the folder " + dir.string() + " does not exist");
  std::string bytes;
  if (ext == ".ply") bytes = ply_binary(cloud);
  else if (pcd_format == "ascii") bytes = pcd_header(cloud, "ascii") + pcd_ascii(cloud);
  else if (pcd_format == "binary_compressed") bytes = pcd_header(cloud, "binary_compressed") + pcd_compressed(path, cloud);
  else bytes = pcd_header(cloud, "binary") + pcd_binary(cloud);
  write_atomically(path, [&](const std::string& temporary) {
    std::ofstream out(temporary, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    out.close();
    return !out.fail();
  });
}

}  // namespace ladderflow
