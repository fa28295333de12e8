// ladderflow track: one graph over a sequence of scans, in order, each
// scan's result written as a JSON line the moment it is done. The graph's
// feedback edges marked `next_scan_if` carry the last confirmed pose into
// the next scan (docs/graph-format.md, "Tracking").
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "command_line.hpp"
#include "commands.hpp"
#include "ladderflow/errors.hpp"
#include "result_json.hpp"
#include "session.hpp"
#include "stop_request.hpp"

namespace fs = std::filesystem;

namespace ladderflow::cli {

namespace {

const char* kHelp =
    "usage: ladderflow track GRAPH.yaml --scenes DIR_OR_FILES... --output OUT.jsonl\n"
    "                       [--param NAME=VALUE]... [--threads N] [--quiet] [--plugin-path DIR]...\n"
    "Runs the graph over the scans in order: a folder's .pcd and .ply files sorted by\n"
    "name, or the files as given. OUT.jsonl gets one line per scan as it finishes: the\n"
    "result file's fields, `scene` (the scan's path) and `track` (whether the scan had a\n"
    "prior from the last one, whether it was confirmed, whether the scan was detected\n"
    "again from scratch). A scan that cannot be read gets a line with `error` and the\n"
    "next scan starts without a prior.\n"
    "Exit status: 0, 1 when a scan failed (the others ran), 2 usage, 130 interrupted.\n";

bool is_scan_file(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".pcd" || ext == ".ply";
}

std::vector<std::string> scan_list(const std::vector<std::string>& given) {
  std::vector<std::string> scans;
  for (const auto& item : given) {
    std::error_code ec;
    if (fs::is_directory(item, ec)) {
      std::vector<std::string> in_folder;
      for (const auto& entry : fs::directory_iterator(item, ec))
        if (entry.is_regular_file() && is_scan_file(entry.path())) in_folder.push_back(entry.path().string());
      std::sort(in_folder.begin(), in_folder.end());
      if (in_folder.empty()) throw UsageError(item + ": no .pcd or .ply scans in this folder");
      scans.insert(scans.end(), in_folder.begin(), in_folder.end());
    } else {
      scans.push_back(item);  // a missing file is that scan's error, reported in order
    }
  }
  return scans;
}

}  // namespace

int command_track(const Args& args) {
  const auto line =
      parse_command_line(args, {"scenes", "param", "output", "threads", "plugin-path"}, {"quiet", "help"});
  if (line.flag("help")) {
    std::cout << kHelp;
    return 0;
  }
  if (line.positionals.empty()) throw UsageError(std::string("track takes a graph file\n") + kHelp);
  // --scenes A B C: the first value is the option's, the rest follow as positionals.
  std::vector<std::string> given = line.all("scenes");
  given.insert(given.end(), line.positionals.begin() + 1, line.positionals.end());
  if (given.empty()) throw UsageError(std::string("track needs --scenes DIR_OR_FILES...\n") + kHelp);
  const std::string output = line.option("output");
  if (output.empty()) throw UsageError(std::string("track needs --output OUT.jsonl\n") + kHelp);
  check_output_path(output);
  const int threads = line.integer_option("threads", 0, 0, 1024);
  const std::vector<std::string> scans = scan_list(given);

  SessionOptions options{line.all("plugin-path"), threads, {}};
  Session session(line.positionals[0], line.graph_params(), options);
  if (!session.graph().tracks())
    std::fprintf(stderr, "ladderflow track: %s carries nothing to the next scan (no feedback edge has next_scan_if); "
                 "every scan is detected from scratch\n", line.positionals[0].c_str());

  std::ofstream out(output, std::ios::trunc);
  if (!out) throw UsageError(output + ": cannot write the output");
  StopRequest stop;
  bool failed = false;
  std::size_t done = 0, tracked = 0, confirmed = 0;
  for (const auto& scan : scans) {
    if (stop.requested()) break;
    nlohmann::json json;
    try {
      json = session.track({{"scene", scan}}).json;
      tracked += json["track"].value("prior", false);
      confirmed += json["track"].value("confirmed", false);
    } catch (const std::exception& e) {
      session.reset_track();
      failed = true;
      std::fprintf(stderr, "ladderflow track: %s\n", e.what());
      json = {{"found", false}, {"T_sensor_model", nullptr}, {"error", e.what()}};
    }
    json["scene"] = scan;
    out << json.dump() << "\n";
    out.flush();
    ++done;
    if (!line.flag("quiet")) {
      std::fprintf(stderr, "%-40s found=%-5s %s %8.1f ms\n", fs::path(scan).filename().c_str(),
                   json.value("found", false) ? "true" : "false",
                   !json.contains("track") ? "error"
                   : json["track"].value("confirmed", false) ? "tracked"
                   : json["track"].value("redetected", false) ? "lost, detected again"
                                                              : "detected",
                   json.contains("timing_ms") ? json["timing_ms"].value("total", 0.0) : 0.0);
    }
  }
  if (!out) throw RunError(output + ": cannot write the output");
  if (!line.flag("quiet"))
    std::fprintf(stderr, "%zu of %zu scans; %zu with a prior, %zu confirmed\n", done, scans.size(), tracked, confirmed);
  if (stop.requested()) {
    std::fprintf(stderr, "ladderflow track: interrupted after %zu of %zu scans\n", done, scans.size());
    return kInterruptedStatus;
  }
  return failed ? 1 : 0;
}

}  // namespace ladderflow::cli
