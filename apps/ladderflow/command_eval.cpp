// ladderflow eval: runs a graph over simulated scans and scores each
// against its truth file (docs/evaluation.md).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command_line.hpp"
#include "commands.hpp"
#include "graph_session.hpp"
#include "ladderflow/errors.hpp"
#include "ladderflow/executor.hpp"
#include "pose_metrics.hpp"
#include "result_json.hpp"

namespace fs = std::filesystem;

namespace ladderflow::cli {

namespace {

struct SceneRun {
  std::string name;
  int repeat = 0;
  bool has_ladder = false;
  bool found = false;
  bool success = false;
  double score = 0;
  eval::PoseError error;
  bool has_error = false;
  std::vector<eval::PoseError> pass_errors;  // of each pass's pose
  // What the scan was taken with and of, for breakdowns (from the truth).
  double tilt_deg = 0;
  std::string sensor_type = "line_scanner";
  std::string mounting = "none";  // of the first ladder: free, fixed; none without a ladder
  std::string wall = "none";
  double ms = 0;           // whole graph
  double ms_no_io = 0;     // io.* nodes (file reading) left out
  std::map<std::string, double> node_ms;
};

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
double mean(const std::vector<double>& v) {
  if (v.empty()) return NAN;
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}
double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(p * v.size()) - 1));
  return v[i];
}

// The half turn about the model's z axis: a straight ladder with its rungs
// midway in the rails looks the same turned round (conventions.md).
std::vector<Eigen::Matrix4d> default_symmetries() {
  Eigen::Matrix4d half = Eigen::Matrix4d::Identity();
  half(0, 0) = -1;
  half(1, 1) = -1;
  return {Eigen::Matrix4d::Identity(), half};
}

nlohmann::json summarize(const std::string& graph_path, const std::vector<SceneRun>& runs, const std::string& dir,
                         int repeats, bool paper_table) {
  std::size_t ladder_runs = 0, ladder_ok = 0, empty_runs = 0, empty_ok = 0;
  std::vector<double> pos, rot, yaw, ex, ey, ez, times, times_no_io;
  std::map<std::string, std::vector<double>> node_times;
  for (const auto& run : runs) {
    times.push_back(run.ms);
    times_no_io.push_back(run.ms_no_io);
    for (const auto& n : run.node_ms) node_times[n.first].push_back(n.second);
    if (run.has_ladder) {
      ++ladder_runs;
      ladder_ok += run.success;
      if (run.found && run.has_error) {
        pos.push_back(run.error.position_m);
        rot.push_back(run.error.rotation_deg);
        yaw.push_back(run.error.yaw_deg);
        ex.push_back(std::abs(run.error.position_xyz_m.x()));
        ey.push_back(std::abs(run.error.position_xyz_m.y()));
        ez.push_back(std::abs(run.error.position_xyz_m.z()));
      }
    } else {
      ++empty_runs;
      empty_ok += run.success;
    }
  }
  const double success_rate = ladder_runs ? static_cast<double>(ladder_ok) / ladder_runs : NAN;
  const double rejection_rate = empty_runs ? static_cast<double>(empty_ok) / empty_runs : NAN;
  std::printf("\n%s on %s: %zu runs (%zu with a ladder, %zu without)\n", graph_path.c_str(), dir.c_str(), runs.size(),
              ladder_runs, empty_runs);
  std::printf("success rate (5 cm, 5 deg): %.1f%% (%zu/%zu)\n", 100 * success_rate, ladder_ok, ladder_runs);
  if (empty_runs) std::printf("no-ladder rejection rate:   %.1f%% (%zu/%zu)\n", 100 * rejection_rate, empty_ok, empty_runs);
  std::printf("over %zu found ladders: position error mean %.4f m, median %.4f m (|x| %.4f, |y| %.4f, |z| %.4f mean)\n",
              pos.size(), mean(pos), median(pos), mean(ex), mean(ey), mean(ez));
  std::printf("                        direction error mean %.3f deg, median %.3f deg; yaw error median %.3f deg\n",
              mean(rot), median(rot), median(yaw));
  std::printf("time: median %.1f ms, p95 %.1f ms; without file reading median %.1f ms\n", median(times),
              percentile(times, 0.95), median(times_no_io));
  std::printf("time per node (mean ms):");
  for (const auto& n : node_times) std::printf(" %s %.1f;", n.first.c_str(), mean(n.second));
  std::printf("\n");

  if (paper_table) {
    std::printf("\nPaper layout (Tables 1-3), means over %d repeat(s); sensor x is the optical axis. The paper's\n"
                "\"position error\" is horizontal (from x and y only); ours is 3D, height included:\n", repeats);
    std::printf("%-16s %-24s %-26s %-22s %-18s %-18s %s\n", "pattern", "error lateral (paper x) m",
                "error along axis (paper y) m", "horizontal error m", "position error m", "direction error deg", "found");
    std::map<std::string, std::vector<const SceneRun*>> by_scene;
    for (const auto& run : runs) by_scene[run.name].push_back(&run);
    for (const auto& entry : by_scene) {
      std::vector<double> lat, along, horizontal, p, d;
      std::size_t found = 0;
      for (const SceneRun* run : entry.second) {
        found += run->found;
        if (!run->has_error) continue;
        lat.push_back(std::abs(run->error.position_xyz_m.y()));
        along.push_back(std::abs(run->error.position_xyz_m.x()));
        horizontal.push_back(std::hypot(run->error.position_xyz_m.x(), run->error.position_xyz_m.y()));
        p.push_back(run->error.position_m);
        d.push_back(run->error.rotation_deg);
      }
      std::printf("%-16s %-24.5f %-26.5f %-22.5f %-18.5f %-18.3f %zu/%zu\n", entry.first.c_str(), mean(lat), mean(along),
                  mean(horizontal), mean(p), mean(d), found, entry.second.size());
    }
  }

  {
    nlohmann::json json;
    json["graph"] = graph_path;
    json["scenes"] = dir;
    json["repeat"] = repeats;
    json["success_rate"] = success_rate;
    json["rejection_rate"] = rejection_rate;
    json["mean_position_error_m"] = mean(pos);
    json["median_position_error_m"] = median(pos);
    json["mean_rotation_error_deg"] = mean(rot);
    json["median_rotation_error_deg"] = median(rot);
    json["median_time_ms"] = median(times);
    json["p95_time_ms"] = percentile(times, 0.95);
    json["median_time_without_io_ms"] = median(times_no_io);
    nlohmann::json per_node = nlohmann::json::object();
    for (const auto& n : node_times) per_node[n.first] = mean(n.second);
    json["mean_node_ms"] = per_node;
    nlohmann::json list = nlohmann::json::array();
    for (const auto& run : runs) {
      nlohmann::json r{{"name", run.name}, {"repeat", run.repeat}, {"has_ladder", run.has_ladder}, {"found", run.found},
                       {"success", run.success}, {"score", run.score}, {"time_ms", run.ms}, {"time_without_io_ms", run.ms_no_io},
                       {"tilt_deg", run.tilt_deg}, {"sensor_type", run.sensor_type}, {"mounting", run.mounting},
                       {"wall", run.wall}};
      if (run.has_error) {
        r["position_error_m"] = run.error.position_m;
        r["position_error_xyz_m"] = {run.error.position_xyz_m.x(), run.error.position_xyz_m.y(), run.error.position_xyz_m.z()};
        r["rotation_error_deg"] = run.error.rotation_deg;
        r["yaw_error_deg"] = run.error.yaw_deg;
        nlohmann::json passes = nlohmann::json::array();
        for (const auto& e : run.pass_errors) passes.push_back({{"position_error_m", e.position_m}, {"rotation_error_deg", e.rotation_deg}});
        r["pass_errors"] = passes;
      }
      list.push_back(r);
    }
    json["runs"] = list;
    return json;
  }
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

// A graph parameter's text for a direction: "[x, y, z]".
std::string vector_text(const Eigen::Vector3d& v) {
  const Eigen::Vector3d u = v + Eigen::Vector3d::Zero();  // -0 becomes 0
  char text[96];
  std::snprintf(text, sizeof(text), "[%.9g, %.9g, %.9g]", u.x(), u.y(), u.z());
  return text;
}

const char* kHelp =
    "usage: ladderflow eval GRAPH.yaml [GRAPH.yaml]... --scenes DIR [--param NAME=VALUE]... [--repeat N]\n"
    "                      [--gravity truth] [--output FILE.json] [--paper-table] [--threads N] [--quiet]\n"
    "Runs the graph on every DIR/*.truth.json scan (parameter `scene` set to its scan,\n"
    "`seed` to the base seed + repeat, `model` to the scan's own ladder model when its\n"
    "truth names one; with --gravity truth, `gravity` to the truth's gravity direction\n"
    "in the sensor frame, as [x, y, z]), scores each estimate modulo the model's\n"
    "symmetries, and prints a line per run and a summary. --paper-table prints the\n"
    "layout of the paper's Tables 1 to 3 (means over the repeats, per scene). With several\n"
    "graphs, each scan is run through each graph in turn, and a comparison (time ratios\n"
    "to the first graph, measured in this one run) closes the report.\n";

}  // namespace

int command_eval(const Args& args) {
  const auto line = parse_command_line(args, {"scenes", "param", "repeat", "output", "threads", "gravity", "plugin-path"},
                                       {"help", "paper-table", "quiet"});
  if (line.flag("help")) {
    std::cout << kHelp;
    return 0;
  }
  if (line.positionals.empty() || line.option("scenes").empty())
    throw UsageError(std::string("eval takes one or more graphs and --scenes DIR\n") + kHelp);
  const std::vector<std::string>& graph_paths = line.positionals;
  const std::string dir = line.option("scenes");
  if (!fs::is_directory(dir)) throw UsageError(dir + ": no such scene folder");
  const int repeats = line.integer_option("repeat", 1, 1, 10000);
  const int threads = line.integer_option("threads", 0, 0, 1024);
  const std::string output = line.option("output");
  if (!output.empty()) check_output_path(output);

  std::vector<fs::path> truths;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() > 11 && name.substr(name.size() - 11) == ".truth.json") truths.push_back(entry.path());
  }
  std::sort(truths.begin(), truths.end());
  if (truths.empty()) throw UsageError(dir + ": no *.truth.json files (make them with ladderflow simulate)");

  auto params = line.graph_params();
  const std::string gravity = line.option("gravity");
  if (!gravity.empty() && gravity != "truth")
    throw UsageError("--gravity takes 'truth' (each scan's true gravity direction), not '" + gravity + "'");
  if (!gravity.empty() && params.count("gravity"))
    throw UsageError("give either --gravity truth or --param gravity=..., not both");
  int base_seed = 1;
  if (params.count("seed")) base_seed = std::atoi(params["seed"].c_str());

  // Read once: every run uses the same graphs and the same loaded plugins.
  std::vector<GraphDef> definitions;
  for (const auto& path : graph_paths) definitions.push_back(parse_graph_file(path));
  PluginRegistry registry(PluginRegistry::default_search_dirs(line.all("plugin-path")));
  std::vector<std::vector<SceneRun>> runs_by_graph(graph_paths.size());
  for (const auto& truth_path : truths) {
    nlohmann::json truth;
    std::string scan, model_file, sensor_type = "line_scanner", mounting = "none", wall = "none";
    bool has_ladder = false;
    Eigen::Vector3d gravity_sensor;
    double tilt_deg = 0;
    try {
      std::ifstream in(truth_path);
      truth = nlohmann::json::parse(in);
      scan = (truth_path.parent_path() / truth.at("scan").get<std::string>()).string();
      has_ladder = !truth.at("ladders").empty();
      truth.at("name").get<std::string>();
      gravity_sensor = truth_gravity(truth).normalized();
      tilt_deg = truth.contains("tilt_deg") ? truth["tilt_deg"].get<double>()
                                            : std::acos(std::clamp(-gravity_sensor.z(), -1.0, 1.0)) * 180.0 / M_PI;
      sensor_type = truth.value("sensor", nlohmann::json::object()).value("type", sensor_type);
      if (has_ladder) {
        const auto& ladder = truth["ladders"][0];
        matrix_from_json(ladder.at("T_sensor_model"));
        mounting = ladder.value("mounting", std::string("free"));
        wall = ladder.value("wall", wall);
        if (ladder.contains("model_file"))
          model_file = (truth_path.parent_path() / ladder["model_file"].get<std::string>()).string();
      }
    } catch (const std::exception& e) {
      throw RunError(truth_path.string() + ": cannot read the truth file: " + e.what());
    }
    for (int r = 0; r < repeats; ++r) {
      for (std::size_t g = 0; g < graph_paths.size(); ++g) {
        auto run_params = params;
        run_params["scene"] = scan;
        run_params["seed"] = std::to_string(base_seed + r);
        // The scan's own ladder, when it is not the default model: a tall
        // fixed ladder must be matched against itself.
        if (!model_file.empty()) run_params["model"] = model_file;
        if (!gravity.empty()) run_params["gravity"] = vector_text(gravity_sensor);
        GraphSession session;
        session.graph = validate_graph(definitions[g], registry, run_params);
        Executor executor(session.graph);
        RunOptions options;
        options.threads = threads;
        const RunResult result = executor.run(options);
        const auto json = result_to_json(session.graph, result);

        SceneRun run;
        run.name = truth.at("name").get<std::string>();
        run.repeat = r;
        run.has_ladder = has_ladder;
        run.tilt_deg = tilt_deg;
        run.sensor_type = sensor_type;
        run.mounting = mounting;
        run.wall = wall;
        run.found = json["found"].get<bool>();
        run.score = json["score"].is_number() ? json["score"].get<double>() : NAN;
        run.ms = result.total_ms;
        run.ms_no_io = result.total_ms;
        for (const auto& pass : result.passes)
          for (const auto& node : pass.runs) {
            run.node_ms[node.node] += node.ms;
            if (node.type.rfind("io.", 0) == 0) run.ms_no_io -= node.ms;
          }
        if (has_ladder && !json["T_sensor_model"].is_null()) {
          std::vector<Eigen::Matrix4d> symmetries = default_symmetries();
          const Value model = result.output(session.graph, "model");
          if (!model.empty() && model.type() == PortType::Model) symmetries = model.get<Model>().symmetries;
          const Eigen::Matrix4d true_pose = matrix_from_json(truth["ladders"][0]["T_sensor_model"]);
          run.error = eval::pose_error(matrix_from_json(json["T_sensor_model"]), true_pose, symmetries);
          run.has_error = true;
          for (const auto& pass : json["passes"])
            if (!pass["T_sensor_model"].is_null())
              run.pass_errors.push_back(eval::pose_error(matrix_from_json(pass["T_sensor_model"]), true_pose, symmetries));
        }
        run.success = has_ladder ? (run.found && run.has_error && eval::is_success(run.error)) : !run.found;
        if (!line.flag("quiet")) {
          if (graph_paths.size() > 1) std::printf("%-24s ", fs::path(graph_paths[g]).filename().c_str());
          std::printf("%-16s rep %2d  %-9s found=%-5s", run.name.c_str(), r, has_ladder ? "ladder" : "no-ladder",
                      run.found ? "true" : "false");
          if (run.has_error)
            std::printf("  pos %7.4f m (x %+7.4f y %+7.4f z %+7.4f)  rot %6.2f deg  yaw %6.2f deg",
                        run.error.position_m, run.error.position_xyz_m.x(), run.error.position_xyz_m.y(),
                        run.error.position_xyz_m.z(), run.error.rotation_deg, run.error.yaw_deg);
          if (run.pass_errors.size() > 1)
            std::printf("  [pass 1: %.4f m, %.2f deg]", run.pass_errors[0].position_m, run.pass_errors[0].rotation_deg);
          std::printf("  %s  %7.1f ms\n", run.success ? "ok  " : "FAIL", run.ms);
          std::fflush(stdout);
        }
        runs_by_graph[g].push_back(std::move(run));
      }
    }
  }

  std::vector<nlohmann::json> summaries;
  for (std::size_t g = 0; g < graph_paths.size(); ++g)
    summaries.push_back(summarize(graph_paths[g], runs_by_graph[g], dir, repeats, line.flag("paper-table")));
  if (graph_paths.size() > 1) {
    std::printf("\nComparison on the same scans, in this one run (time ratio: median time over %s's):\n",
                graph_paths[0].c_str());
    std::printf("%-28s %-10s %-10s %-14s %-14s %-12s %s\n", "graph", "success", "rejection", "median pos m",
                "median rot deg", "median ms", "time ratio");
    for (const auto& s : summaries) {
      const double ratio = s["median_time_ms"].get<double>() / summaries[0]["median_time_ms"].get<double>();
      std::printf("%-28s %-10.3f %-10.3f %-14.4f %-14.3f %-12.1f %.2f\n",
                  fs::path(s["graph"].get<std::string>()).filename().c_str(), s.value("success_rate", NAN),
                  s.value("rejection_rate", NAN), s.value("median_position_error_m", NAN),
                  s.value("median_rotation_error_deg", NAN), s["median_time_ms"].get<double>(), ratio);
    }
  }
  if (!output.empty()) {
    if (summaries.size() == 1) {
      write_json_atomically(output, summaries[0]);
    } else {
      nlohmann::json all;
      all["scenes"] = dir;
      all["graphs"] = summaries;
      write_json_atomically(output, all);
    }
  }
  return 0;
}

}  // namespace ladderflow::cli
