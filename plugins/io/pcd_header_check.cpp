#include "pcd_header_check.hpp"

#include "ascii_number.hpp"

#include <cstdint>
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

std::string pcd_header_problem(const std::string& path) {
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
    std::istringstream words(line);
    std::string key;
    words >> key;
    std::vector<std::string> values;
    for (std::string w; words >> w;) values.push_back(w);
    static const char* known[] = {"VERSION", "FIELDS", "SIZE", "TYPE", "COUNT", "WIDTH", "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};
    bool is_known = false;
    for (const char* k : known) is_known = is_known || key == k;
    if (!is_known) return "not a PCD header (unexpected '" + key.substr(0, 40) + "')";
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
  if (data == "binary" && body_bytes < data_bytes)
    return "the file is truncated: its header declares " + std::to_string(points) + " points (" +
           std::to_string(data_bytes) + " bytes) but " + std::to_string(body_bytes) + " bytes follow it";
  if (data == "binary_compressed") return compressed_body_problem(in, body_bytes, points, data_bytes);
  if (data == "ascii") return ascii_body_problem(in, line_number, points, value_names);
  return "";
}

}  // namespace ladderflow
