// An evaluation's summary, computed from its run records alone, so that a
// resumed run and merged shards give the summary one run would have given.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ladderflow::cli {

struct SummaryContext {
  std::string scenes;  // the scene folder, as given
  int repeats = 1;
  bool paper_table = false;
  bool print = true;  // the report on stdout
};

// One graph's summary: rates, error statistics, times, and `runs` (the
// records, in order). Prints the report unless !context.print.
nlohmann::json summarize(const std::string& graph_path, const std::vector<nlohmann::json>& records,
                         const SummaryContext& context);

// The summary file: one graph's summary, or {scenes, graphs: [...]} for
// several, after printing the comparison table. `records` hold every graph's
// runs; `graph_paths` the graphs in command-line order.
nlohmann::json summary_file(const std::vector<std::string>& graph_paths, const std::vector<nlohmann::json>& records,
                            const SummaryContext& context);

// The records held in a summary file (either shape).
std::vector<nlohmann::json> records_of_summary(const nlohmann::json& summary);
// The graphs of a summary file, in order.
std::vector<std::string> graphs_of_summary(const nlohmann::json& summary);

}  // namespace ladderflow::cli
