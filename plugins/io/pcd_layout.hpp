// What the PCD reader knows of a file once its header is read, shared by
// its two halves: pcd_header_check.cpp (the header, and an ASCII body's
// rows, checked) and pcd_read.cpp (binary and binary_compressed bodies read
// into a cloud). Only plugins/io includes this.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "ladderflow/types.hpp"

namespace ladderflow::pcd {

// The most values an ASCII row is read with: a header of many counted
// fields would otherwise have value_names take gigabytes.
constexpr std::size_t kRowValues = 100000;

// The header's fields, with where each lies in a point (binary), in the
// field-after-field block (binary_compressed) and in an ASCII row.
struct PcdLayout {
  std::string data;
  std::vector<std::string> names;
  std::vector<char> types;
  std::vector<std::size_t> sizes, counts, in_point, in_row;
  std::vector<std::string> value_names;  // an ASCII row's values, a field of COUNT n giving n (at most kRowValues)
  std::size_t row_values = 0;            // how many values a point has by the header (not capped)
  std::size_t points = 0, point_bytes = 0, header_bytes = 0;
  int header_lines = 0;
  bool header_ended = false;  // the DATA line ends with its '\n' inside the text parsed
};

// Which fields give the cloud's x y z (and normals), by their index in the
// header; -1 for normals the file lacks.
struct Wanted {
  int field[6] = {-1, -1, -1, -1, -1, -1};
  bool normals() const { return field[3] >= 0; }
};

// The header at the start of `text`, which is the file (of `file_size`
// bytes) or its beginning, and the body's size against it: empty when
// sound, else what is wrong.
std::string parse_header(std::string_view text, std::size_t file_size, PcdLayout& layout);

// Which fields give x y z (and normals); throws naming `path` when x, y
// or z is missing or holds several values.
Wanted wanted_fields(const std::string& path, const PcdLayout& layout);

// Every ASCII row checked (empty when sound), and read into `cloud` when
// one is given; `text` is the whole file, NUL-terminated, cut in place.
std::string ascii_body(char* text, std::size_t size, const PcdLayout& layout, const Wanted* wanted, PointCloud* cloud);

}  // namespace ladderflow::pcd
