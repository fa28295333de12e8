// ladderflow eval: runs graphs over simulated scans and scores each run
// against its truth file (docs/evaluation.md). Each run's record goes to a
// JSON-lines file the moment it ends, so nothing done is lost: a failing
// scan is recorded and the rest go on, Ctrl-C (or SIGTERM from a
// scheduler) stops after the current scan with the summary of what was
// done, and --resume carries on from the file. --shard runs one of N
// slices of the set; --merge joins the slices' summaries into the one a
// single run gives.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>

#include "command_line.hpp"
#include "commands.hpp"
#include "eval_records.hpp"
#include "eval_report.hpp"
#include "eval_summary.hpp"
#include "ladderflow/errors.hpp"
#include "result_json.hpp"
#include "stop_request.hpp"

namespace fs = std::filesystem;

namespace ladderflow::cli {

namespace {

const char* kHelp =
    "usage: ladderflow eval GRAPH.yaml [GRAPH.yaml]... --scenes DIR [--param NAME=VALUE]... [--repeat N]\n"
    "                      [--gravity truth] [--sensor-height truth] [--track] [--output FILE.json]\n"
    "                      [--runs FILE.jsonl] [--resume]\n"
    "                      [--shard I/N] [--report DIR] [--paper-table] [--threads N] [--quiet]\n"
    "       ladderflow eval --merge A.json B.json... --output ALL.json [--report DIR]\n"
    "Runs the graph on every DIR/*.truth.json scan (parameter `scene` set to its scan,\n"
    "`seed` to the base seed + repeat, `model` to the scan's own ladder model when its\n"
    "truth names one; with --gravity truth, `gravity` to the truth's gravity direction\n"
    "in the sensor frame, as [x, y, z]; with --sensor-height truth, `sensor_height` to the\n"
    "sensor's true height above the floor, in metres), scores each estimate modulo the model's\n"
    "symmetries, and prints a line per run and a summary. --paper-table prints the\n"
    "layout of the paper's Tables 1 to 3 (means over the repeats, per scene). With several\n"
    "graphs, each scan is run through each graph in turn, and a comparison (time ratios\n"
    "to the first graph, measured in this one run) closes the report.\n"
    "  --track        DIR is a sequence (or a folder of sequence folders): the scans run in\n"
    "                 order, each with the last confirmed pose as its prior\n"
    "  --runs F       each run's record, a JSON line written as the run ends\n"
    "                 (default with --output X.json: X.runs.jsonl)\n"
    "  --resume       carry on from --runs: the runs recorded there are not run again\n"
    "  --shard I/N    only the I-th (0 to N-1) of N slices of the set (sequences stay whole)\n"
    "  --merge        join shard summaries into the summary of the whole set\n"
    "  --report DIR   PNG plots (success by distance, view angle, noise; error distributions;\n"
    "                 time per node) and DIR/report.md with the summary table\n"
    "Exit status: 0, 1 when a run failed (recorded; the others ran), 2 usage, 130 interrupted.\n";

struct Shard {
  std::size_t index = 0, count = 1;
};

Shard parse_shard(const std::string& text) {
  Shard shard;
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument(text);
    std::size_t used = 0;
    shard.index = std::stoul(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument(text);
    shard.count = std::stoul(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1 || shard.count < 1 || shard.index >= shard.count) throw std::invalid_argument(text);
  } catch (const std::exception&) {
    throw UsageError("--shard takes I/N with 0 <= I < N (the slice of a job array), not '" + text + "'");
  }
  return shard;
}

std::string default_runs_path(const std::string& output) {
  if (output.empty()) return "";
  const fs::path path(output);
  return (path.parent_path() / (path.stem().string() + ".runs.jsonl")).string();
}

// The records a runs file holds. A last line cut short (the process was
// killed while writing it) is dropped; any other bad line is an error.
std::vector<nlohmann::json> read_runs_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw UsageError(path + ": cannot read the runs file to resume from");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  std::vector<nlohmann::json> records;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    auto record = nlohmann::json::parse(lines[i], nullptr, false);
    if (record.is_discarded() || !record.is_object() || !record.contains("index")) {
      if (i + 1 == lines.size()) break;
      throw UsageError(path + ":" + std::to_string(i + 1) + ": not a run record");
    }
    records.push_back(std::move(record));
  }
  return records;
}

void write_lines_atomically(const std::string& path, const std::vector<nlohmann::json>& records) {
  const fs::path target(path);
  const fs::path temporary = target.parent_path() / ("." + target.filename().string() + ".tmp");
  {
    std::ofstream out(temporary, std::ios::trunc);
    for (const auto& r : records) out << r.dump() << "\n";
    if (!out.flush()) throw RunError(path + ": cannot write the runs file");
  }
  std::error_code ec;
  fs::rename(temporary, target, ec);
  if (ec) throw RunError(path + ": cannot move the runs file into place: " + ec.message());
}

void print_run_line(const nlohmann::json& r, std::size_t graphs) {
  if (graphs > 1) std::printf("%-24s ", fs::path(r["graph"].get<std::string>()).filename().c_str());
  std::printf("%-16s rep %2d  %-9s ", r["name"].get<std::string>().c_str(), r["repeat"].get<int>(),
              r["has_ladder"].get<bool>() ? "ladder" : "no-ladder");
  if (r["status"] != "ok") {
    std::printf("FAILED: %s\n", r["error"].get<std::string>().c_str());
    std::fflush(stdout);
    return;
  }
  std::printf("found=%-5s", r["found"].get<bool>() ? "true" : "false");
  if (r.contains("position_error_m")) {
    const auto& xyz = r["position_error_xyz_m"];
    std::printf("  pos %7.4f m (x %+7.4f y %+7.4f z %+7.4f)  rot %6.2f deg  yaw %6.2f deg",
                r["position_error_m"].get<double>(), xyz[0].get<double>(), xyz[1].get<double>(), xyz[2].get<double>(),
                r["rotation_error_deg"].get<double>(), r["yaw_error_deg"].get<double>());
    const auto& passes = r["pass_errors"];
    if (passes.size() > 1)
      std::printf("  [pass 1: %.4f m, %.2f deg]", passes[0]["position_error_m"].get<double>(),
                  passes[0]["rotation_error_deg"].get<double>());
  }
  if (r.contains("track") && r["track"].value("prior", false))
    std::printf("  [tracked%s]", r["track"].value("confirmed", false) ? "" : ", redetected");
  std::printf("  %s  %7.1f ms\n", r["success"].get<bool>() ? "ok  " : "FAIL", r["time_ms"].get<double>());
  std::fflush(stdout);
}

std::string command_text(const Args& args) {
  std::string text = "ladderflow eval";
  for (const auto& arg : args) text += " " + arg;
  return text;
}

void write_report(const std::string& dir, const nlohmann::json& summary, const Args& args) {
  if (dir.empty()) return;
  std::vector<nlohmann::json> summaries;
  if (summary.contains("graphs"))
    for (const auto& g : summary["graphs"]) summaries.push_back(g);
  else
    summaries.push_back(summary);
  write_eval_report(dir, summaries, command_text(args));
}

int merge_summaries(const CommandLine& line, const Args& args) {
  const std::string output = line.option("output");
  if (output.empty()) throw UsageError("eval --merge needs --output ALL.json");
  check_output_path(output);
  if (line.positionals.empty()) throw UsageError("eval --merge takes the shards' summary files");
  const std::string report = line.option("report");
  if (!report.empty()) check_report_dir(report);
  std::vector<std::string> graphs;
  std::string scenes;
  int repeats = 1;
  std::size_t planned = 0;
  std::vector<nlohmann::json> records;
  std::set<std::string> seen;
  for (const auto& path : line.positionals) {
    nlohmann::json summary;
    try {
      std::ifstream in(path);
      if (!in) throw std::runtime_error("cannot read it");
      summary = nlohmann::json::parse(in);
      const auto these = graphs_of_summary(summary);
      if (graphs.empty()) {
        graphs = these;
        scenes = summary.value("scenes", std::string());
        const nlohmann::json& first = summary.contains("graphs") ? summary["graphs"][0] : summary;
        repeats = first.value("repeat", 1);
        planned = summary.value("planned_runs", std::size_t(0));
      } else if (these != graphs) {
        throw std::runtime_error("it evaluates other graphs than " + line.positionals[0]);
      }
    } catch (const std::exception& e) {
      throw UsageError(path + ": not an eval summary to merge: " + e.what());
    }
    for (auto& r : records_of_summary(summary)) {
      if (!seen.insert(record_key(r)).second)
        throw UsageError(path + ": run " + r.value("name", std::string()) + " (repeat " +
                         std::to_string(r.value("repeat", 0)) + ") is in two of the files merged");
      records.push_back(std::move(r));
    }
  }
  sort_records(records);
  SummaryContext context{scenes, repeats, line.flag("paper-table"), !line.flag("quiet")};
  nlohmann::json merged = summary_file(graphs, records, context);
  merged["planned_runs"] = planned;
  merged["complete"] = planned == records.size();
  if (planned != records.size())
    std::fprintf(stderr, "ladderflow eval --merge: %zu of %zu runs merged; some shards are missing or incomplete\n",
                 records.size(), planned);
  write_json_atomically(output, merged);
  write_report(report, merged, args);
  return 0;
}

}  // namespace

int command_eval(const Args& args) {
  const auto line = parse_command_line(
      args, {"scenes", "param", "repeat", "output", "threads", "gravity", "sensor-height", "plugin-path", "runs", "shard", "report"},
      {"help", "paper-table", "quiet", "resume", "merge", "track"});
  if (line.flag("help")) {
    std::cout << kHelp;
    return 0;
  }
  if (line.flag("merge")) return merge_summaries(line, args);
  if (line.positionals.empty() || line.option("scenes").empty())
    throw UsageError(std::string("eval takes one or more graphs and --scenes DIR\n") + kHelp);
  const std::vector<std::string>& graph_paths = line.positionals;
  const std::string dir = line.option("scenes");
  if (!fs::is_directory(dir)) throw UsageError(dir + ": no such scene folder");
  const int repeats = line.integer_option("repeat", 1, 1, 10000);
  const int threads = line.integer_option("threads", 0, 0, 1024);
  const bool tracking = line.flag("track");
  if (tracking && repeats > 1) throw UsageError("--track runs each sequence once; leave out --repeat");
  const std::string output = line.option("output");
  if (!output.empty()) check_output_path(output);
  const std::string runs_path = line.option("runs", default_runs_path(output));
  if (!runs_path.empty()) check_output_path(runs_path);
  if (line.flag("resume") && runs_path.empty()) throw UsageError("--resume needs the runs file: --runs FILE.jsonl or --output");
  const Shard shard = parse_shard(line.option("shard", "0/1"));
  const std::string report = line.option("report");
  if (!report.empty()) check_report_dir(report);

  auto params = line.graph_params();
  const std::string gravity = line.option("gravity");
  if (!gravity.empty() && gravity != "truth")
    throw UsageError("--gravity takes 'truth' (each scan's true gravity direction), not '" + gravity + "'");
  if (!gravity.empty() && params.count("gravity"))
    throw UsageError("give either --gravity truth or --param gravity=..., not both");
  const std::string sensor_height = line.option("sensor-height");
  if (!sensor_height.empty() && sensor_height != "truth")
    throw UsageError("--sensor-height takes 'truth' (each scan's true sensor height above the floor), not '" + sensor_height + "'");
  if (!sensor_height.empty() && params.count("sensor_height"))
    throw UsageError("give either --sensor-height truth or --param sensor_height=..., not both");
  int base_seed = 1;
  if (params.count("seed")) base_seed = std::atoi(params["seed"].c_str());

  const std::vector<EvalScene> all_scenes = list_scenes(dir, tracking);
  // This shard's scans; a sequence is never split.
  std::vector<const EvalScene*> scenes;
  {
    std::map<std::string, std::size_t> unit_of_sequence;
    for (const auto& scene : all_scenes) {
      const std::size_t unit = tracking ? unit_of_sequence.emplace(scene.sequence, unit_of_sequence.size()).first->second
                                        : scene.index;
      if (unit % shard.count == shard.index) scenes.push_back(&scene);
    }
  }
  const std::size_t planned = all_scenes.size() * repeats * graph_paths.size();

  // One session per graph: loaded and configured once for every scan.
  std::vector<std::unique_ptr<Session>> sessions;
  for (const auto& path : graph_paths)
    sessions.push_back(std::make_unique<Session>(path, params, SessionOptions{line.all("plugin-path"), threads, {}}));

  std::vector<nlohmann::json> records;
  std::set<std::string> done;
  if (line.flag("resume") && fs::exists(runs_path)) {
    for (auto& r : read_runs_file(runs_path)) {
      const std::size_t g = r.value("graph_index", std::size_t(0));
      if (g >= graph_paths.size() || r.value("graph", std::string()) != graph_paths[g])
        throw UsageError(runs_path + ": written for other graphs (" + r.value("graph", std::string()) + "); not resuming");
      if (done.insert(record_key(r)).second) records.push_back(std::move(r));
    }
    write_lines_atomically(runs_path, records);  // without a cut-short last line
    if (!line.flag("quiet")) std::printf("resuming: %zu runs recorded in %s\n", records.size(), runs_path.c_str());
    if (tracking && !records.empty())
      std::fprintf(stderr, "ladderflow eval: resuming a tracked sequence starts its next scan without a prior\n");
  }
  std::ofstream runs_file;
  if (!runs_path.empty()) {
    runs_file.open(runs_path, line.flag("resume") ? std::ios::app : std::ios::trunc);
    if (!runs_file) throw UsageError(runs_path + ": cannot write the runs file");
  }

  StopRequest stop;
  bool failed = false;
  std::string sequence;
  for (const EvalScene* scene : scenes) {
    if (stop.requested()) break;
    if (tracking && scene->sequence != sequence) {
      for (auto& session : sessions) session->reset_track();
      sequence = scene->sequence;
    }
    for (int r = 0; r < repeats && !stop.requested(); ++r) {
      for (std::size_t g = 0; g < graph_paths.size(); ++g) {
        nlohmann::json record;
        std::string key = std::to_string(scene->index) + "/" + std::to_string(r) + "/" + std::to_string(g);
        if (done.count(key)) continue;
        if (!scene->error.empty()) {
          record = failed_run(*scene, g, graph_paths[g], r, scene->error);
        } else {
          const ParamMap overrides = run_params(*scene, params, base_seed, r, {!gravity.empty(), !sensor_height.empty()});
          try {
            const ScanOutcome outcome = tracking ? sessions[g]->track(overrides) : sessions[g]->run(overrides);
            record = score_run(*scene, outcome, g, graph_paths[g], r);
          } catch (const Error& e) {
            // A graph the run's parameters make invalid is the command's
            // error, not the scan's: every scan would fail the same way.
            if (e.exit_status() == 2) throw;
            if (tracking) sessions[g]->reset_track();
            record = failed_run(*scene, g, graph_paths[g], r, e.what());
          } catch (const std::exception& e) {
            if (tracking) sessions[g]->reset_track();
            record = failed_run(*scene, g, graph_paths[g], r, e.what());
          }
        }
        if (record["status"] != "ok") {
          failed = true;
          std::fprintf(stderr, "ladderflow eval: %s\n", record["error"].get<std::string>().c_str());
        }
        if (runs_file.is_open()) {
          runs_file << record.dump() << "\n";
          runs_file.flush();
        }
        if (!line.flag("quiet")) print_run_line(record, graph_paths.size());
        records.push_back(std::move(record));
      }
    }
  }

  sort_records(records);
  SummaryContext context{dir, repeats, line.flag("paper-table"), true};
  nlohmann::json summary = summary_file(graph_paths, records, context);
  summary["planned_runs"] = planned;  // of the whole set: what --merge checks against
  summary["complete"] = records.size() == scenes.size() * repeats * graph_paths.size();
  if (shard.count > 1) summary["shard"] = std::to_string(shard.index) + "/" + std::to_string(shard.count);
  const bool interrupted = stop.requested();
  if (interrupted) {
    summary["interrupted"] = true;
    std::fprintf(stderr, "ladderflow eval: interrupted; %zu runs recorded%s%s\n", records.size(),
                 runs_path.empty() ? "" : ", carry on with --resume: ", runs_path.c_str());
  }
  if (!output.empty()) write_json_atomically(output, summary);
  write_report(report, summary, args);
  if (interrupted) return kInterruptedStatus;
  return failed ? 1 : 0;
}

}  // namespace ladderflow::cli
