// STL meshes without PCL, whose reader goes through VTK and pulls some 30
// VTK and Qt libraries into every process that loads io.read_model
// (tens of milliseconds of start-up, graph validation included). Binary
// and ASCII; the triangles come out as VTK gives them to PCL (same corners
// in the same order, see tests/unit/test_io_pcl_models.cpp), unmerged: a model
// is sampled by area, and shared corners do not change the area.
#pragma once

#include <Eigen/Core>

#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "file_bytes.hpp"

namespace ladderflow {

struct StlMesh {
  std::vector<Eigen::Vector3f> vertices;         // three a facet, in file order
  std::vector<std::vector<std::int64_t>> faces;  // {3i, 3i + 1, 3i + 2}
};

namespace stl_detail {

inline float little_endian_float(const unsigned char* at) {
  const std::uint32_t bits = std::uint32_t(at[0]) | (std::uint32_t(at[1]) << 8) | (std::uint32_t(at[2]) << 16) | (std::uint32_t(at[3]) << 24);
  float value;
  std::memcpy(&value, &bits, sizeof value);
  return value;
}

inline bool is_text(unsigned char c) { return (c >= 32 && c < 127) || c == '\n' || c == '\r' || c == '\t'; }

inline void add_facet(StlMesh& mesh, const Eigen::Vector3f corners[3]) {
  const auto first = static_cast<std::int64_t>(mesh.vertices.size());
  for (int k = 0; k < 3; ++k) mesh.vertices.push_back(corners[k]);
  mesh.faces.push_back({first, first + 1, first + 2});
}

// The count a binary header declares must fit the file before anything is
// allocated for it: VTK's reader allocated gigabytes for a 100-byte file.
inline StlMesh read_binary(const std::string& path, const FileBytes& file) {
  const auto* bytes = reinterpret_cast<const unsigned char*>(file.data());
  const std::uintmax_t size = file.size();
  if (size < 84) throw std::runtime_error(path + ": malformed STL file (" + std::to_string(size) + " bytes, less than a binary STL's header)");
  const std::uint32_t triangles = std::uint32_t(bytes[80]) | (std::uint32_t(bytes[81]) << 8) | (std::uint32_t(bytes[82]) << 16) |
                                  (std::uint32_t(bytes[83]) << 24);
  const std::uintmax_t needed = 84 + 50 * std::uintmax_t(triangles);
  if (needed > size)
    throw std::runtime_error(path + ": the file is truncated: its header declares " + std::to_string(triangles) + " triangles (" +
                             std::to_string(needed) + " bytes) but it has " + std::to_string(size) + " bytes");
  StlMesh mesh;
  mesh.vertices.reserve(3 * std::size_t(triangles));
  mesh.faces.reserve(triangles);
  for (std::uint32_t t = 0; t < triangles; ++t) {
    const unsigned char* facet = bytes + 84 + 50 * std::size_t(t) + 12;  // after its normal, which the corners' order gives
    Eigen::Vector3f corners[3];
    for (int k = 0; k < 3; ++k)
      for (int a = 0; a < 3; ++a) corners[k][a] = little_endian_float(facet + 12 * k + 4 * a);
    add_facet(mesh, corners);
  }
  return mesh;
}

// solid NAME / facet normal i j k / outer loop / vertex x y z (three) /
// endloop / endfacet ... endsolid NAME, one statement a line, keywords in
// any case; a file may hold several solids.
inline StlMesh read_ascii(const std::string& path, FileBytes& file) {
  StlMesh mesh;
  enum State { solid, facet, loop, vertex, endloop, endfacet } state = solid;
  Eigen::Vector3f corners[3];
  int corner = 0;
  char* text = file.data();
  const std::size_t size = file.size();
  std::size_t at = 0;
  long number = 0;
  static const char* expected[] = {"solid", "facet", "outer", "vertex", "endloop", "endfacet"};
  while (at < size) {
    char* line = text + at;
    char* end = static_cast<char*>(std::memchr(line, '\n', size - at));
    if (!end) end = text + size;
    *end = '\0';  // FileBytes ends its buffer with one: a line of its own
    at = static_cast<std::size_t>(end - text) + 1;
    ++number;
    auto where = [&] { return path + ": line " + std::to_string(number) + ": "; };
    char* cursor = line;
    auto word = [&]() {
      while (*cursor == ' ' || *cursor == '\t' || *cursor == '\r') ++cursor;
      std::string w;
      while (*cursor && *cursor != ' ' && *cursor != '\t' && *cursor != '\r') w += static_cast<char>(std::tolower(static_cast<unsigned char>(*cursor++)));
      return w;
    };
    const std::string key = word();
    if (key.empty()) continue;
    // After a facet's end, the next facet or the solid's end.
    if (state == facet && key == "endsolid") {
      state = solid;
      continue;
    }
    if (key != expected[state])
      throw std::runtime_error(where() + "'" + key.substr(0, 40) + "' where an ASCII STL has '" + expected[state] + "'");
    auto numbers = [&](float* out) {
      for (int a = 0; a < 3; ++a) {
        char* stop = nullptr;
        out[a] = std::strtof(cursor, &stop);
        if (stop == cursor || (*stop && *stop != ' ' && *stop != '\t' && *stop != '\r'))
          throw std::runtime_error(where() + "'" + key + "' needs three numbers");
        cursor = stop;
      }
    };
    float unused[3];
    switch (state) {
      case solid: state = facet; break;  // the name, if any, is the rest of the line
      case facet:
        if (word() != "normal") throw std::runtime_error(where() + "'facet' without 'normal'");
        numbers(unused);  // the corners' order gives the normal
        state = loop;
        break;
      case loop:
        if (word() != "loop") throw std::runtime_error(where() + "'outer' without 'loop'");
        state = vertex;
        corner = 0;
        break;
      case vertex:
        numbers(corners[corner].data());
        if (++corner == 3) state = endloop;
        break;
      case endloop: state = endfacet; break;
      case endfacet:
        add_facet(mesh, corners);
        state = facet;
        break;
    }
    if (key != "solid" && !word().empty())
      throw std::runtime_error(where() + "more than '" + key + "' on the line");
  }
  if (state != solid)
    throw std::runtime_error(path + ": the file ends at line " + std::to_string(number) + " inside a solid (no 'endsolid')");
  return mesh;
}

}  // namespace stl_detail

// Binary when the file's size is the one its triangle count gives; else
// ASCII when it begins with "solid" and its first 256 bytes are text only;
// else binary. (Binary STLs often begin with "solid" too: the size tells
// them apart. A text that holds other bytes is read as binary, as VTK
// reads it, and is then refused for the triangles it would declare.)
// Throws std::runtime_error naming `path`: a binary header declaring more
// triangles than the file holds, an ASCII statement out of place, a
// vertex without three numbers.
inline StlMesh read_stl_file(const std::string& path) {
  FileBytes file(path);
  const auto* bytes = reinterpret_cast<const unsigned char*>(file.data());
  const std::size_t size = file.size();
  if (size >= 84) {
    const std::uint32_t triangles = std::uint32_t(bytes[80]) | (std::uint32_t(bytes[81]) << 8) |
                                    (std::uint32_t(bytes[82]) << 16) | (std::uint32_t(bytes[83]) << 24);
    if (84 + 50 * std::uintmax_t(triangles) == size) return stl_detail::read_binary(path, file);
  }
  std::size_t first = 0;
  while (first < size && (bytes[first] == ' ' || bytes[first] == '\t' || bytes[first] == '\r' || bytes[first] == '\n')) ++first;
  bool text = true;
  for (std::size_t i = 0; i < size && i < 256 && text; ++i) text = stl_detail::is_text(bytes[i]);
  bool solid = size - first >= 5;
  for (std::size_t k = 0; k < 5 && solid; ++k) solid = std::tolower(bytes[first + k]) == "solid"[k];
  if (text && solid) return stl_detail::read_ascii(path, file);
  return stl_detail::read_binary(path, file);
}

}  // namespace ladderflow
