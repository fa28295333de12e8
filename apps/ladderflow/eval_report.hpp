// ladderflow eval --report DIR: pictures of how the graphs of one eval did
// (PNG, 800 x 500, through cairo) and DIR/report.md, which shows them
// under the summary table (docs/evaluation.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ladderflow::cli {

// The pictures write_eval_report makes in DIR, in the order report.md
// shows them.
const std::vector<std::string>& eval_report_pictures();

// Fails early, before a long eval: throws UsageError naming DIR when DIR
// cannot be made or is not a folder that can be written.
void check_report_dir(const std::string& dir);

// Makes DIR (and its parents) and writes into it, each file atomically
// (a temporary beside it, then rename): the pictures above and report.md.
// `summaries` are eval's per-graph summaries (summarize() in
// eval_summary.hpp, or the "graphs" of its --output file), in the order given
// on the command line: the first is the reference of the time ratios. Of
// each it reads graph, scenes, repeat, median_position_error_m,
// median_rotation_error_deg, median_time_ms, mean_node_ms and runs; of
// each run has_ladder, found, success, status, position_error_m,
// rotation_error_deg, time_ms and, for the success plots, distance_m,
// view_angle_deg and noise_m (scene_facts in eval_scene_facts.hpp); a run
// without one of those (absent, null or NaN) is left out of that plot and
// counted in report.md. `command_line` is quoted in report.md as what made
// it. Throws UsageError or RunError naming DIR or the file that could not
// be written.
void write_eval_report(const std::string& dir, const std::vector<nlohmann::json>& summaries,
                       const std::string& command_line);

}  // namespace ladderflow::cli
