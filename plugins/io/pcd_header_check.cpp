#include "pcd_header_check.hpp"

#include "ascii_number.hpp"

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <stdexcept>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace ladderflow {

namespace {

// PCL's PCDReader reads a word as 0, a short row with zeros and a long one
// as all zeros, and says nothing (or only on its console).
std::string ascii_body_problem(std::istream& in, int line_number, std::size_t points,
                               const std::vector<std::string>& value_names) {
  std::string line, word;
  std::size_t rows = 0;
  while (rows < points && std::getline(in, line)) {
    ++line_number;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    ++rows;
    const std::string at = "line " + std::to_string(line_number) + " (point " + std::to_string(rows) + "): ";
    const char* cursor = line.c_str();
    double value = 0;
    for (const std::string& field : value_names) {
      if (next_ascii_number(cursor, value, word)) continue;
      if (word.empty())
        return at + "too few values: none for field '" + field + "' (the header declares " +
               std::to_string(value_names.size()) + " a point)";
      return at + "'" + word.substr(0, 40) + "' is not a number (field '" + field + "')";
    }
    if (next_ascii_number(cursor, value, word) || !word.empty())
      return at + "more values than the " + std::to_string(value_names.size()) + " a point has by its header";
  }
  if (rows < points)
    return "the file is truncated: it ends after " + std::to_string(rows) + " of the " + std::to_string(points) +
           " points its header declares";
  return "";
}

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
std::string compressed_body_problem(std::istream& in, std::size_t body_bytes, std::size_t points, std::size_t data_bytes) {
  std::uint32_t sizes[2] = {0, 0};  // packed, unpacked; in the machine's order, as PCL reads them
  if (body_bytes < sizeof sizes || !in.read(reinterpret_cast<char*>(sizes), sizeof sizes))
    return "the file is truncated: no compressed body after the header";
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

namespace {

// The header's fields, with where each lies in a point (binary), in the
// field-after-field block (binary_compressed) and in an ASCII row.
struct PcdLayout {
  std::string data;
  std::vector<std::string> names;
  std::vector<char> types;
  std::vector<std::size_t> sizes, counts;
  std::size_t points = 0, point_bytes = 0, header_bytes = 0;
};

std::string check(const std::string& path, PcdLayout* layout) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open the file";
  std::map<std::string, std::vector<std::string>> fields;
  std::string line;
  std::size_t header_bytes = 0;
  bool data_seen = false;
  int line_number = 0;
  for (int n = 0; n < 64 && std::getline(in, line); ++n) {
    ++line_number;
    header_bytes += line.size() + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    // PCL splits header lines on spaces and tabs alone, and skips a line
    // that begins with one: such lines would be read otherwise here.
    const std::string at = "line " + std::to_string(line_number) + " of the header: ";
    if (line[0] == ' ' || line[0] == '\t') return at + "it begins with a space";
    for (const char c : line)
      if (static_cast<unsigned char>(c) < 32 && c != '\t') return at + "it holds a control character";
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
    if (fields.count(key)) return at + key + " a second time";
    if ((key == "SIZE" || key == "TYPE" || key == "COUNT") && !fields.count("FIELDS")) return at + key + " before FIELDS";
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
  std::size_t point_bytes = 0, points = 0;
  std::vector<std::string> value_names;  // a row's values, a field of COUNT n giving n
  try {
    for (std::size_t i = 0; i < n_fields; ++i) {
      const std::size_t size = std::stoul(fields["SIZE"][i]);
      const std::size_t count = fields.count("COUNT") ? std::stoul(fields["COUNT"][i]) : 1;
      if (size != 1 && size != 2 && size != 4 && size != 8) return "the PCD header has a field SIZE of " + fields["SIZE"][i];
      if (count > 100000) return "the PCD header has a field COUNT of " + fields["COUNT"][i].substr(0, 40);
      point_bytes += size * count;
      for (std::size_t k = 0; k < count && value_names.size() < 100000; ++k) value_names.push_back(fields["FIELDS"][i]);
    }
    points = std::stoul(fields["POINTS"][0]);
  } catch (const std::exception&) {
    return "the PCD header has a SIZE, COUNT or POINTS that is not a number";
  }
  std::size_t data_bytes = 0;
  if (__builtin_mul_overflow(points, point_bytes, &data_bytes))
    return "the PCD header declares " + fields["POINTS"][0] + " points, more than any file holds";
  const auto file_bytes = std::filesystem::file_size(path);
  const std::size_t body_bytes = file_bytes > header_bytes ? file_bytes - header_bytes : 0;
  if (layout) {
    layout->data = data;
    layout->names = fields["FIELDS"];
    for (std::size_t i = 0; i < n_fields; ++i) {
      layout->types.push_back(fields["TYPE"][i][0]);
      layout->sizes.push_back(std::stoul(fields["SIZE"][i]));
      layout->counts.push_back(fields.count("COUNT") ? std::stoul(fields["COUNT"][i]) : 1);
    }
    layout->points = points;
    layout->point_bytes = point_bytes;
    layout->header_bytes = header_bytes;
  }
  if (data == "binary" && body_bytes < data_bytes)
    return "the file is truncated: its header declares " + std::to_string(points) + " points (" +
           std::to_string(data_bytes) + " bytes) but " + std::to_string(body_bytes) + " bytes follow it";
  if (data == "binary_compressed") return compressed_body_problem(in, body_bytes, points, data_bytes);
  if (data == "ascii") return ascii_body_problem(in, line_number, points, value_names);
  return "";
}

// One value of `type` and `size` at `bytes` (little-endian, as PCL writes
// on this machine), rounded once to float.
float binary_value(const unsigned char* bytes, char type, std::size_t size) {
  auto load = [&](auto value) { std::memcpy(&value, bytes, sizeof value); return static_cast<float>(value); };
  if (type == 'F') return size == 4 ? load(float{}) : load(double{});
  if (type == 'I') return size == 1 ? load(std::int8_t{}) : size == 2 ? load(std::int16_t{}) : load(std::int32_t{});
  return size == 1 ? load(std::uint8_t{}) : size == 2 ? load(std::uint16_t{}) : load(std::uint32_t{});
}

// LZF, as PCL writes binary_compressed bodies: literal runs and back
// references. False on anything that would read or write out of bounds.
bool lzf_unpack(const unsigned char* in, std::size_t in_size, unsigned char* out, std::size_t out_size) {
  std::size_t ip = 0, op = 0;
  while (ip < in_size) {
    const unsigned control = in[ip++];
    if (control < 32) {
      const std::size_t length = control + 1;
      if (ip + length > in_size || op + length > out_size) return false;
      std::memcpy(out + op, in + ip, length);
      ip += length, op += length;
      continue;
    }
    std::size_t length = control >> 5;
    if (length == 7) {
      if (ip >= in_size) return false;
      length += in[ip++];
    }
    if (ip >= in_size) return false;
    const std::size_t back = ((control & 0x1f) << 8) + in[ip++] + 1;
    length += 2;
    if (back > op || op + length > out_size) return false;
    for (std::size_t k = 0; k < length; ++k, ++op) out[op] = out[op - back];  // may overlap: byte by byte
  }
  return op == out_size;
}

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw std::runtime_error(path + ": malformed pcd file: " + what);
}

std::vector<unsigned char> body_of(const std::string& path, std::size_t offset) {
  std::ifstream in(path, std::ios::binary);
  in.seekg(static_cast<std::streamoff>(offset));
  return std::vector<unsigned char>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

std::string pcd_header_problem(const std::string& path) { return check(path, nullptr); }

PcdCloud read_pcd_file(const std::string& path) {
  PcdLayout layout;
  const std::string problem = check(path, &layout);
  if (!problem.empty()) fail(path, problem);
  PcdCloud cloud;
  cloud.fields = layout.names;
  cloud.counts = layout.counts;
  cloud.columns.resize(layout.names.size());
  const std::size_t n = layout.points;
  // Where field k starts: in a point's bytes, in the compressed body's
  // blocks (one field after the other), in an ASCII row's values.
  std::vector<std::size_t> in_point(layout.names.size()), in_row(layout.names.size());
  for (std::size_t k = 1; k < layout.names.size(); ++k) {
    in_point[k] = in_point[k - 1] + layout.sizes[k - 1] * layout.counts[k - 1];
    in_row[k] = in_row[k - 1] + layout.counts[k - 1];
  }
  if (layout.data == "ascii") {
    std::ifstream in(path, std::ios::binary);
    in.seekg(static_cast<std::streamoff>(layout.header_bytes));
    std::string line;
    std::vector<std::string> words;
    for (std::size_t row = 0; row < n && std::getline(in, line);) {
      std::istringstream split(line);
      words.assign(std::istream_iterator<std::string>(split), std::istream_iterator<std::string>());
      if (words.empty()) continue;  // checked: blank lines aside, every row is whole
      for (std::size_t k = 0; k < layout.names.size(); ++k) {
        if (layout.counts[k] != 1) continue;
        if (in_row[k] >= words.size()) fail(path, "a row has fewer values than its header declares");
        const char* text = words[in_row[k]].c_str();
        // A float field read as float, so that it rounds as written.
        cloud.columns[k].push_back(layout.types[k] == 'F' && layout.sizes[k] == 4 ? std::strtof(text, nullptr)
                                                                                  : static_cast<float>(std::strtod(text, nullptr)));
      }
      ++row;
    }
    return cloud;
  }
  std::vector<unsigned char> body = body_of(path, layout.header_bytes);
  if (layout.data == "binary_compressed") {
    std::uint32_t sizes[2];
    std::memcpy(sizes, body.data(), sizeof sizes);  // checked: present and consistent
    std::vector<unsigned char> unpacked(sizes[1]);
    if (!lzf_unpack(body.data() + sizeof sizes, sizes[0], unpacked.data(), unpacked.size()))
      fail(path, "the compressed body is not valid LZF data");
    body = std::move(unpacked);
  }
  for (std::size_t k = 0; k < layout.names.size(); ++k) {
    if (layout.counts[k] != 1) continue;
    auto& column = cloud.columns[k];
    column.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t at = layout.data == "binary" ? i * layout.point_bytes + in_point[k] : n * in_point[k] + i * layout.sizes[k];
      column.push_back(binary_value(&body[at], layout.types[k], layout.sizes[k]));
    }
  }
  return cloud;
}

}  // namespace ladderflow
