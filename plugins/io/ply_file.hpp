// PLY files without PCL: the header, checked before anything is allocated
// (PCL 1.13's PLYReader throws std::bad_alloc on a negative vertex count and
// allocates whatever count a header declares), and a reader of the vertex
// element and of a mesh's faces. PCL's reader lays some layouts out wrong
// (see plugins/io_pcl/pcl_cloud_files.cpp) and turns an ASCII body's words
// into NaN points without a word; this one reads every layout, and checks
// every ASCII value.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ladderflow {

enum class PlyFormat { ascii, binary_little_endian, binary_big_endian };
enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::float32;  // of the values; for a list, of its items
  bool is_list = false;
  PlyType count_type = PlyType::uint8;  // a list's length
  int line = 0;                         // in the header, for messages
};

struct PlyElement {
  std::string name;
  std::int64_t count = 0;
  std::vector<PlyProperty> properties;
  const PlyProperty* property(const std::string& name) const;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::ascii;
  std::vector<PlyElement> elements;
  std::size_t data_offset = 0;  // bytes from the start of the file to the body
  int body_line = 0;            // the body's first line (ASCII), for messages
  const PlyElement* element(const std::string& name) const;
};

std::size_t ply_type_size(PlyType type);

// Parses the header and checks it against the file's size. Throws
// std::runtime_error beginning with `path` on anything PCL would crash on,
// allocate for without the data to fill it, or silently misread: no `ply`
// magic, an unknown format or type name, a count that is negative or not a
// number, an element or a property of an element declared twice, a body
// smaller than the elements the header declares.
PlyHeader read_ply_header(const std::string& path);

// A mesh's faces: for each, the indices of its corners (not yet checked
// against the vertices).
using PlyFaces = std::vector<std::vector<std::int64_t>>;

// The values of the vertex element's scalar properties `names` (in that
// order; a name that is absent gives an empty column), one float per
// vertex, for every format; and, when `faces` is given, the face element's
// list `vertex_indices` (or `vertex_index`), one entry per face (none when
// the file has no such list). Every other element and property, lists
// included, is skipped by its declared type. In ASCII every value must be a
// number (`nan` and `inf` are numbers) and every vertex and every element
// before it must be there; a corner must be a whole number from 0:
// otherwise std::runtime_error naming `path`, the line and what is wrong.
std::vector<std::vector<float>> read_ply_vertex_columns(const std::string& path, const PlyHeader& header,
                                                        const std::vector<std::string>& names, PlyFaces* faces = nullptr);

}  // namespace ladderflow
