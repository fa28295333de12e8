#include "eval_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

namespace ladderflow::cli {

namespace {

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
double number(const nlohmann::json& record, const char* key) {
  auto it = record.find(key);
  return it != record.end() && it->is_number() ? it->get<double>() : NAN;
}

void print_paper_table(const std::vector<nlohmann::json>& records, int repeats) {
  std::printf("\nPaper layout (Tables 1-3), means over %d repeat(s); sensor x is the optical axis. The paper's\n"
              "\"position error\" is horizontal (from x and y only); ours is 3D, height included:\n", repeats);
  std::printf("%-16s %-24s %-26s %-22s %-18s %-18s %s\n", "pattern", "error lateral (paper x) m",
              "error along axis (paper y) m", "horizontal error m", "position error m", "direction error deg", "found");
  std::map<std::string, std::vector<const nlohmann::json*>> by_scene;
  for (const auto& run : records) by_scene[run.value("name", std::string())].push_back(&run);
  for (const auto& entry : by_scene) {
    std::vector<double> lat, along, horizontal, p, d;
    std::size_t found = 0;
    for (const nlohmann::json* run : entry.second) {
      found += run->value("found", false);
      if (!run->contains("position_error_xyz_m")) continue;
      const auto& xyz = (*run)["position_error_xyz_m"];
      const double x = xyz[0].get<double>(), y = xyz[1].get<double>();
      lat.push_back(std::abs(y));
      along.push_back(std::abs(x));
      horizontal.push_back(std::hypot(x, y));
      p.push_back(number(*run, "position_error_m"));
      d.push_back(number(*run, "rotation_error_deg"));
    }
    std::printf("%-16s %-24.5f %-26.5f %-22.5f %-18.5f %-18.3f %zu/%zu\n", entry.first.c_str(), mean(lat), mean(along),
                mean(horizontal), mean(p), mean(d), found, entry.second.size());
  }
}

}  // namespace

nlohmann::json summarize(const std::string& graph_path, const std::vector<nlohmann::json>& records,
                         const SummaryContext& context) {
  std::size_t ladder_runs = 0, ladder_ok = 0, empty_runs = 0, empty_ok = 0, failed = 0, wrong_found = 0;
  std::size_t wrong_but_for_origin = 0;  // of wrong_found: right but for whole steps of an origin the result calls ambiguous
  std::size_t tracked = 0, confirmed = 0;
  std::vector<double> pos, rot, yaw, ex, ey, ez, times, times_no_io;
  std::map<std::string, std::vector<double>> node_times;
  for (const auto& run : records) {
    if (run.value("status", std::string("ok")) != "ok") {
      ++failed;
      (run.value("has_ladder", false) ? ladder_runs : empty_runs)++;
      continue;
    }
    times.push_back(number(run, "time_ms"));
    times_no_io.push_back(number(run, "time_without_io_ms"));
    const nlohmann::json node_ms = run.value("node_ms", nlohmann::json::object());
    for (const auto& n : node_ms.items()) node_times[n.key()].push_back(n.value().get<double>());
    if (run.contains("track")) {
      tracked += run["track"].value("prior", false);
      confirmed += run["track"].value("confirmed", false);
    }
    const bool success = run.value("success", false), found = run.value("found", false);
    if (run.value("has_ladder", false)) {
      ++ladder_runs;
      ladder_ok += success;
      wrong_found += found && !success;
      wrong_but_for_origin += found && !success && run.value("right_but_for_origin_steps", false);
      if (found && run.contains("position_error_m")) {
        pos.push_back(number(run, "position_error_m"));
        rot.push_back(number(run, "rotation_error_deg"));
        yaw.push_back(number(run, "yaw_error_deg"));
        const auto& xyz = run["position_error_xyz_m"];
        ex.push_back(std::abs(xyz[0].get<double>()));
        ey.push_back(std::abs(xyz[1].get<double>()));
        ez.push_back(std::abs(xyz[2].get<double>()));
      }
    } else {
      ++empty_runs;
      empty_ok += success;
    }
  }
  const double success_rate = ladder_runs ? static_cast<double>(ladder_ok) / ladder_runs : NAN;
  const double rejection_rate = empty_runs ? static_cast<double>(empty_ok) / empty_runs : NAN;
  if (context.print) {
    std::printf("\n%s on %s: %zu runs (%zu with a ladder, %zu without)\n", graph_path.c_str(), context.scenes.c_str(),
                records.size(), ladder_runs, empty_runs);
    if (failed) std::printf("FAILED runs (the graph or the truth file gave an error): %zu\n", failed);
    std::printf("success rate (5 cm, 5 deg): %.1f%% (%zu/%zu); found but wrong: %zu", 100 * success_rate, ladder_ok,
                ladder_runs, wrong_found);
    if (wrong_but_for_origin)
      std::printf(" (%zu of them right but for whole rung pitches along the rails, the origin the result calls ambiguous)",
                  wrong_but_for_origin);
    std::printf("\n");
    if (empty_runs) std::printf("no-ladder rejection rate:   %.1f%% (%zu/%zu)\n", 100 * rejection_rate, empty_ok, empty_runs);
    std::printf("over %zu found ladders: position error mean %.4f m, median %.4f m (|x| %.4f, |y| %.4f, |z| %.4f mean)\n",
                pos.size(), mean(pos), median(pos), mean(ex), mean(ey), mean(ez));
    std::printf("                        direction error mean %.3f deg, median %.3f deg; yaw error median %.3f deg\n",
                mean(rot), median(rot), median(yaw));
    if (tracked) std::printf("tracking: %zu scans with a prior, %zu confirmed\n", tracked, confirmed);
    std::printf("time: median %.1f ms, p95 %.1f ms; without file reading median %.1f ms\n", median(times),
                percentile(times, 0.95), median(times_no_io));
    std::printf("time per node (mean ms):");
    for (const auto& n : node_times) std::printf(" %s %.1f;", n.first.c_str(), mean(n.second));
    std::printf("\n");
    if (context.paper_table) print_paper_table(records, context.repeats);
  }

  nlohmann::json json;
  json["graph"] = graph_path;
  json["scenes"] = context.scenes;
  json["repeat"] = context.repeats;
  json["success_rate"] = success_rate;
  json["rejection_rate"] = rejection_rate;
  json["failed_runs"] = failed;
  json["wrong_found"] = wrong_found;
  json["wrong_found_right_but_for_origin"] = wrong_but_for_origin;
  json["mean_position_error_m"] = mean(pos);
  json["median_position_error_m"] = median(pos);
  json["mean_rotation_error_deg"] = mean(rot);
  json["median_rotation_error_deg"] = median(rot);
  json["median_time_ms"] = median(times);
  json["p95_time_ms"] = percentile(times, 0.95);
  json["median_time_without_io_ms"] = median(times_no_io);
  if (tracked) json["tracking"] = {{"scans_with_prior", tracked}, {"confirmed", confirmed}};
  nlohmann::json per_node = nlohmann::json::object();
  for (const auto& n : node_times) per_node[n.first] = mean(n.second);
  json["mean_node_ms"] = per_node;
  json["runs"] = records;
  return json;
}

nlohmann::json summary_file(const std::vector<std::string>& graph_paths, const std::vector<nlohmann::json>& records,
                            const SummaryContext& context) {
  std::vector<nlohmann::json> summaries;
  for (std::size_t g = 0; g < graph_paths.size(); ++g) {
    std::vector<nlohmann::json> of_graph;
    for (const auto& r : records)
      if (r.value("graph_index", std::size_t(0)) == g) of_graph.push_back(r);
    summaries.push_back(summarize(graph_paths[g], of_graph, context));
  }
  if (summaries.size() == 1) return summaries[0];
  if (context.print) {
    std::printf("\nComparison on the same scans, in this one run (time ratio: median time over %s's):\n",
                graph_paths[0].c_str());
    std::printf("%-28s %-10s %-10s %-8s %-14s %-14s %-12s %s\n", "graph", "success", "rejection", "wrong", "median pos m",
                "median rot deg", "median ms", "time ratio");
    for (const auto& s : summaries) {
      const double ratio = s["median_time_ms"].get<double>() / summaries[0]["median_time_ms"].get<double>();
      std::printf("%-28s %-10.3f %-10.3f %-8zu %-14.4f %-14.3f %-12.1f %.2f\n",
                  std::filesystem::path(s["graph"].get<std::string>()).filename().c_str(), s.value("success_rate", NAN),
                  s.value("rejection_rate", NAN), s.value("wrong_found", std::size_t(0)),
                  s.value("median_position_error_m", NAN), s.value("median_rotation_error_deg", NAN),
                  s["median_time_ms"].get<double>(), ratio);
    }
  }
  nlohmann::json all;
  all["scenes"] = context.scenes;
  all["graphs"] = summaries;
  return all;
}

std::vector<nlohmann::json> records_of_summary(const nlohmann::json& summary) {
  std::vector<nlohmann::json> records;
  if (summary.contains("graphs")) {
    for (const auto& g : summary["graphs"])
      for (const auto& r : g.value("runs", nlohmann::json::array())) records.push_back(r);
  } else {
    for (const auto& r : summary.value("runs", nlohmann::json::array())) records.push_back(r);
  }
  return records;
}

std::vector<std::string> graphs_of_summary(const nlohmann::json& summary) {
  std::vector<std::string> graphs;
  if (summary.contains("graphs"))
    for (const auto& g : summary["graphs"]) graphs.push_back(g.at("graph").get<std::string>());
  else
    graphs.push_back(summary.at("graph").get<std::string>());
  return graphs;
}

}  // namespace ladderflow::cli
