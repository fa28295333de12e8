#include "pcd_header_check.hpp"
#include "pcd_layout.hpp"

#include "ascii_number.hpp"
#include "file_bytes.hpp"
#include "lzf.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string_view>
#include <vector>


namespace ladderflow {
namespace pcd {
namespace {

bool whole_number(const std::string& text, std::size_t& out) {
  if (text.empty() || text.size() > 15 || text.find_first_not_of("0123456789") != std::string::npos) return false;
  out = std::stoul(text);
  return true;
}

// Values PCL 1.13 takes without a check and then crashes on: counts that
// are no whole numbers ("4T", "-1"), a TYPE that is not I, U or F or does
// not fit its SIZE, a COUNT of 0, WIDTH x HEIGHT other than POINTS, a short
// VIEWPOINT.
std::string header_values_problem(std::map<std::string, std::vector<std::string>>& fields) {
  std::size_t width = 0, height = 1, points = 0;
  for (const auto& [key, out] : {std::pair<const char*, std::size_t*>{"WIDTH", &width}, {"HEIGHT", &height}, {"POINTS", &points}}) {
    if (!fields.count(key)) continue;
    const auto& values = fields[key];
    if (values.size() != 1 || !whole_number(values[0], *out))
      return std::string("the PCD header's ") + key + " is not one whole number";
  }
  std::size_t cells = 0;
  if (__builtin_mul_overflow(width, height, &cells) || cells != points)
    return "the PCD header's WIDTH " + std::to_string(width) + " times HEIGHT " + std::to_string(height) +
           " is not its POINTS " + std::to_string(points);
  for (std::size_t i = 0; i < fields["FIELDS"].size(); ++i) {
    const std::string& name = fields["FIELDS"][i];
    const std::string& type = fields["TYPE"][i];
    const std::string& size = fields["SIZE"][i];
    const bool fits = (type == "F" && (size == "4" || size == "8")) ||
                      ((type == "I" || type == "U") && (size == "1" || size == "2" || size == "4"));
    if (!fits) return "field '" + name.substr(0, 40) + "' has TYPE " + type.substr(0, 10) + " and SIZE " + size.substr(0, 10) + ", which PCD has not";
    std::size_t count = 1;
    if (fields.count("COUNT") && (!whole_number(fields["COUNT"][i], count) || count < 1 || count > 100000))
      return "field '" + name.substr(0, 40) + "' has a COUNT that is not a whole number from 1 to 100000";
  }
  if (fields.count("VIEWPOINT")) {
    if (fields["VIEWPOINT"].size() != 7) return "the PCD header's VIEWPOINT does not have 7 numbers";
    for (const auto& v : fields["VIEWPOINT"]) {
      char* end = nullptr;
      std::strtod(v.c_str(), &end);
      if (end == v.c_str() || *end) return "the PCD header's VIEWPOINT does not have 7 numbers";
    }
  }
  return "";
}

// PCL 1.13 allocates the unpacked size a binary_compressed body declares,
// and reads its fields at the offsets the header gives whether or not the
// unpacked data is that big: both must agree with the header.
std::string compressed_body_problem(const char* body, std::size_t body_bytes, std::size_t points, std::size_t data_bytes) {
  std::uint32_t sizes[2] = {0, 0};  // packed, unpacked; in the machine's order, as PCL reads them
  if (body_bytes < sizeof sizes) return "the file is truncated: no compressed body after the header";
  std::memcpy(sizes, body, sizeof sizes);
  if (sizes[0] > body_bytes - sizeof sizes)
    return "the file is truncated: its compressed body declares " + std::to_string(sizes[0]) + " bytes but " +
           std::to_string(body_bytes - sizeof sizes) + " follow it";
  if (sizes[1] != data_bytes)
    return "the compressed body unpacks to " + std::to_string(sizes[1]) + " bytes, not the " + std::to_string(data_bytes) +
           " that the header's " + std::to_string(points) + " points take";
  // LZF turns at most 3 bytes into 264: anything more is no LZF body.
  if (sizes[1] / 88 > sizes[0] + 1)
    return "the compressed body claims to unpack " + std::to_string(sizes[0]) + " bytes into " + std::to_string(sizes[1]) +
           ", more than LZF can";
  return "";
}


}  // namespace

// The next line of `text` from `at`, as std::getline gives it (without
// its '\n'; the last one may have none). False at the end.
bool next_line(std::string_view text, std::size_t& at, std::string_view& line) {
  if (at >= text.size()) return false;
  const std::size_t end = std::min(text.find('\n', at), text.size());
  line = text.substr(at, end - at);
  at = end + 1;
  return true;
}

// The header at the start of `text`, which is the file (of `file_size`
// bytes) or its beginning, and the body's size against it.
std::string parse_header(std::string_view text, std::size_t file_size, PcdLayout& layout) {
  const std::string_view file = text;
  std::map<std::string, std::vector<std::string>> fields;
  std::size_t at = 0;
  bool data_seen = false;
  int line_number = 0;
  std::string_view view;
  for (int n = 0; n < 64 && next_line(file, at, view); ++n) {
    ++line_number;
    std::string line(view);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    // PCL splits header lines on spaces and tabs alone, and skips a line
    // that begins with one: such lines would be read otherwise here.
    const std::string where = "line " + std::to_string(line_number) + " of the header: ";
    if (line[0] == ' ' || line[0] == '\t') return where + "it begins with a space";
    for (const char c : line)
      if (static_cast<unsigned char>(c) < 32 && c != '\t') return where + "it holds a control character";
    std::istringstream words(line);
    std::string key;
    words >> key;
    std::vector<std::string> values;
    for (std::string w; words >> w;) values.push_back(w);
    static const char* known[] = {"VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
    bool is_known = false;
    for (const char* k : known) is_known = is_known || key == k;
    if (!is_known) return "not a PCD header (unexpected '" + key.substr(0, 40) + "')";
    // PCL sizes the fields by FIELDS and indexes them by the lines after it.
    if (fields.count(key)) return where + key + " a second time";
    if ((key == "SIZE" || key == "TYPE" || key == "COUNT") && !fields.count("FIELDS")) return where + key + " before FIELDS";
    fields[key] = values;
    if (key == "DATA") {
      data_seen = true;
      break;
    }
  }
  if (!data_seen) return "not a PCD file (no DATA line in its header)";
  for (const char* required : {"FIELDS", "SIZE", "TYPE", "WIDTH", "POINTS"})
    if (!fields.count(required) || fields[required].empty()) return std::string("the PCD header has no ") + required;
  const std::size_t n_fields = fields["FIELDS"].size();
  if (fields["SIZE"].size() != n_fields || fields["TYPE"].size() != n_fields ||
      (fields.count("COUNT") && fields["COUNT"].size() != n_fields))
    return "the PCD header's FIELDS, SIZE, TYPE and COUNT disagree in length";
  const std::string values = header_values_problem(fields);
  if (!values.empty()) return values;
  const std::string data = fields["DATA"].empty() ? "" : fields["DATA"][0];
  if (data != "ascii" && data != "binary" && data != "binary_compressed")
    return "unknown PCD DATA encoding '" + data + "'";
  // header_values_problem has checked every SIZE, TYPE, COUNT and POINTS.
  layout.data = data;
  layout.names = fields["FIELDS"];
  for (std::size_t i = 0; i < n_fields; ++i) {
    const std::size_t size = std::stoul(fields["SIZE"][i]);
    const std::size_t count = fields.count("COUNT") ? std::stoul(fields["COUNT"][i]) : 1;
    layout.types.push_back(fields["TYPE"][i][0]);
    layout.sizes.push_back(size);
    layout.counts.push_back(count);
    layout.in_point.push_back(layout.point_bytes);
    layout.in_row.push_back(layout.value_names.size());
    layout.point_bytes += size * count;
    layout.row_values += count;
    for (std::size_t k = 0; k < count && layout.value_names.size() < kRowValues; ++k) layout.value_names.push_back(layout.names[i]);
  }
  layout.points = std::stoul(fields["POINTS"][0]);
  layout.header_ended = at <= file.size();
  layout.header_bytes = std::min(at, file.size());
  layout.header_lines = line_number;
  std::size_t data_bytes = 0;
  if (__builtin_mul_overflow(layout.points, layout.point_bytes, &data_bytes))
    return "the PCD header declares " + fields["POINTS"][0] + " points, more than any file holds";
  const std::size_t body_bytes = file_size - layout.header_bytes;
  if (data == "binary" && body_bytes < data_bytes)
    return "the file is truncated: its header declares " + std::to_string(layout.points) + " points (" +
           std::to_string(data_bytes) + " bytes) but " + std::to_string(body_bytes) + " bytes follow it";
  if (data == "binary_compressed")
    return compressed_body_problem(file.data() + layout.header_bytes, std::min(body_bytes, file.size() - layout.header_bytes),
                                   layout.points, data_bytes);
  return "";
}

Wanted wanted_fields(const std::string& path, const PcdLayout& layout) {
  auto find = [&](const char* name) -> int {
    for (std::size_t k = 0; k < layout.names.size(); ++k)
      if (layout.names[k] == name) return static_cast<int>(k);
    return -1;
  };
  Wanted wanted;
  const char* coordinates[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i) {
    const int k = find(coordinates[i]);
    if (k < 0) {
      std::string all;
      for (const auto& f : layout.names) all += (all.empty() ? "" : " ") + f;
      throw std::runtime_error(path + ": the file has no '" + coordinates[i] + "' coordinate (its fields: " + all + ")");
    }
    if (layout.counts[k] != 1)
      throw std::runtime_error(path + ": field '" + coordinates[i] + "' holds " + std::to_string(layout.counts[k]) +
                               " values a point, not one coordinate");
    wanted.field[i] = k;
  }
  const char* normal_names[3] = {"normal_x", "normal_y", "normal_z"};
  int normals[3];
  for (int i = 0; i < 3; ++i) {
    normals[i] = find(normal_names[i]);
    if (normals[i] < 0 || layout.counts[normals[i]] != 1) return wanted;
  }
  for (int i = 0; i < 3; ++i) wanted.field[3 + i] = normals[i];
  return wanted;
}

// PCL's PCDReader reads a word as 0, a short row with zeros and a long one
// as all zeros, and says nothing (or only on its console): every row is
// checked here, and read into `cloud` when one is given. Lines are cut in
// place (`text` is the file's own buffer, NUL-terminated).
std::string ascii_body(char* text, std::size_t size, const PcdLayout& layout, const Wanted* wanted, PointCloud* cloud) {
  const std::vector<std::string>& value_names = layout.value_names;
  // Past the cap a field's place in a row (in_row) lies beyond value_names.
  if (layout.row_values > value_names.size())
    return "the header declares " + std::to_string(layout.row_values) + " values a point, more than the " +
           std::to_string(kRowValues) + " an ASCII row may have";
  // A row's value index -> where it goes (0-5: x y z nx ny nz), or -1.
  std::vector<int> target(value_names.size(), -1);
  for (int t = 0; wanted && t < 6; ++t)
    if (wanted->field[t] >= 0) target[layout.in_row[wanted->field[t]]] = t;
  std::vector<bool> single_float(value_names.size(), false);
  for (std::size_t k = 0; k < layout.names.size(); ++k)
    single_float[layout.in_row[k]] = layout.types[k] == 'F' && layout.sizes[k] == 4;
  if (cloud) {
    // Not what the header declares, which a few bytes can make 10^15: a
    // row takes two bytes at least ("1\n"), so the body holds no more.
    const std::size_t rows = std::min(layout.points, (size - layout.header_bytes) / 2 + 1);
    cloud->points.reserve(rows);
    if (wanted->normals()) cloud->normals.reserve(rows);
  }
  std::size_t at = layout.header_bytes, rows = 0;
  int line_number = layout.header_lines;
  std::string word;
  while (rows < layout.points && at < size) {
    char* line = text + at;
    char* end = static_cast<char*>(std::memchr(line, '\n', size - at));
    if (!end) end = text + size;  // the buffer's own NUL ends the last line
    *end = '\0';
    at = static_cast<std::size_t>(end - text) + 1;
    ++line_number;
    // Blank by its length, not strlen: a NUL inside a row is no number.
    if (std::find_if(line, end, [](char c) { return c != ' ' && c != '\t' && c != '\r'; }) == end) continue;
    ++rows;
    auto where = [&] { return "line " + std::to_string(line_number) + " (point " + std::to_string(rows) + "): "; };
    const char* cursor = line;
    double value = 0;
    float row[6] = {0, 0, 0, 0, 0, 0};
    for (std::size_t v = 0; v < value_names.size(); ++v) {
      const char* start = cursor;
      if (next_ascii_number(cursor, value, word)) {
        // A float field read as float, so that it rounds as written.
        if (target[v] >= 0) row[target[v]] = single_float[v] ? std::strtof(start, nullptr) : static_cast<float>(value);
        continue;
      }
      if (word.empty())
        return where() + "too few values: none for field '" + value_names[v] + "' (the header declares " +
               std::to_string(value_names.size()) + " a point)";
      return where() + "'" + word.substr(0, 40) + "' is not a number (field '" + value_names[v] + "')";
    }
    if (next_ascii_number(cursor, value, word) || !word.empty())
      return where() + "more values than the " + std::to_string(value_names.size()) + " a point has by its header";
    if (cloud) {
      cloud->points.emplace_back(row[0], row[1], row[2]);
      if (wanted->normals()) cloud->normals.emplace_back(row[3], row[4], row[5]);
    }
  }
  if (rows < layout.points)
    return "the file is truncated: it ends after " + std::to_string(rows) + " of the " + std::to_string(layout.points) +
           " points its header declares";
  return "";
}

}  // namespace pcd

std::string pcd_header_problem(const std::string& path) {
  FileBytes file(path);
  pcd::PcdLayout layout;
  const std::string problem = pcd::parse_header(std::string_view(file.data(), file.size()), file.size(), layout);
  if (!problem.empty() || layout.data != "ascii") return problem;
  return pcd::ascii_body(file.data(), file.size(), layout, nullptr, nullptr);
}

}  // namespace ladderflow
