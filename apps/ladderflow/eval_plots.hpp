// The charts of eval's report (eval_report.hpp), drawn with cairo and
// written as PNG atomically (a temporary file beside it, then rename).
// Each takes its data already binned or sorted; NaN means "nothing here".
#pragma once

#include <cmath>
#include <string>
#include <vector>

namespace ladderflow::cli::plot {

constexpr int kWidth = 800;
constexpr int kHeight = 500;

// Bars grouped by category, one series per graph: a share from 0 to 1
// each, NaN for no bar (no scans in that category).
struct BarSeries {
  std::string label;
  std::vector<double> share;  // one per category
};
struct BarChart {
  std::string title, x_label, y_label;
  std::vector<std::string> categories;
  std::vector<std::string> notes;  // under each category's name: "n=12"
  std::vector<BarSeries> series;
  std::string empty_message;  // drawn instead when there is no category
};

// A step curve per graph: the share of all `total` scans whose error is at
// most x, drawn over a logarithmic x from x_min to x_max.
struct CdfCurve {
  std::string label;
  std::vector<double> sorted_errors;  // of the scans found
  std::size_t total = 0;              // scans with a ladder
};
struct CdfChart {
  std::string title, x_label, y_label;
  std::vector<CdfCurve> curves;
  double threshold = NAN;  // a dashed vertical line (the success limit)
  std::string threshold_label;
  double x_cap = NAN;  // the axis ends here at the latest (180 deg)
  std::string unit;    // after the decade tick labels, or "m" for 1 mm .. 10 m style labels
  std::string empty_message;
};

// Horizontal bars in groups (one group per graph, bars in its colour).
struct HBarRow {
  std::string label;
  double value = 0;
};
struct HBarGroup {
  std::string name;   // in the legend
  std::string label;  // over the group's bars
  std::vector<HBarRow> rows;
};
struct HBarChart {
  std::string title, x_label, value_unit;
  std::vector<HBarGroup> groups;
  std::string empty_message;
};

// Each throws ladderflow::RunError naming `path` when it cannot be written.
void draw_bars(const std::string& path, const BarChart& chart);
void draw_cdf(const std::string& path, const CdfChart& chart);
void draw_hbars(const std::string& path, const HBarChart& chart);

// How many node rows fit in draw_hbars' picture for `groups` groups: the
// caller folds the smallest nodes of each group into one "others" row.
std::size_t hbar_rows_per_group(std::size_t groups);

}  // namespace ladderflow::cli::plot
