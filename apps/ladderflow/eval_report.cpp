#include "eval_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <unistd.h>

#include "eval_plots.hpp"
#include "ladderflow/errors.hpp"

namespace fs = std::filesystem;

namespace ladderflow::cli {

namespace {

// A number of eval's JSON, NaN when absent, null (how NaN is written) or
// not a number.
double number(const nlohmann::json& j, const char* key) {
  if (!j.is_object()) return NAN;
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>() : NAN;
}
bool flag(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_boolean() && it->get<bool>();
}
std::string text_of(const nlohmann::json& j, const char* key, const std::string& otherwise) {
  const auto it = j.find(key);
  return it != j.end() && it->is_string() ? it->get<std::string>() : otherwise;
}
const nlohmann::json& runs_of(const nlohmann::json& summary) {
  static const nlohmann::json none = nlohmann::json::array();
  const auto it = summary.find("runs");
  return it != summary.end() && it->is_array() ? *it : none;
}

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), pattern, value);
  return buffer;
}
std::string share_text(std::size_t k, std::size_t n) {
  return n ? format("%.1f%%", 100.0 * k / n) + " (" + std::to_string(k) + "/" + std::to_string(n) + ")" : "no scans";
}
std::string length_text(double m) {
  if (!std::isfinite(m)) return "n/a";
  return m < 0.1 ? format("%.1f mm", 1000 * m) : format("%.3f m", m);
}
std::string angle_text(double deg) { return std::isfinite(deg) ? format(deg < 10 ? "%.2f deg" : "%.1f deg", deg) : "n/a"; }
std::string time_text(double ms) { return std::isfinite(ms) ? format(ms < 100 ? "%.1f ms" : "%.0f ms", ms) : "n/a"; }

// Graph file names, made unique (a graph given twice, or two of one name).
std::vector<std::string> graph_labels(const std::vector<nlohmann::json>& summaries) {
  std::vector<std::string> paths, labels;
  for (const auto& s : summaries) paths.push_back(text_of(s, "graph", "graph"));
  std::map<std::string, int> seen;
  for (const auto& p : paths) {
    std::string label = fs::path(p).filename().string();
    if (std::any_of(paths.begin(), paths.end(), [&](const std::string& q) { return q != p && fs::path(q).filename() == label; }))
      label = p;  // another graph of that name
    if (++seen[label] > 1) label += " (" + std::to_string(seen[label]) + ")";
    labels.push_back(label);
  }
  return labels;
}

struct Bins {
  std::vector<std::string> names;
  std::function<int(double)> index;  // -1: in no bin
};

// The narrowest of 0.5, 1, 2, 5... m giving at most 12 bins.
Bins distance_bins(const std::vector<double>& v) {
  if (v.empty()) return {};
  const double lowest = *std::min_element(v.begin(), v.end()), highest = *std::max_element(v.begin(), v.end());
  for (double w : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 1e3, 1e4}) {
    const double lo = std::floor(lowest / w) * w;
    const int n = std::max(1, static_cast<int>(std::ceil((highest - lo) / w - 1e-9)));
    if (n > 12 && w < 1e4) continue;
    Bins bins;
    for (int i = 0; i < n; ++i)
      bins.names.push_back(format(w < 1 ? "%.1f" : "%g", lo + i * w) + "-" + format(w < 1 ? "%.1f" : "%g", lo + (i + 1) * w));
    bins.index = [lo, w, n](double x) { return std::clamp(static_cast<int>(std::floor((x - lo) / w)), 0, n - 1); };
    return bins;
  }
  return {};
}

Bins angle_bins() {
  Bins bins;
  for (int a = 0; a < 90; a += 15) bins.names.push_back(std::to_string(a) + "-" + std::to_string(a + 15));
  bins.index = [](double deg) { return std::clamp(static_cast<int>(std::floor(deg / 15)), 0, 5); };
  return bins;
}

// The set's own values when it has up to 6 (to 0.1 mm), else 4 bins with
// about a quarter of the scans each.
Bins noise_bins(std::vector<double> v) {
  if (v.empty()) return {};
  for (double& x : v) x = std::round(x * 1e4) / 10;  // mm, to 0.1
  std::sort(v.begin(), v.end());
  std::vector<double> distinct = v;
  distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
  Bins bins;
  if (distinct.size() <= 6) {
    for (double d : distinct) bins.names.push_back(format("%g", d));
    bins.index = [distinct](double x) {
      const double mm = std::round(x * 1e4) / 10;
      const auto it = std::find(distinct.begin(), distinct.end(), mm);
      return it == distinct.end() ? -1 : static_cast<int>(it - distinct.begin());
    };
    return bins;
  }
  std::vector<double> edges;
  for (int q = 0; q <= 4; ++q) edges.push_back(v[std::min(v.size() - 1, q * v.size() / 4)]);
  edges.back() = v.back();
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) bins.names.push_back(format("%.1f", edges[i]) + "-" + format("%.1f", edges[i + 1]));
  bins.index = [edges](double x) {
    const double mm = std::round(x * 1e4) / 10;
    const auto it = std::upper_bound(edges.begin(), edges.end(), mm);
    return std::clamp(static_cast<int>(it - edges.begin()) - 1, 0, static_cast<int>(edges.size()) - 2);
  };
  return bins;
}

// Values of `key` in the runs with a ladder of every graph.
std::vector<double> ladder_values(const std::vector<nlohmann::json>& summaries, const char* key) {
  std::vector<double> v;
  for (const auto& s : summaries)
    for (const auto& r : runs_of(s))
      if (flag(r, "has_ladder") && std::isfinite(number(r, key))) v.push_back(number(r, key));
  return v;
}

struct Breakdown {
  const char* key;
  std::string file, title, x_label, what;
  Bins bins;
};

// One success plot and its table in report.md.
void success_section(const std::string& dir, const std::vector<nlohmann::json>& summaries,
                     const std::vector<std::string>& labels, const Breakdown& b, std::ostream& md) {
  const std::size_t k = b.bins.names.size();
  plot::BarChart chart{b.title, b.x_label, "found within 5 cm and 5 deg", b.bins.names, {}, {},
                       std::string("no run with a ladder records ") + b.key};
  std::vector<std::vector<std::size_t>> n(summaries.size(), std::vector<std::size_t>(k)), ok = n;
  std::size_t missing = 0, ladder_runs = 0;
  for (std::size_t g = 0; g < summaries.size(); ++g) {
    for (const auto& r : runs_of(summaries[g])) {
      if (!flag(r, "has_ladder")) continue;
      ++ladder_runs;
      const double x = number(r, b.key);
      const int i = std::isfinite(x) && b.bins.index ? b.bins.index(x) : -1;
      if (i < 0) {
        ++missing;
        continue;
      }
      ++n[g][i];
      ok[g][i] += flag(r, "success");
    }
    plot::BarSeries series{labels[g], {}};
    for (std::size_t i = 0; i < k; ++i) series.share.push_back(n[g][i] ? static_cast<double>(ok[g][i]) / n[g][i] : NAN);
    chart.series.push_back(series);
  }
  for (std::size_t i = 0; i < k; ++i) {
    std::string note = "n=" + std::to_string(n[0][i]);
    for (std::size_t g = 1; g < summaries.size(); ++g)
      if (n[g][i] != n[0][i]) {
        note = "n=";
        for (std::size_t h = 0; h < summaries.size(); ++h) note += (h ? "/" : "") + std::to_string(n[h][i]);
        break;
      }
    chart.notes.push_back(note);
  }
  plot::draw_bars((fs::path(dir) / b.file).string(), chart);

  md << "\n## " << b.title << "\n\n![" << b.title << "](" << b.file << ")\n\n" << b.what << "\n";
  if (missing) md << "\n" << missing << " of the " << ladder_runs << " runs with a ladder have no `" << b.key
                  << "` and are left out.\n";
  if (!k) return;
  md << "\n| " << b.x_label << " |";
  for (const auto& l : labels) md << " `" << l << "` |";
  md << "\n|---|";
  for (std::size_t g = 0; g < labels.size(); ++g) md << "---|";
  for (std::size_t i = 0; i < k; ++i) {
    md << "\n| " << b.bins.names[i] << " |";
    for (std::size_t g = 0; g < summaries.size(); ++g) md << " " << share_text(ok[g][i], n[g][i]) << " |";
  }
  md << "\n";
}

void cdf_section(const std::string& dir, const std::vector<nlohmann::json>& summaries, const std::vector<std::string>& labels,
                 bool position, std::ostream& md) {
  const char* key = position ? "position_error_m" : "rotation_error_deg";
  const double limit = position ? 0.05 : 5.0;
  plot::CdfChart chart{position ? "Position error (cumulative)" : "Rotation error (cumulative)",
                       position ? "position error of the ladders found (logarithmic)"
                                : "rotation error of the ladders found, deg (logarithmic)",
                       "share of the scans with a ladder", {}, limit, position ? "5 cm" : "5 deg",
                       position ? NAN : 180.0, position ? "m" : "", "no ladder found in any run"};
  for (std::size_t g = 0; g < summaries.size(); ++g) {
    plot::CdfCurve curve{labels[g], {}, 0};
    for (const auto& r : runs_of(summaries[g])) {
      if (!flag(r, "has_ladder")) continue;
      ++curve.total;
      if (flag(r, "found") && std::isfinite(number(r, key))) curve.sorted_errors.push_back(number(r, key));
    }
    std::sort(curve.sorted_errors.begin(), curve.sorted_errors.end());
    const auto within = std::upper_bound(curve.sorted_errors.begin(), curve.sorted_errors.end(), limit) - curve.sorted_errors.begin();
    curve.label += ": " + std::to_string(within) + " of " + std::to_string(curve.total) + " within " + chart.threshold_label;
    chart.curves.push_back(curve);
  }
  const std::string file = position ? "position_error_cdf.png" : "rotation_error_cdf.png";
  plot::draw_cdf((fs::path(dir) / file).string(), chart);
  md << "\n## " << chart.title << "\n\n![" << chart.title << "](" << file << ")\n\n"
     << "For each graph, the share of the runs with a ladder in which it found the ladder within the "
     << (position ? "position" : "rotation") << " error on the x axis (logarithmic; the dashed line is the success "
     << "limit). A ladder not found never counts, so each curve ends at the share found; a found ladder's error "
     << "counts whatever its other error.\n";
}

void node_time_section(const std::string& dir, const std::vector<nlohmann::json>& summaries,
                       const std::vector<std::string>& labels, std::ostream& md) {
  plot::HBarChart chart{"Time per node", "mean time per run, ms", "ms", {}, "no node times recorded"};
  const std::size_t fit = plot::hbar_rows_per_group(summaries.size());
  bool folded = false;
  for (std::size_t g = 0; g < summaries.size(); ++g) {
    std::vector<plot::HBarRow> rows;
    const auto it = summaries[g].find("mean_node_ms");
    if (it != summaries[g].end() && it->is_object())
      for (const auto& node : it->items())
        if (node.value().is_number()) rows.push_back({node.key(), node.value().get<double>()});
    std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.value > b.value; });
    if (rows.size() > fit) {
      double rest = 0;
      for (std::size_t i = fit - 1; i < rows.size(); ++i) rest += rows[i].value;
      const std::size_t others = rows.size() - (fit - 1);
      rows.resize(fit - 1);
      rows.push_back({std::to_string(others) + " other nodes", rest});
      folded = true;
    }
    double mean_ms = 0;
    std::size_t n = 0;
    for (const auto& r : runs_of(summaries[g]))
      if (std::isfinite(number(r, "time_ms"))) mean_ms += number(r, "time_ms"), ++n;
    chart.groups.push_back({labels[g], labels[g] + (n ? ": a run takes " + time_text(mean_ms / n) + " on average" : ""), rows});
  }
  plot::draw_hbars((fs::path(dir) / "node_time.png").string(), chart);
  md << "\n## Time per node\n\n![Time per node](node_time.png)\n\n"
     << "Each node's mean time per run (its passes added up), slowest first, one group per graph"
     << (folded ? "; the fastest nodes of a long graph are added up in one bar" : "")
     << ". The whole run's mean is beside each graph's name. The axis is logarithmic when one graph's slowest node "
        "takes over five times another's.\n";
}

void write_text_atomically(const fs::path& path, const std::string& text) {
  const fs::path temporary = path.parent_path() / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()));
  {
    std::ofstream out(temporary);
    out << text;
    out.flush();
    if (!out) {
      std::error_code ec;
      fs::remove(temporary, ec);
      throw RunError(path.string() + ": cannot write the report");
    }
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw RunError(path.string() + ": cannot move the report into place: " + ec.message());
  }
}

// Makes DIR and checks that a file can be made in it; the message, or "".
std::string prepare_dir(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return dir + ": cannot make the report folder: " + ec.message();
  if (!fs::is_directory(dir, ec)) return dir + ": cannot make the report folder: it is not a folder";
  const fs::path probe = fs::path(dir) / (".report_probe" + std::to_string(::getpid()));
  if (!std::ofstream(probe)) return dir + ": cannot write in the report folder";
  fs::remove(probe, ec);
  return "";
}

}  // namespace

const std::vector<std::string>& eval_report_pictures() {
  static const std::vector<std::string> files{"success_by_distance.png", "success_by_view_angle.png", "success_by_noise.png",
                                              "position_error_cdf.png",  "rotation_error_cdf.png",    "node_time.png"};
  return files;
}

void check_report_dir(const std::string& dir) {
  const std::string problem = prepare_dir(dir);
  if (!problem.empty()) throw UsageError(problem);
}

void write_eval_report(const std::string& dir, const std::vector<nlohmann::json>& summaries,
                       const std::string& command_line) {
  if (summaries.empty()) throw UsageError(dir + ": no graph summary to report");
  const std::string problem = prepare_dir(dir);
  if (!problem.empty()) throw RunError(problem);
  const auto labels = graph_labels(summaries);

  std::ostringstream md;
  md << "# Evaluation report\n\nMade by:\n\n```sh\n" << command_line << "\n```\n\n";
  std::set<std::string> scenes;
  for (const auto& s : summaries) scenes.insert(text_of(s, "scenes", "?"));
  std::size_t with = 0, without = 0;
  for (const auto& r : runs_of(summaries[0])) (flag(r, "has_ladder") ? with : without)++;
  md << "Scenes: ";
  for (auto it = scenes.begin(); it != scenes.end(); ++it) md << (it == scenes.begin() ? "" : ", ") << "`" << *it << "`";
  md << "; " << with + without << " runs per graph (" << with << " with a ladder, " << without << " without)";
  if (number(summaries[0], "repeat") > 1) md << ", each scan " << number(summaries[0], "repeat") << " times";
  md << ".\n\n| graph | found within 5 cm / 5 deg | found but wrong | no-ladder scans rejected | median position "
        "error | median rotation error | median time | time ratio |\n|---|---|---|---|---|---|---|---|\n";
  const double reference_ms = number(summaries[0], "median_time_ms");
  std::size_t failed = 0;
  for (std::size_t g = 0; g < summaries.size(); ++g) {
    std::size_t n = 0, ok = 0, wrong = 0, empty = 0, rejected = 0;
    for (const auto& r : runs_of(summaries[g])) {
      failed += text_of(r, "status", "") == "failed";
      if (flag(r, "has_ladder")) ++n, ok += flag(r, "success"), wrong += flag(r, "found") && !flag(r, "success");
      else ++empty, rejected += flag(r, "success");
    }
    const double ms = number(summaries[g], "median_time_ms");
    md << "| `" << labels[g] << "` | " << share_text(ok, n) << " | " << wrong << " | " << share_text(rejected, empty) << " | "
       << length_text(number(summaries[g], "median_position_error_m")) << " | "
       << angle_text(number(summaries[g], "median_rotation_error_deg")) << " | " << time_text(ms) << " | "
       << (std::isfinite(ms / reference_ms) ? format("%.2f", ms / reference_ms) : "n/a") << " |\n";
  }
  md << "\nFound but wrong: a ladder reported found more than 5 cm or 5 deg off. Median errors are over the ladders "
        "found; the time ratio is the median time over `" << labels[0] << "`'s, measured in this one run.\n";
  if (failed) md << "\n**" << failed << " runs failed** (the graph or the truth file gave an error): counted as not found.\n";

  const std::vector<Breakdown> breakdowns{
      {"distance_m", "success_by_distance.png", "Success by distance",
       "distance along the floor to the ladder's foot (m)",
       "Runs with a ladder, binned by the distance along the floor from below the sensor to the ladder's foot; "
       "one bar per graph: the share found within 5 cm and 5 deg; n, the runs in each bin (one per graph when "
       "they differ).",
       distance_bins(ladder_values(summaries, "distance_m"))},
      {"view_angle_deg", "success_by_view_angle.png", "Success by view angle",
       "view angle (deg): 0 face on, 90 edge on",
       "Runs with a ladder, binned by the angle between the ladder's face normal and the horizontal line of sight "
       "to its middle, folded to 0..90 deg (the back of a ladder looks like its face).",
       angle_bins()},
      {"noise_m", "success_by_noise.png", "Success by range noise", "range noise, standard deviation (mm)",
       "Runs with a ladder, binned by the sensor's range noise (its standard deviation): one bin per value when "
       "the set has few, else four bins of about as many scans each.",
       noise_bins(ladder_values(summaries, "noise_m"))}};
  for (const auto& b : breakdowns) success_section(dir, summaries, labels, b, md);
  cdf_section(dir, summaries, labels, true, md);
  cdf_section(dir, summaries, labels, false, md);
  node_time_section(dir, summaries, labels, md);
  write_text_atomically(fs::path(dir) / "report.md", md.str());
}

}  // namespace ladderflow::cli
