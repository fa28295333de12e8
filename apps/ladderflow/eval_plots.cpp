#include "eval_plots.hpp"

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <unistd.h>
#include <functional>

#include "ladderflow/errors.hpp"

namespace ladderflow::cli::plot {

namespace {

// Matplotlib's first colours: told apart by most colour-blind readers too.
const double kPalette[][3] = {{0.12, 0.47, 0.71}, {1.00, 0.50, 0.05}, {0.17, 0.63, 0.17}, {0.84, 0.15, 0.16},
                              {0.58, 0.40, 0.74}, {0.55, 0.34, 0.29}, {0.89, 0.47, 0.76}, {0.50, 0.50, 0.50}};
constexpr int kLeft = 70, kRight = 36, kTop = 82, kBottom = 70;

void set_colour(cairo_t* cr, std::size_t i, double alpha = 1.0) {
  const double* c = kPalette[i % (sizeof(kPalette) / sizeof(kPalette[0]))];
  cairo_set_source_rgba(cr, c[0], c[1], c[2], alpha);
}

void grey(cairo_t* cr, double level) { cairo_set_source_rgb(cr, level, level, level); }

double text_width(cairo_t* cr, const std::string& s) {
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  return e.x_advance;
}

// `align` 0 left, 0.5 centred, 1 right of x; y is the baseline.
void text(cairo_t* cr, double x, double y, const std::string& s, double align = 0) {
  cairo_move_to(cr, x - align * text_width(cr, s), y);
  cairo_show_text(cr, s.c_str());
}

void font(cairo_t* cr, double size, bool bold = false) {
  cairo_select_font_face(cr, "sans-serif", CAIRO_FONT_SLANT_NORMAL, bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
}

// The text cut with "..." to fit `width` pixels.
std::string fitted(cairo_t* cr, std::string s, double width) {
  if (text_width(cr, s) <= width) return s;
  while (!s.empty() && text_width(cr, s + "...") > width) s.pop_back();
  return s + "...";
}

std::string format(const char* pattern, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), pattern, value);
  return buffer;
}

void line(cairo_t* cr, double x0, double y0, double x1, double y1) {
  cairo_move_to(cr, x0, y0);
  cairo_line_to(cr, x1, y1);
  cairo_stroke(cr);
}

// A step of 1, 2 or 5 times a power of ten giving about `count` ticks up to `top`.
double nice_step(double top, int count) {
  const double raw = top / count;
  const double decade = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * decade >= raw) return m * decade;
  return 10 * decade;
}

class Canvas {
 public:
  explicit Canvas(const std::string& title) {
    surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, kWidth, kHeight);
    cr = cairo_create(surface_);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
    grey(cr, 0.1);
    font(cr, 17, true);
    text(cr, kWidth / 2.0, 26, fitted(cr, title, kWidth - 20), 0.5);
  }
  ~Canvas() { cairo_destroy(cr); cairo_surface_destroy(surface_); }
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  // One row of colour swatches and labels, centred under the title.
  void legend(const std::vector<std::string>& labels) {
    font(cr, 12.5);
    double total = 0;
    for (const auto& l : labels) total += 22 + text_width(cr, l) + 18;
    double x = std::max(10.0, (kWidth - total) / 2);
    for (std::size_t i = 0; i < labels.size(); ++i) {
      set_colour(cr, i);
      cairo_rectangle(cr, x, 43, 16, 12);
      cairo_fill(cr);
      grey(cr, 0.1);
      text(cr, x + 22, 54, labels[i]);
      x += 22 + text_width(cr, labels[i]) + 18;
    }
  }

  // A rotated label left of the plot, and one under it.
  void axis_labels(const std::string& x_label, const std::string& y_label) {
    grey(cr, 0.15);
    font(cr, 13);
    text(cr, kLeft + (kWidth - kLeft - kRight) / 2.0, kHeight - 10, x_label, 0.5);
    cairo_save(cr);
    cairo_translate(cr, 18, kTop + (kHeight - kTop - kBottom) / 2.0);
    cairo_rotate(cr, -M_PI / 2);
    text(cr, 0, 0, y_label, 0.5);
    cairo_restore(cr);
  }

  // Horizontal grid lines and labels for a share from 0 to 100%.
  void share_axis(double left, double top, double width, double height) {
    font(cr, 11.5);
    for (int p = 0; p <= 100; p += 20) {
      const double y = top + height * (1 - p / 100.0);
      grey(cr, p == 0 ? 0.3 : 0.88);
      cairo_set_line_width(cr, 1);
      line(cr, left, std::round(y) + 0.5, left + width, std::round(y) + 0.5);
      grey(cr, 0.25);
      text(cr, left - 6, y + 4, std::to_string(p) + "%", 1);
    }
  }

  void message(const std::string& s) {
    grey(cr, 0.45);
    font(cr, 15);
    text(cr, kLeft + (kWidth - kLeft - kRight) / 2.0, kTop + (kHeight - kTop - kBottom) / 2.0, s, 0.5);
  }

  void write(const std::string& path) {
    cairo_surface_flush(surface_);
    const std::filesystem::path target(path);
    const std::string temporary =
        (target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(::getpid()))).string();
    const auto status = cairo_surface_write_to_png(surface_, temporary.c_str());
    std::error_code ec;
    if (status == CAIRO_STATUS_SUCCESS) std::filesystem::rename(temporary, target, ec);
    if (status != CAIRO_STATUS_SUCCESS || ec) {
      std::filesystem::remove(temporary, ec);
      throw RunError(path + ": cannot write the picture" +
                     (status != CAIRO_STATUS_SUCCESS ? std::string(": ") + cairo_status_to_string(status) : std::string()));
    }
  }

  cairo_t* cr;

 private:
  cairo_surface_t* surface_;
};

// A logarithmic x axis from 10^lo to 10^hi (hi may fall between decades):
// grid lines at each decade and its multiples, a label at each decade.
struct LogAxis {
  double left, width, lo, hi;
  double px(double x) const {
    const double e = std::log10(std::max(x, 1e-300));
    return left + width * (std::clamp(e, lo, hi) - lo) / (hi - lo);
  }
  void draw(cairo_t* cr, double top, double bottom, const std::function<std::string(double)>& label) const {
    for (int d = static_cast<int>(std::floor(lo)); d <= static_cast<int>(std::floor(hi)); ++d) {
      for (int m = 1; m <= 9; ++m) {
        const double v = m * std::pow(10.0, d);
        if (std::log10(v) < lo - 1e-9 || std::log10(v) > hi + 1e-9) continue;
        const double x = std::round(px(v)) + 0.5;
        grey(cr, m == 1 ? 0.8 : 0.93);
        cairo_set_line_width(cr, 1);
        line(cr, x, top, x, bottom + (m == 1 ? 5 : 2));
      }
      const double v = std::pow(10.0, d);
      if (std::log10(v) < lo - 1e-9) continue;
      grey(cr, 0.25);
      font(cr, 11.5);
      const std::string s = label(v);
      // Kept inside the picture at its right edge.
      const double x = std::min(px(v), kWidth - 4 - text_width(cr, s) / 2);
      text(cr, x, bottom + 18, s, 0.5);
    }
  }
};

}  // namespace

void draw_bars(const std::string& path, const BarChart& chart) {
  Canvas canvas(chart.title);
  cairo_t* cr = canvas.cr;
  std::vector<std::string> labels;
  for (const auto& s : chart.series) labels.push_back(s.label);
  canvas.legend(labels);
  const double pw = kWidth - kLeft - kRight, ph = kHeight - kTop - kBottom;
  canvas.share_axis(kLeft, kTop, pw, ph);
  canvas.axis_labels(chart.x_label, chart.y_label);
  if (chart.categories.empty() || chart.series.empty()) {
    canvas.message(chart.empty_message);
    canvas.write(path);
    return;
  }
  const std::size_t k = chart.categories.size(), g = chart.series.size();
  const double cw = pw / k, group = cw * 0.82, bw = group / g;
  for (std::size_t c = 0; c < k; ++c) {
    const double x0 = kLeft + c * cw + (cw - group) / 2;
    bool any = false;
    for (std::size_t s = 0; s < g; ++s) {
      const double share = c < chart.series[s].share.size() ? chart.series[s].share[c] : NAN;
      if (!std::isfinite(share)) continue;
      any = true;
      const double h = std::max(2.0, std::clamp(share, 0.0, 1.0) * ph);  // 0% still shows as a line
      set_colour(cr, s);
      cairo_rectangle(cr, x0 + s * bw + 0.5, kTop + ph - h, std::max(1.0, bw - 1.5), h);
      cairo_fill(cr);
      if (bw >= 21) {
        grey(cr, 0.2);
        font(cr, bw >= 30 ? 11 : 9.5);
        text(cr, x0 + (s + 0.5) * bw, kTop + ph - h - 4, format("%.0f%%", 100 * share), 0.5);
      }
    }
    if (!any) {
      grey(cr, 0.6);
      font(cr, 10.5);
      text(cr, x0 + group / 2, kTop + ph - 8, "no scans", 0.5);
    }
    // The category's name, shrunk to fit its width, and its scan count.
    grey(cr, 0.15);
    double size = 12;
    font(cr, size);
    while (size > 8 && text_width(cr, chart.categories[c]) > cw - 3) font(cr, size -= 0.5);
    text(cr, kLeft + (c + 0.5) * cw, kTop + ph + 17, chart.categories[c], 0.5);
    if (c < chart.notes.size()) {
      grey(cr, 0.45);
      size = 11;
      font(cr, size);
      while (size > 7.5 && text_width(cr, chart.notes[c]) > cw - 2) font(cr, size -= 0.5);
      text(cr, kLeft + (c + 0.5) * cw, kTop + ph + 33, chart.notes[c], 0.5);
    }
  }
  canvas.write(path);
}

void draw_cdf(const std::string& path, const CdfChart& chart) {
  Canvas canvas(chart.title);
  cairo_t* cr = canvas.cr;
  std::vector<std::string> labels;
  for (const auto& c : chart.curves) labels.push_back(c.label);
  canvas.legend(labels);
  const double pw = kWidth - kLeft - kRight, ph = kHeight - kTop - kBottom;
  canvas.share_axis(kLeft, kTop, pw, ph);
  canvas.axis_labels(chart.x_label, chart.y_label);
  double lowest = INFINITY, highest = 0;
  for (const auto& c : chart.curves)
    for (double e : c.sorted_errors)
      if (std::isfinite(e) && e > 0) lowest = std::min(lowest, e), highest = std::max(highest, e);
  if (!std::isfinite(lowest)) {
    canvas.message(chart.empty_message);
    canvas.write(path);
    return;
  }
  if (std::isfinite(chart.threshold) && chart.threshold > 0)
    lowest = std::min(lowest, chart.threshold), highest = std::max(highest, chart.threshold);
  // Whole decades, at least two, the smallest 1e-6; the top no further than x_cap.
  double lo = std::floor(std::log10(std::max(lowest, 1e-6))), hi = std::ceil(std::log10(highest));
  if (hi - lo < 2) lo = hi - 2;
  if (std::isfinite(chart.x_cap) && chart.x_cap > 0 && std::log10(chart.x_cap) < hi)
    hi = std::max(lo + 1, std::log10(chart.x_cap));
  const LogAxis axis{kLeft, pw, lo, hi};
  auto px = [&](double x) { return axis.px(x); };
  auto py = [&](double share) { return kTop + ph * (1 - share); };
  axis.draw(cr, kTop, kTop + ph, [&](double v) {
    if (chart.unit == "m") return v < 0.01 ? format("%g mm", v * 1000) : v < 1 ? format("%g cm", v * 100) : format("%g m", v);
    return format("%g", v) + (chart.unit.empty() ? "" : " " + chart.unit);
  });
  if (std::isfinite(chart.threshold)) {
    const double x = std::round(px(chart.threshold)) + 0.5;
    const double dash[] = {5, 4};
    cairo_set_dash(cr, dash, 2, 0);
    grey(cr, 0.35);
    cairo_set_line_width(cr, 1.2);
    line(cr, x, kTop, x, kTop + ph);
    cairo_set_dash(cr, nullptr, 0, 0);
    font(cr, 11);
    text(cr, x + 4, kTop + 12, chart.threshold_label);
  }
  cairo_save(cr);
  cairo_rectangle(cr, kLeft, kTop - 2, pw + 2, ph + 4);
  cairo_clip(cr);
  for (std::size_t i = 0; i < chart.curves.size(); ++i) {
    const auto& c = chart.curves[i];
    if (c.total == 0) continue;
    set_colour(cr, i);
    cairo_set_line_width(cr, 2.2);
    cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
    double share = 0;
    cairo_move_to(cr, kLeft, py(0));
    for (std::size_t k = 0; k < c.sorted_errors.size(); ++k) {
      const double x = px(std::max(c.sorted_errors[k], 1e-12));
      cairo_line_to(cr, x, py(share));
      share = static_cast<double>(k + 1) / c.total;
      cairo_line_to(cr, x, py(share));
    }
    cairo_line_to(cr, kLeft + pw, py(share));
    cairo_stroke(cr);
  }
  cairo_restore(cr);
  canvas.write(path);
}

std::size_t hbar_rows_per_group(std::size_t groups) {
  const std::size_t rows = (kHeight - kTop - 50) / 14;  // no row under 14 px
  const std::size_t per = rows / std::max<std::size_t>(1, groups);
  return per > 4 ? per - 1 : 3;  // one row of each group is its header
}

void draw_hbars(const std::string& path, const HBarChart& chart) {
  Canvas canvas(chart.title);
  cairo_t* cr = canvas.cr;
  std::vector<std::string> labels;
  for (const auto& g : chart.groups) labels.push_back(g.name);
  canvas.legend(labels);
  const double left = 230, right = kWidth - 80, top = kTop, bottom = kHeight - 50;
  std::size_t rows = 0;
  double top_value = 0;
  for (const auto& g : chart.groups) {
    rows += 1 + g.rows.size();
    for (const auto& r : g.rows)
      if (std::isfinite(r.value)) top_value = std::max(top_value, r.value);
  }
  if (rows == chart.groups.size()) {
    canvas.message(chart.empty_message);
    canvas.write(path);
    return;
  }
  if (top_value <= 0) top_value = 1;
  // Graphs whose slowest nodes differ more than five times are drawn on a
  // logarithmic axis: on a shared linear one the fast graph's bars vanish.
  double smallest = INFINITY, smallest_top = INFINITY;
  for (const auto& g : chart.groups) {
    double group_top = 0;
    for (const auto& r : g.rows)
      if (std::isfinite(r.value) && r.value > 0) smallest = std::min(smallest, r.value), group_top = std::max(group_top, r.value);
    if (group_top > 0) smallest_top = std::min(smallest_top, group_top);
  }
  const bool logarithmic = std::isfinite(smallest_top) && top_value / smallest_top > 5;
  std::function<double(double)> px;
  if (logarithmic) {
    const double hi = std::ceil(std::log10(top_value));
    const LogAxis axis{left, right - left, std::max(hi - 5, std::floor(std::log10(smallest))), hi};
    axis.draw(cr, top, bottom, [](double v) { return format("%g", v); });
    px = [axis](double v) { return axis.px(v); };
  } else {
    const double step = nice_step(top_value, 5);
    const double x_max = std::ceil(top_value / step) * step;
    px = [=](double v) { return left + (right - left) * v / x_max; };
    for (double v = 0; v <= x_max + step / 2; v += step) {
      const double x = std::round(px(v)) + 0.5;
      grey(cr, v == 0 ? 0.3 : 0.88);
      cairo_set_line_width(cr, 1);
      line(cr, x, top, x, bottom + 4);
      grey(cr, 0.25);
      font(cr, 11.5);
      text(cr, x, bottom + 18, format("%g", v), 0.5);
    }
  }
  grey(cr, 0.15);
  font(cr, 13);
  text(cr, (left + right) / 2, kHeight - 10, chart.x_label + (logarithmic ? " (logarithmic)" : ""), 0.5);
  const double rh = std::min(24.0, (bottom - top) / rows);
  const double label_size = std::clamp(rh * 0.68, 9.0, 12.5);
  double y = top;
  for (std::size_t gi = 0; gi < chart.groups.size(); ++gi) {
    const auto& g = chart.groups[gi];
    set_colour(cr, gi);
    font(cr, label_size + 0.5, true);
    text(cr, 8, y + rh * 0.72, fitted(cr, g.label, left + 150));
    y += rh;
    for (const auto& r : g.rows) {
      grey(cr, 0.15);
      font(cr, label_size);
      text(cr, left - 6, y + rh * 0.70, fitted(cr, r.label, left - 20), 1);
      if (std::isfinite(r.value)) {
        set_colour(cr, gi);
        cairo_rectangle(cr, left, y + rh * 0.15, std::max(1.0, px(r.value) - left), rh * 0.7);
        cairo_fill(cr);
        grey(cr, 0.2);
        text(cr, px(r.value) + 4, y + rh * 0.70, format(r.value < 10 ? "%.2f " : "%.1f ", r.value) + chart.value_unit);
      }
      y += rh;
    }
  }
  canvas.write(path);
}

}  // namespace ladderflow::cli::plot
