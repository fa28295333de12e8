// The PCD reader's second half: binary and binary_compressed bodies read
// into a cloud, a bare x y z scan straight from the file into its points,
// and read_pcd_points, which the header check (pcd_header_check.cpp)
// guards.
#include "pcd_header_check.hpp"
#include "pcd_layout.hpp"

#include "file_bytes.hpp"
#include "lzf.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace ladderflow {
namespace {

using pcd::PcdLayout;
using pcd::Wanted;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": malformed pcd file: " + what);
}

// Where a cloud's float goes: axis `axis` of every Vector3f of `out`
// (three floats each, nothing between them).
static_assert(sizeof(Eigen::Vector3f) == 3 * sizeof(float));
float* axis_of(std::vector<Eigen::Vector3f>& out, int axis) { return out.data()->data() + axis; }

// Field values of n points at `base`, `stride` bytes apart, converted to
// float into every third float of `out` (one axis of the points): one
// loop per type, so that the common float field is a plain copy.
void copy_field(const unsigned char* base, std::size_t stride, std::size_t n, char type, std::size_t size, float* out) {
  auto loop = [&](auto zero) {
    using T = decltype(zero);
    for (std::size_t i = 0; i < n; ++i) {
      T value;
      std::memcpy(&value, base + i * stride, sizeof value);  // little-endian, as PCL writes on this machine
      out[3 * i] = static_cast<float>(value);
    }
  };
  if (type == 'F') size == 4 ? loop(float{}) : loop(double{});
  else if (type == 'I') size == 1 ? loop(std::int8_t{}) : size == 2 ? loop(std::int16_t{}) : loop(std::int32_t{});
  else size == 1 ? loop(std::uint8_t{}) : size == 2 ? loop(std::uint16_t{}) : loop(std::uint32_t{});
}

// A body laid out point after point (binary) or field after field (the
// unpacked binary_compressed one).
PointCloud binary_points(const unsigned char* body, const PcdLayout& layout, const Wanted& wanted, bool field_after_field) {
  const std::size_t n = layout.points;
  PointCloud cloud;
  cloud.points.resize(n);  // Eigen leaves them unset: no pass to zero them
  if (wanted.normals()) cloud.normals.resize(n);
  if (n == 0) return cloud;
  const int x = wanted.field[0], y = wanted.field[1], z = wanted.field[2];
  const bool packed_xyz = !field_after_field && layout.types[x] == 'F' && layout.sizes[x] == 4 && layout.types[y] == 'F' &&
                          layout.sizes[y] == 4 && layout.types[z] == 'F' && layout.sizes[z] == 4 &&
                          layout.in_point[y] == layout.in_point[x] + 4 && layout.in_point[z] == layout.in_point[x] + 8;
  if (packed_xyz && layout.point_bytes == 12) {
    std::memcpy(cloud.points.data()->data(), body, n * 12);  // the whole body is the points
  } else if (packed_xyz) {
    const unsigned char* at = body + layout.in_point[x];
    for (std::size_t i = 0; i < n; ++i, at += layout.point_bytes) std::memcpy(cloud.points[i].data(), at, 12);
  } else {
    for (int axis = 0; axis < 3; ++axis) {
      const int k = wanted.field[axis];
      const unsigned char* base = body + (field_after_field ? n * layout.in_point[k] : layout.in_point[k]);
      copy_field(base, field_after_field ? layout.sizes[k] : layout.point_bytes, n, layout.types[k], layout.sizes[k],
                 axis_of(cloud.points, axis));
    }
  }
  for (int axis = 0; axis < 3 && wanted.normals(); ++axis) {
    const int k = wanted.field[3 + axis];
    const unsigned char* base = body + (field_after_field ? n * layout.in_point[k] : layout.in_point[k]);
    copy_field(base, field_after_field ? layout.sizes[k] : layout.point_bytes, n, layout.types[k], layout.sizes[k],
               axis_of(cloud.normals, axis));
  }
  return cloud;
}

// A body of bare x y z floats is the cloud's own memory layout.
bool bare_xyz(const PcdLayout& layout, const Wanted& wanted) {
  if (layout.data != "binary" || layout.point_bytes != 12 || wanted.normals()) return false;
  for (int axis = 0; axis < 3; ++axis) {
    const int k = wanted.field[axis];
    if (layout.types[k] != 'F' || layout.sizes[k] != 4 || layout.in_point[k] != 4 * std::size_t(axis)) return false;
  }
  return true;
}

}  // namespace

PointCloud read_pcd_points(const std::string& path) {
  const FileReader reader(path);
  // A scan of bare x y z floats is read from the file straight into its
  // points, after a look at the header: one copy, and no buffer of the
  // file's size to fault in and free (half the time of a fresh process).
  constexpr std::size_t kHead = 1 << 16;
  if (reader.size() > kHead) {
    std::string head(kHead, '\0');
    head.resize(reader.read_at(0, head.data(), kHead));
    PcdLayout layout;
    if (pcd::parse_header(head, reader.size(), layout).empty() && layout.header_ended && layout.data == "binary") {
      const Wanted wanted = pcd::wanted_fields(path, layout);
      if (bare_xyz(layout, wanted) && layout.points > 0) {
        PointCloud cloud;
        cloud.points.resize(layout.points);
        char* to = reinterpret_cast<char*>(cloud.points.data()->data());
        const std::size_t bytes = layout.points * 12, in_head = std::min(bytes, head.size() - layout.header_bytes);
        std::memcpy(to, head.data() + layout.header_bytes, in_head);
        if (reader.read_at(layout.header_bytes + in_head, to + in_head, bytes - in_head) != bytes - in_head)
          fail(path, "the file is truncated: it became shorter while it was read");
        return cloud;
      }
    }
  }
  FileBytes file(reader);
  PcdLayout layout;
  const std::string problem = pcd::parse_header(std::string_view(file.data(), file.size()), file.size(), layout);
  if (!problem.empty()) fail(path, problem);
  const Wanted wanted = pcd::wanted_fields(path, layout);
  if (layout.data == "ascii") {
    PointCloud cloud;
    const std::string body_problem = pcd::ascii_body(file.data(), file.size(), layout, &wanted, &cloud);
    if (!body_problem.empty()) fail(path, body_problem);
    return cloud;
  }
  const auto* body = reinterpret_cast<const unsigned char*>(file.data()) + layout.header_bytes;
  if (layout.data == "binary") return binary_points(body, layout, wanted, false);
  std::uint32_t sizes[2];
  std::memcpy(sizes, body, sizeof sizes);  // checked: present and consistent with the header
  std::unique_ptr<unsigned char[]> unpacked(new unsigned char[sizes[1] + 1]);
  if (!lzf_unpack(body + sizeof sizes, sizes[0], unpacked.get(), sizes[1])) fail(path, "the compressed body is not valid LZF data");
  return binary_points(unpacked.get(), layout, wanted, true);
}

}  // namespace ladderflow
