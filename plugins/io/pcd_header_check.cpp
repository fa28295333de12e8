#include "pcd_header_check.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace ladderflow {

std::string pcd_header_problem(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot open the file";
  std::map<std::string, std::vector<std::string>> fields;
  std::string line;
  std::size_t header_bytes = 0;
  bool data_seen = false;
  for (int n = 0; n < 64 && std::getline(in, line); ++n) {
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
  try {
    for (std::size_t i = 0; i < n_fields; ++i) {
      const std::size_t size = std::stoul(fields["SIZE"][i]);
      const std::size_t count = fields.count("COUNT") ? std::stoul(fields["COUNT"][i]) : 1;
      if (size != 1 && size != 2 && size != 4 && size != 8) return "the PCD header has a field SIZE of " + fields["SIZE"][i];
      point_bytes += size * count;
    }
    points = std::stoul(fields["POINTS"][0]);
  } catch (const std::exception&) {
    return "the PCD header has a SIZE, COUNT or POINTS that is not a number";
  }
  if (data == "binary") {
    const auto file_bytes = std::filesystem::file_size(path);
    if (file_bytes < header_bytes + points * point_bytes)
      return "the file is truncated: its header declares " + std::to_string(points) + " points (" +
             std::to_string(points * point_bytes) + " bytes) but " + std::to_string(file_bytes - header_bytes) +
             " bytes follow it";
  }
  return "";
}

}  // namespace ladderflow
