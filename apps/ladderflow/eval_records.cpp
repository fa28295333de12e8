#include "eval_records.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "eval_scene_facts.hpp"
#include "ladderflow/errors.hpp"
#include "pose_metrics.hpp"
#include "result_json.hpp"

namespace fs = std::filesystem;

namespace ladderflow::cli {

namespace {

bool is_truth_file(const fs::path& path) {
  const std::string name = path.filename().string();
  return name.size() > 11 && name.substr(name.size() - 11) == ".truth.json";
}

std::vector<fs::path> truth_files(const fs::path& dir) {
  std::vector<fs::path> truths;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec))
    if (is_truth_file(entry.path())) truths.push_back(entry.path());
  std::sort(truths.begin(), truths.end());
  return truths;
}

// The truth's gravity direction in the sensor frame; a truth file written
// before it was recorded has the sensor's angles (pitch at least) instead.
Eigen::Vector3d truth_gravity(const nlohmann::json& truth) {
  if (truth.contains("gravity_sensor")) {
    const auto& g = truth.at("gravity_sensor");
    return Eigen::Vector3d(g.at(0).get<double>(), g.at(1).get<double>(), g.at(2).get<double>());
  }
  const auto sensor = truth.value("sensor", nlohmann::json::object());
  auto angle = [&](const char* key) { return sensor.value(key, 0.0) * M_PI / 180.0; };
  const Eigen::Matrix3d floor_sensor = (Eigen::AngleAxisd(angle("yaw_deg"), Eigen::Vector3d::UnitZ()) *
                                        Eigen::AngleAxisd(angle("pitch_deg"), Eigen::Vector3d::UnitY()) *
                                        Eigen::AngleAxisd(angle("roll_deg"), Eigen::Vector3d::UnitX()))
                                           .toRotationMatrix();
  return floor_sensor.transpose() * Eigen::Vector3d(0, 0, -1);
}

EvalScene read_scene(const fs::path& truth_path) {
  EvalScene scene;
  scene.truth_path = truth_path.string();
  scene.name = truth_path.filename().string();
  scene.name = scene.name.substr(0, scene.name.size() - 11);
  try {
    std::ifstream in(truth_path);
    scene.truth = nlohmann::json::parse(in);
    const nlohmann::json& truth = scene.truth;
    scene.scan = (truth_path.parent_path() / truth.at("scan").get<std::string>()).string();
    scene.has_ladder = !truth.at("ladders").empty();
    scene.name = truth.at("name").get<std::string>();
    scene.gravity_sensor = truth_gravity(truth).normalized();
    scene.tilt_deg = truth.contains("tilt_deg")
                         ? truth["tilt_deg"].get<double>()
                         : std::acos(std::clamp(-scene.gravity_sensor.z(), -1.0, 1.0)) * 180.0 / M_PI;
    scene.sensor_type = truth.value("sensor", nlohmann::json::object()).value("type", scene.sensor_type);
    if (truth.contains("T_floor_sensor")) scene.sensor_height_m = matrix_from_json(truth["T_floor_sensor"])(2, 3);
    if (scene.has_ladder) {
      const auto& ladder = truth["ladders"][0];
      matrix_from_json(ladder.at("T_sensor_model"));
      scene.mounting = ladder.value("mounting", std::string("free"));
      scene.wall = ladder.value("wall", scene.wall);
      if (ladder.contains("model_file"))
        scene.model_file = (truth_path.parent_path() / ladder["model_file"].get<std::string>()).string();
    }
  } catch (const std::exception& e) {
    scene.error = truth_path.string() + ": cannot read the truth file: " + e.what();
  }
  return scene;
}

// The half turn about the model's z axis: a straight ladder with its rungs
// midway in the rails looks the same turned round (conventions.md).
std::vector<Eigen::Matrix4d> default_symmetries() {
  Eigen::Matrix4d half = Eigen::Matrix4d::Identity();
  half(0, 0) = -1;
  half(1, 1) = -1;
  return {Eigen::Matrix4d::Identity(), half};
}

nlohmann::json base_record(const EvalScene& scene, std::size_t graph_index, const std::string& graph_path, int repeat) {
  nlohmann::json r{{"index", scene.index},
                   {"name", scene.name},
                   {"truth", scene.truth_path},
                   {"repeat", repeat},
                   {"graph", graph_path},
                   {"graph_index", graph_index},
                   {"has_ladder", scene.has_ladder},
                   {"tilt_deg", scene.tilt_deg},
                   {"sensor_type", scene.sensor_type},
                   {"mounting", scene.mounting},
                   {"wall", scene.wall}};
  if (!scene.sequence.empty()) r["sequence"] = scene.sequence;
  // Distance, view angle and noise, for the breakdowns and --report.
  if (scene.error.empty()) {
    const nlohmann::json facts = scene_facts(scene.truth);
    for (const auto& fact : facts.items()) r[fact.key()] = fact.value();
  }
  return r;
}

}  // namespace

std::vector<EvalScene> list_scenes(const std::string& dir, bool sequences) {
  std::vector<std::pair<std::string, fs::path>> found;  // sequence, truth file
  for (const auto& truth : truth_files(dir)) found.emplace_back(sequences ? dir : "", truth);
  if (found.empty()) {  // a folder of sequence folders
    std::vector<fs::path> folders;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec))
      if (entry.is_directory()) folders.push_back(entry.path());
    std::sort(folders.begin(), folders.end());
    for (const auto& folder : folders)
      for (const auto& truth : truth_files(folder)) found.emplace_back(sequences ? folder.string() : "", truth);
  }
  if (found.empty())
    throw UsageError(dir + ": no *.truth.json files (make them with ladderflow simulate)");
  std::vector<EvalScene> scenes;
  for (const auto& entry : found) {
    EvalScene scene = read_scene(entry.second);
    scene.index = scenes.size();
    scene.sequence = entry.first;
    scenes.push_back(std::move(scene));
  }
  return scenes;
}

std::string vector_text(const Eigen::Vector3d& v) {
  const Eigen::Vector3d u = v + Eigen::Vector3d::Zero();  // -0 becomes 0
  char text[96];
  std::snprintf(text, sizeof(text), "[%.9g, %.9g, %.9g]", u.x(), u.y(), u.z());
  return text;
}

ParamMap run_params(const EvalScene& scene, const ParamMap& base, int base_seed, int repeat, FromTruth from_truth) {
  ParamMap params = base;
  params["scene"] = scene.scan;
  params["seed"] = std::to_string(base_seed + repeat);
  // The scan's own ladder, when it is not the default model: a tall fixed
  // ladder must be matched against itself.
  if (!scene.model_file.empty()) params["model"] = scene.model_file;
  if (from_truth.gravity) params["gravity"] = vector_text(scene.gravity_sensor);
  if (from_truth.sensor_height && std::isfinite(scene.sensor_height_m)) {
    char height[32];
    std::snprintf(height, sizeof(height), "%.9g", scene.sensor_height_m);
    params["sensor_height"] = height;
  }
  return params;
}

nlohmann::json score_run(const EvalScene& scene, const ScanOutcome& outcome, std::size_t graph_index,
                         const std::string& graph_path, int repeat) {
  const nlohmann::json& json = outcome.json;
  const RunResult& result = outcome.result;
  nlohmann::json r = base_record(scene, graph_index, graph_path, repeat);
  r["status"] = "ok";
  const bool found = json["found"].get<bool>();
  r["found"] = found;
  r["score"] = json["score"].is_number() ? json["score"] : nlohmann::json(nullptr);
  // Why the graph found the ladder or not, when it says (graphs/ladder.yaml's verification does).
  const nlohmann::json outputs = json.value("outputs", nlohmann::json::object());
  if (outputs.is_object() && outputs.contains("reason") && outputs["reason"].is_string()) r["reason"] = outputs["reason"];
  double no_io = result.total_ms;
  nlohmann::json node_ms = nlohmann::json::object();
  std::map<std::string, double> per_node;
  for (const auto& pass : result.passes)
    for (const auto& node : pass.runs) {
      per_node[node.node] += node.ms;
      if (node.type.rfind("io.", 0) == 0) no_io -= node.ms;
    }
  for (const auto& entry : per_node) node_ms[entry.first] = entry.second;
  r["time_ms"] = result.total_ms;
  r["time_without_io_ms"] = no_io;
  r["node_ms"] = node_ms;
  if (json.contains("track")) r["track"] = json["track"];

  bool success = !scene.has_ladder && !found;
  if (scene.has_ladder && !json["T_sensor_model"].is_null()) {
    std::vector<Eigen::Matrix4d> symmetries = default_symmetries();
    const Value model = result.output(*outcome.graph, "model");
    if (!model.empty() && model.type() == PortType::Model) symmetries = model.get<Model>().symmetries;
    const Eigen::Matrix4d true_pose = matrix_from_json(scene.truth["ladders"][0]["T_sensor_model"]);
    const eval::PoseError error = eval::pose_error(matrix_from_json(json["T_sensor_model"]), true_pose, symmetries);
    r["position_error_m"] = error.position_m;
    r["position_error_xyz_m"] = {error.position_xyz_m.x(), error.position_xyz_m.y(), error.position_xyz_m.z()};
    r["rotation_error_deg"] = error.rotation_deg;
    r["yaw_error_deg"] = error.yaw_deg;
    nlohmann::json passes = nlohmann::json::array();
    for (const auto& pass : json["passes"]) {
      if (pass["T_sensor_model"].is_null()) continue;
      const eval::PoseError e = eval::pose_error(matrix_from_json(pass["T_sensor_model"]), true_pose, symmetries);
      passes.push_back({{"position_error_m", e.position_m}, {"rotation_error_deg", e.rotation_deg}});
    }
    r["pass_errors"] = passes;
    success = found && eval::is_success(error);
    // A result that says its origin along the rails is ambiguous (neither
    // end of the rails in view) by a step: is it right but for whole steps?
    // Success stays the conventions' test; this says what kind of miss it is.
    const nlohmann::json origin = json.value("origin", nlohmann::json::object());
    if (origin.is_object() && origin.contains("along_rails")) {
      r["origin_along_rails"] = origin["along_rails"];
      const double step = origin.value("step_m", 0.0);
      if (found && !success && origin["along_rails"] == "ambiguous" && step > 0) {
        const Eigen::Matrix4d estimate = matrix_from_json(json["T_sensor_model"]);
        bool right_but_for_steps = false;
        for (int k = -30; k <= 30 && !right_but_for_steps; ++k) {
          Eigen::Matrix4d moved = estimate;
          moved.topRightCorner<3, 1>() += k * step * estimate.block<3, 1>(0, 2);
          right_but_for_steps = eval::is_success(eval::pose_error(moved, true_pose, symmetries));
        }
        r["right_but_for_origin_steps"] = right_but_for_steps;
      }
    }
  }
  r["success"] = success;
  return r;
}

nlohmann::json failed_run(const EvalScene& scene, std::size_t graph_index, const std::string& graph_path, int repeat,
                          const std::string& error) {
  nlohmann::json r = base_record(scene, graph_index, graph_path, repeat);
  r["status"] = "failed";
  r["error"] = error;
  r["found"] = false;
  r["success"] = false;
  return r;
}

std::string record_key(const nlohmann::json& record) {
  return std::to_string(record.value("index", 0)) + "/" + std::to_string(record.value("repeat", 0)) + "/" +
         std::to_string(record.value("graph_index", 0));
}

void sort_records(std::vector<nlohmann::json>& records) {
  auto key = [](const nlohmann::json& r) {
    return std::make_tuple(r.value("index", std::size_t(0)), r.value("repeat", 0), r.value("graph_index", std::size_t(0)));
  };
  std::stable_sort(records.begin(), records.end(),
                   [&](const nlohmann::json& a, const nlohmann::json& b) { return key(a) < key(b); });
}

}  // namespace ladderflow::cli
