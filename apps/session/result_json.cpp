#include "result_json.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "ladderflow/errors.hpp"

namespace fs = std::filesystem;

namespace ladderflow {

nlohmann::json matrix_to_json(const Eigen::Matrix4d& matrix) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r) rows.push_back({matrix(r, 0), matrix(r, 1), matrix(r, 2), matrix(r, 3)});
  return rows;
}

Eigen::Matrix4d matrix_from_json(const nlohmann::json& rows) {
  Eigen::Matrix4d m;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = rows.at(r).at(c).get<double>();
  return m;
}

nlohmann::json value_to_json(const Value& value) {
  if (value.empty()) return nullptr;
  switch (value.type()) {
    case PortType::Scalar: return value.get<double>();
    case PortType::Integer: return value.get<std::int64_t>();
    case PortType::Boolean: return value.get<bool>();
    case PortType::String: {
      // A string holding a JSON object (geometry.ladder_description) goes
      // in as that object.
      const auto& text = value.get<std::string>();
      if (!text.empty() && text.front() == '{') {
        auto parsed = nlohmann::json::parse(text, nullptr, false);
        if (!parsed.is_discarded()) return parsed;
      }
      return text;
    }
    case PortType::Pose: return matrix_to_json(value.get<Pose>().matrix);
    case PortType::Box: {
      const auto& box = value.get<OrientedBox>();
      nlohmann::json rotation = nlohmann::json::array();
      for (int r = 0; r < 3; ++r) rotation.push_back({box.rotation(r, 0), box.rotation(r, 1), box.rotation(r, 2)});
      return {{"center_m", {box.center.x(), box.center.y(), box.center.z()}},
              {"size_m", {box.size.x(), box.size.y(), box.size.z()}},
              {"rotation", rotation}};
    }
    default:
      return {{"type", port_type_name(value.type())}, {"points", value.point_count()}};
  }
}

nlohmann::json result_to_json(const ValidatedGraph& graph, const RunResult& result) {
  nlohmann::json json;
  json["graph"] = graph.file;
  json["params"] = graph.params;
  auto field = [&](const char* name, int pass) { return value_to_json(result.output(graph, name, pass)); };

  const Value pose = result.output(graph, "pose");
  const Value found = result.output(graph, "found");
  json["found"] = !found.empty() && found.type() == PortType::Boolean ? found.get<bool>() : !pose.empty();
  json["T_sensor_model"] = value_to_json(pose);
  json["score"] = field("score", 0);

  nlohmann::json passes = nlohmann::json::array();
  nlohmann::json notes = nlohmann::json::array();
  std::map<std::string, double> per_node;
  for (std::size_t p = 0; p < result.passes.size(); ++p) {
    const int pass = static_cast<int>(p) + 1;
    nlohmann::json entry{{"pass", pass}, {"T_sensor_model", field("pose", pass)}, {"score", field("score", pass)},
                         {"ms", result.passes[p].ms}};
    nlohmann::json outputs = nlohmann::json::object();
    for (const auto& out : graph.outputs) outputs[out.name] = field(out.name.c_str(), pass);
    entry["outputs"] = outputs;
    nlohmann::json nodes = nlohmann::json::object();
    for (const auto& run : result.passes[p].runs) {
      nodes[run.node] = run.ms;
      per_node[run.node] += run.ms;
      for (const auto& note : run.notes) notes.push_back("pass " + std::to_string(pass) + ", " + run.node + ": " + note);
    }
    entry["node_ms"] = nodes;
    passes.push_back(entry);
  }
  json["passes"] = passes;
  nlohmann::json outputs = nlohmann::json::object();
  for (const auto& out : graph.outputs) outputs[out.name] = field(out.name.c_str(), 0);
  json["outputs"] = outputs;
  // What a robot reads first: the ladder's description, the gravity the
  // graph used and whether the origin along the rails is decided.
  for (const char* name : {"ladder", "gravity", "origin"})
    if (outputs.contains(name)) json[name] = outputs[name];
  json["notes"] = notes;
  json["timing_ms"] = {{"total", result.total_ms}, {"per_node", per_node}};
  return json;
}

void check_output_path(const std::string& path) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw UsageError(path + ": cannot write the result: folder " + dir.string() + " does not exist");
  if (fs::is_directory(target, ec)) throw UsageError(path + ": cannot write the result: it is a folder");
}

void write_json_atomically(const std::string& path, const nlohmann::json& json) {
  const fs::path target(path);
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const fs::path temporary = dir / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()));
  {
    std::ofstream out(temporary);
    out << json.dump(2) << "\n";
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(temporary, ec);
      throw RunError(path + ": cannot write the result file");
    }
  }
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw RunError(path + ": cannot move the result file into place: " + ec.message());
  }
}

}  // namespace ladderflow
