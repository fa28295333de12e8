#include "ply_file.hpp"

#include "ascii_number.hpp"
#include "file_bytes.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace ladderflow {

const PlyProperty* PlyElement::property(const std::string& wanted) const {
  for (const auto& p : properties)
    if (p.name == wanted) return &p;
  return nullptr;
}

const PlyElement* PlyHeader::element(const std::string& wanted) const {
  for (const auto& e : elements)
    if (e.name == wanted) return &e;
  return nullptr;
}

std::size_t ply_type_size(PlyType type) {
  switch (type) {
    case PlyType::int8: case PlyType::uint8: return 1;
    case PlyType::int16: case PlyType::uint16: return 2;
    case PlyType::int32: case PlyType::uint32: case PlyType::float32: return 4;
    case PlyType::float64: return 8;
  }
  return 0;
}

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": malformed ply file: " + what);
}

bool type_from_name(const std::string& name, PlyType& type) {
  // Both the original names and the sized ones of later writers.
  static const std::map<std::string, PlyType> names = {
      {"char", PlyType::int8},     {"int8", PlyType::int8},       {"uchar", PlyType::uint8},
      {"uint8", PlyType::uint8},   {"short", PlyType::int16},     {"int16", PlyType::int16},
      {"ushort", PlyType::uint16}, {"uint16", PlyType::uint16},   {"int", PlyType::int32},
      {"int32", PlyType::int32},   {"uint", PlyType::uint32},     {"uint32", PlyType::uint32},
      {"float", PlyType::float32}, {"float32", PlyType::float32}, {"double", PlyType::float64},
      {"float64", PlyType::float64}};
  const auto found = names.find(name);
  if (found == names.end()) return false;
  type = found->second;
  return true;
}

std::string clip(const std::string& text) { return text.size() > 40 ? text.substr(0, 40) + "..." : text; }

// The fewest body bytes the declared elements can take: exact for binary
// without lists (a list counts as its length alone), and for ASCII one
// digit and one separator a value.
double least_body_bytes(const PlyHeader& header) {
  double bytes = 0;
  for (const auto& e : header.elements) {
    double per_element = 0;
    for (const auto& p : e.properties) {
      if (header.format == PlyFormat::ascii) per_element += 2;
      else per_element += static_cast<double>(ply_type_size(p.is_list ? p.count_type : p.type));
    }
    bytes += per_element * static_cast<double>(e.count);
  }
  return header.format == PlyFormat::ascii && bytes > 0 ? bytes - 1 : bytes;  // the last newline may be missing
}

}  // namespace

PlyHeader read_ply_header(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open the file");
  PlyHeader header;
  std::string line;
  bool format_seen = false, end_seen = false;
  int number = 0;
  // A header is a few dozen lines; a bound keeps a binary file that is no
  // PLY from being scanned to its end.
  while (!end_seen && number < 10000 && std::getline(in, line)) {
    ++number;
    header.data_offset += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (number == 1) {
      if (line != "ply") fail(path, "not a PLY file (its first line is not 'ply')");
      continue;
    }
    std::istringstream words(line);
    std::string key;
    words >> key;
    const std::string at = "line " + std::to_string(number) + ": ";
    if (key.empty() || key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      std::string format, version;
      words >> format >> version;
      if (format == "ascii") header.format = PlyFormat::ascii;
      else if (format == "binary_little_endian") header.format = PlyFormat::binary_little_endian;
      else if (format == "binary_big_endian") header.format = PlyFormat::binary_big_endian;
      else fail(path, at + "unknown format '" + clip(format) + "'");
      format_seen = true;
    } else if (key == "element") {
      PlyElement element;
      std::string count;
      words >> element.name >> count;
      char* end = nullptr;
      const long long value = std::strtoll(count.c_str(), &end, 10);
      if (element.name.empty() || count.empty() || *end != '\0')
        fail(path, at + "element '" + clip(element.name) + "' has no count (or one that is not a whole number: '" + clip(count) + "')");
      if (value < 0) fail(path, at + "element '" + clip(element.name) + "' declares a negative count (" + count + ")");
      // The reader takes the vertex and face elements by name: a second of
      // one name would be read into the first one's columns.
      if (header.element(element.name))
        fail(path, at + "element '" + clip(element.name) + "' is declared twice");
      element.count = value;
      header.elements.push_back(element);
    } else if (key == "property") {
      if (header.elements.empty()) fail(path, at + "a property before any element");
      PlyProperty property;
      property.line = number;
      std::string type;
      words >> type;
      if (type == "list") {
        property.is_list = true;
        std::string count_type;
        words >> count_type >> type;
        if (!type_from_name(count_type, property.count_type) || property.count_type == PlyType::float32 ||
            property.count_type == PlyType::float64)
          fail(path, at + "unknown list length type '" + clip(count_type) + "'");
      }
      words >> property.name;
      if (!type_from_name(type, property.type))
        fail(path, at + "property '" + clip(property.name) + "' of element '" + header.elements.back().name +
                       "' has a type PLY does not know: '" + clip(type) + "'");
      if (property.name.empty()) fail(path, at + "a property without a name");
      // Two columns of one name would be read as one, of twice the length.
      if (header.elements.back().property(property.name))
        fail(path, at + "property '" + clip(property.name) + "' is declared twice in element '" +
                       clip(header.elements.back().name) + "'");
      header.elements.back().properties.push_back(property);
    } else if (key == "end_header") {
      end_seen = true;
    } else {
      fail(path, at + "unexpected '" + clip(key) + "' in the header");
    }
  }
  if (!end_seen) fail(path, "the header has no end_header line");
  if (!format_seen) fail(path, "the header has no format line");
  // Items of no bytes would be counted through one by one, by PCL too: a
  // count of 10^18 is a hang in a file of a hundred bytes.
  for (const auto& e : header.elements)
    if (e.properties.empty() && e.count > 0)
      fail(path, "element '" + clip(e.name) + "' declares " + std::to_string(e.count) + " items but no properties");
  header.body_line = number + 1;

  std::error_code ec;
  const auto file_bytes = std::filesystem::file_size(path, ec);
  const double body = ec ? 0.0 : static_cast<double>(file_bytes) - static_cast<double>(header.data_offset);
  const double least = least_body_bytes(header);
  if (least > body) {
    std::string declared;
    for (const auto& e : header.elements)
      declared += (declared.empty() ? "" : ", ") + ("element " + e.name + " " + std::to_string(e.count));
    std::ostringstream bytes;
    bytes.precision(15);
    bytes << least;
    fail(path, "the file is truncated: its header declares " + declared + " (at least " + bytes.str() +
                   " bytes) but " + std::to_string(static_cast<long long>(body)) + " bytes follow it");
  }
  const PlyElement* vertex = header.element("vertex");
  if (vertex && vertex->count > 0x7fffffff)
    fail(path, std::to_string(vertex->count) + " vertices are more than a cloud can hold");
  return header;
}

namespace {

bool host_is_little_endian() {
  const std::uint16_t one = 1;
  unsigned char first = 0;
  std::memcpy(&first, &one, 1);
  return first == 1;
}

template <typename T>
double load(const unsigned char* bytes) {
  T value;
  std::memcpy(&value, bytes, sizeof(T));
  return static_cast<double>(value);
}

double binary_value(const unsigned char* at, PlyType type, bool swap) {
  unsigned char bytes[8];
  const std::size_t size = ply_type_size(type);
  std::memcpy(bytes, at, size);
  if (swap) std::reverse(bytes, bytes + size);
  switch (type) {
    case PlyType::int8: return load<std::int8_t>(bytes);
    case PlyType::uint8: return load<std::uint8_t>(bytes);
    case PlyType::int16: return load<std::int16_t>(bytes);
    case PlyType::uint16: return load<std::uint16_t>(bytes);
    case PlyType::int32: return load<std::int32_t>(bytes);
    case PlyType::uint32: return load<std::uint32_t>(bytes);
    case PlyType::float32: return load<float>(bytes);
    case PlyType::float64: return load<double>(bytes);
  }
  return 0;
}

// What is read: for each property of the vertex element the column it
// goes to (or -1), and the face element's list of vertex indices.
struct Targets {
  std::vector<int> column;
  const PlyElement* face = nullptr;
  int face_list = -1;  // its property index
  PlyFaces* faces = nullptr;
};

Targets targets_of(const PlyHeader& header, const std::vector<std::string>& names, PlyFaces* faces) {
  Targets t;
  const PlyElement* vertex = header.element("vertex");
  t.column.assign(vertex->properties.size(), -1);
  for (std::size_t i = 0; i < vertex->properties.size(); ++i)
    for (std::size_t n = 0; n < names.size(); ++n)
      if (!vertex->properties[i].is_list && vertex->properties[i].name == names[n]) t.column[i] = static_cast<int>(n);
  t.face = faces ? header.element("face") : nullptr;
  for (std::size_t i = 0; t.face && i < t.face->properties.size(); ++i) {
    const PlyProperty& p = t.face->properties[i];
    // Both names are written (PCL and VTK read both).
    if (p.is_list && (p.name == "vertex_indices" || p.name == "vertex_index")) t.face_list = static_cast<int>(i);
  }
  if (t.face_list < 0) t.face = nullptr;
  t.faces = t.face ? faces : nullptr;
  return t;
}

// A face's corner as read (a double from any type): a vertex index only
// if it is a whole number a vertex can have.
std::int64_t vertex_index(const std::string& path, const std::string& where, double value) {
  if (!(value >= 0 && value <= 2147483647.0) || value != std::floor(value))
    throw std::runtime_error(path + ": malformed ply file: " + where + "a face's vertex index is not a whole number from 0");
  return static_cast<std::int64_t>(value);
}

[[noreturn]] void truncated_in(const std::string& path, const PlyElement& e, std::int64_t i) {
  fail(path, "the file is truncated: it ends inside " + e.name + " " + std::to_string(i + 1) + " of " + std::to_string(e.count));
}

// Scalar columns of an element of fixed-size records, a property at a
// time: a scan's vertices are read as strided copies.
void read_fixed_vertices(const unsigned char* body, std::size_t record, const PlyElement& e, const std::vector<int>& column,
                         bool swap, std::vector<std::vector<float>>& out) {
  std::size_t offset = 0;
  const auto n = static_cast<std::size_t>(e.count);
  for (std::size_t p = 0; p < e.properties.size(); ++p) {
    const PlyType type = e.properties[p].type;
    if (column[p] >= 0) {
      std::vector<float>& values = out[column[p]];
      values.resize(n);
      if (type == PlyType::float32 && !swap) {
        for (std::size_t i = 0; i < n; ++i) std::memcpy(&values[i], body + i * record + offset, 4);
      } else {
        for (std::size_t i = 0; i < n; ++i) values[i] = static_cast<float>(binary_value(body + i * record + offset, type, swap));
      }
    }
    offset += ply_type_size(type);
  }
}

void read_binary(const std::string& path, const PlyHeader& header, const Targets& targets,
                 std::vector<std::vector<float>>& out) {
  FileBytes file(path);
  // read_ply_header has checked the size against the file; each record is
  // checked against what is left as it is read.
  const auto* body = reinterpret_cast<const unsigned char*>(file.data()) + std::min(header.data_offset, file.size());
  const std::size_t size = file.size() - std::min(header.data_offset, file.size());
  const bool swap = (header.format == PlyFormat::binary_little_endian) != host_is_little_endian();
  std::size_t at = 0;
  bool vertex_done = false, face_done = targets.face == nullptr;
  for (const auto& e : header.elements) {
    if (vertex_done && face_done) return;
    const bool is_vertex = e.name == "vertex", is_face = &e == targets.face;
    bool fixed = true;
    std::size_t record = 0;
    for (const auto& p : e.properties) {
      fixed = fixed && !p.is_list;
      record += ply_type_size(p.type);
    }
    if (fixed) {
      const auto n = static_cast<std::size_t>(e.count);
      if (record * n > size - at) truncated_in(path, e, static_cast<std::int64_t>((size - at) / record));
      if (is_vertex) read_fixed_vertices(body + at, record, e, targets.column, swap, out);
      at += record * n;
      vertex_done = vertex_done || is_vertex;
      continue;
    }
    for (std::int64_t i = 0; i < e.count; ++i) {
      std::vector<std::int64_t>* face = nullptr;
      if (is_face) face = &targets.faces->emplace_back();
      for (std::size_t p = 0; p < e.properties.size(); ++p) {
        const PlyProperty& property = e.properties[p];
        std::size_t items = 1;
        if (property.is_list) {
          if (ply_type_size(property.count_type) > size - at) truncated_in(path, e, i);
          const double length = binary_value(body + at, property.count_type, swap);
          if (length < 0) fail(path, e.name + " " + std::to_string(i + 1) + ": list '" + property.name + "' has a negative length");
          at += ply_type_size(property.count_type);
          items = static_cast<std::size_t>(length);
        }
        const std::size_t item = ply_type_size(property.type);
        if (items > (size - at) / item) truncated_in(path, e, i);
        if (is_vertex && targets.column[p] >= 0) out[targets.column[p]].push_back(static_cast<float>(binary_value(body + at, property.type, swap)));
        if (face && static_cast<int>(p) == targets.face_list) {
          const std::string where = "face " + std::to_string(i + 1) + ": ";
          for (std::size_t k = 0; k < items; ++k)
            face->push_back(vertex_index(path, where, binary_value(body + at + k * item, property.type, swap)));
        }
        at += items * item;
      }
    }
    vertex_done = vertex_done || is_vertex;
    face_done = face_done || is_face;
  }
}

void read_ascii(const std::string& path, const PlyHeader& header, const Targets& targets,
                std::vector<std::vector<float>>& out) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(header.data_offset));
  std::string line;
  int number = header.body_line - 1;
  bool vertex_done = false, face_done = targets.face == nullptr;
  for (const auto& e : header.elements) {
    if (vertex_done && face_done) return;
    const bool is_vertex = e.name == "vertex", is_face = &e == targets.face;
    for (std::int64_t i = 0; i < e.count; ++i) {
      // One element a line, as PCL reads them; blank lines do not count.
      bool got = false;
      while (!got && std::getline(in, line)) {
        ++number;
        got = line.find_first_not_of(" \t\r") != std::string::npos;
      }
      const std::string which = e.name + " " + std::to_string(i + 1) + " of " + std::to_string(e.count);
      if (!got) fail(path, "the file ends at line " + std::to_string(number) + ", before " + which + " its header declares");
      const std::string at = "line " + std::to_string(number) + " (" + which + "): ";
      const char* cursor = line.c_str();
      auto next = [&](const std::string& what) {
        double value = 0;
        std::string word;
        if (!next_ascii_number(cursor, value, word)) {
          if (word.empty()) fail(path, at + "too few values: none for " + what);
          fail(path, at + "'" + clip(word) + "' is not a number (" + what + ")");
        }
        return value;
      };
      std::vector<std::int64_t>* face = is_face ? &targets.faces->emplace_back() : nullptr;
      for (std::size_t p = 0; p < e.properties.size(); ++p) {
        const PlyProperty& property = e.properties[p];
        if (property.is_list) {
          const double length = next("the length of list '" + property.name + "'");
          // Checked before the cast: a double beyond long long's range does not convert.
          if (!(length >= 0 && length <= 4294967295.0) || length != std::floor(length))
            fail(path, at + "list '" + property.name + "' has a length that is not a whole number");
          const bool indices = face && static_cast<int>(p) == targets.face_list;
          for (long long k = 0; k < static_cast<long long>(length); ++k) {
            const double value = next("list '" + property.name + "'");
            if (indices) face->push_back(vertex_index(path, at, value));
          }
        } else {
          const double value = next("property '" + property.name + "'");
          if (is_vertex && targets.column[p] >= 0) out[targets.column[p]].push_back(static_cast<float>(value));
        }
      }
      double extra = 0;
      std::string word;
      if (next_ascii_number(cursor, extra, word) || !word.empty())
        fail(path, at + "more values than the " + std::to_string(e.properties.size()) + " properties its header declares");
    }
    vertex_done = vertex_done || is_vertex;
    face_done = face_done || is_face;
  }
}

}  // namespace

std::vector<std::vector<float>> read_ply_vertex_columns(const std::string& path, const PlyHeader& header,
                                                        const std::vector<std::string>& names, PlyFaces* faces) {
  std::vector<std::vector<float>> out(names.size());
  if (faces) faces->clear();
  const PlyElement* vertex = header.element("vertex");
  if (!vertex) return out;
  const Targets targets = targets_of(header, names, faces);
  for (std::size_t p = 0; p < targets.column.size(); ++p)
    if (targets.column[p] >= 0) out[targets.column[p]].reserve(static_cast<std::size_t>(vertex->count));
  if (targets.face) faces->reserve(static_cast<std::size_t>(targets.face->count));
  if (header.format == PlyFormat::ascii) read_ascii(path, header, targets, out);
  else read_binary(path, header, targets, out);
  return out;
}

}  // namespace ladderflow
