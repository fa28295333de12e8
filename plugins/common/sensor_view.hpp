// What the sensor saw in each direction: the nearest range of the scan's
// returns over cells of bearing and elevation around the sensor at the
// origin, in the sensor's own frame. It answers, for a point a model
// predicts, whether the scan could have shown it:
//   - hidden: a return lies in front of it (and in front of the object
//     being checked, by `margin`): a drum before the ladder;
//   - unsampled: no beam went there: outside the sensor's vertical field
//     of view (the elevations the scan's returns span), or between two
//     lines or rings of the scan (returns just above and just below);
//   - expected: a beam passed near it. Where a beam inside the field of
//     view found nothing at all, that is evidence too: nothing is there.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "angle_cell.hpp"
#include "parallel.hpp"

namespace ladderflow {

class SensorView {
 public:
  enum class Sight { Expected, Hidden, Unsampled };

  // Only returns within `cone_rad` of `centre`'s direction are kept (the
  // region a check looks at); every return when `centre` is zero. The
  // field of view is read from all of them.
  // The cells of the returns are found on `threads` workers (the
  // bearing and elevation of every return is most of the cost); the
  // nearest range of each cell is then taken in index order. Only the
  // window of cells the kept returns span is stored (every other cell has
  // no return): a cone around a ladder is a few hundredths of the sphere,
  // whose 1440 x 721 cells would be 4 MB to clear for every check.
  SensorView(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3f& centre, double cone_rad,
             double cell_rad = 0.25 * M_PI / 180, double line_gap_rad = 4 * M_PI / 180, int threads = 1)
      : SensorView(points, std::vector<Cone>{{centre, cone_rad}}, cell_rad, line_gap_rad, threads) {}

  // A cone: the returns within `angle_rad` of `centre`'s direction.
  struct Cone {
    Eigen::Vector3f centre;
    double angle_rad;
  };
  // The returns within any of `cones` (every return when one of them is
  // the whole sphere): a ladder seen from close up is in no one narrow
  // cone, but in a few around its parts.
  SensorView(const std::vector<Eigen::Vector3f>& points, const std::vector<Cone>& cones, double cell_rad = 0.25 * M_PI / 180,
             double line_gap_rad = 4 * M_PI / 180, int threads = 1)
      : cell_(cell_rad),
        cells_(cell_rad),
        gap_cells_(static_cast<int>(std::ceil(line_gap_rad / cell_rad))),
        azimuths_(static_cast<int>(std::ceil(2 * M_PI / cell_rad))),
        elevations_(static_cast<int>(std::ceil(M_PI / cell_rad)) + 1) {
    bool everywhere = cones.empty();
    std::vector<Eigen::Vector3f> axes;
    std::vector<float> cos_cones;
    for (const Cone& cone : cones) {
      if (cone.centre.norm() < 1e-6f || cone.angle_rad >= M_PI) everywhere = true;
      if (everywhere) break;
      axes.push_back(cone.centre.normalized());
      cos_cones.push_back(static_cast<float>(std::cos(cone.angle_rad)));
    }
    // One cone around them all rejects most returns with one product: a
    // return within a cone lies within that cone's angle plus its axis's
    // angle from the mean axis (and a milliradian for rounding).
    Eigen::Vector3f mean_axis = Eigen::Vector3f::Zero();
    for (const auto& axis : axes) mean_axis += axis;
    double bound = M_PI;
    if (!everywhere && mean_axis.norm() > 1e-3f) {
      mean_axis.normalize();
      bound = 0;
      for (std::size_t k = 0; k < axes.size(); ++k)
        bound = std::max(bound, std::acos(std::clamp(static_cast<double>(mean_axis.dot(axes[k])), -1.0, 1.0)) + cones[k].angle_rad);
      bound += 1e-3;
    }
    const bool bounded = bound < M_PI;
    const float cos_bound = static_cast<float>(std::cos(std::min(bound, M_PI)));
    const auto in_a_cone = [&](const Eigen::Vector3f& p, float range) {
      if (bounded && p.dot(mean_axis) < cos_bound * range) return false;
      for (std::size_t k = 0; k < axes.size(); ++k)
        if (!(p.dot(axes[k]) < cos_cones[k] * range)) return true;
      return false;
    };
    constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> cell_of(points.size(), none);
    std::vector<int> rows((points.size() + 7) / 8, -1);
    parallel_ranges(points.size(), threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        const Eigen::Vector3f& p = points[i];
        const float range = p.norm();
        if (!(range > 1e-6f) || !std::isfinite(range)) continue;
        const bool sampled = i % 8 == 0;  // a sample is enough for the field of view
        const bool kept = everywhere || in_a_cone(p, range);
        if (!sampled && !kept) continue;
        const int e = elevation_cell(p, approx_elevation(p));
        if (sampled) rows[i / 8] = e;
        if (kept) cell_of[i] = static_cast<std::uint32_t>(azimuth_cell(p, approx_azimuth(p)) + e * azimuths_);
      }
    });
    place_window(cell_of);
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (cell_of[i] == none) continue;
      const int a = static_cast<int>(cell_of[i] % static_cast<std::uint32_t>(azimuths_));
      const int e = static_cast<int>(cell_of[i] / static_cast<std::uint32_t>(azimuths_));
      float& cell = nearest_[window_index(a, e)];
      cell = std::min(cell, points[i].norm());
    }
    rows.erase(std::remove(rows.begin(), rows.end(), -1), rows.end());
    // The field of view: the elevations of all but the outermost 0.1% of returns (of every eighth).
    if (!rows.empty()) {
      const std::size_t k = rows.size() / 1000;
      std::nth_element(rows.begin(), rows.begin() + static_cast<long>(k), rows.end());
      lowest_ = rows[k];
      std::nth_element(rows.begin(), rows.end() - 1 - static_cast<long>(k), rows.end());
      highest_ = rows[rows.size() - 1 - k];
    }
  }

  // `lateral_m`: how far from `p`, across the line of sight, a beam may
  // pass and still count as having looked at it. `front_m`: the range of
  // the checked object's own nearest surface in p's direction; a return
  // hides p when it is nearer than that (and than p) by `margin_m`, and
  // within half the lateral distance of p's line of sight.
  //
  // With `exact_window` (what the verification uses), a beam counts as
  // having looked at p only from a cell whose centre lies within the
  // lateral angle of p's direction; else from any cell of the window of
  // whole cells that angle spans around p's cell, which reaches up to two
  // cells farther (measured on 64-ring lidars, a third of the model points
  // it expected lay 3 to 5 cm from every beam at 3 m, and almost none was
  // confirmed within 3 cm).
  Sight sight(const Eigen::Vector3f& p, double lateral_m, double margin_m,
              double front_m = std::numeric_limits<double>::infinity(), bool exact_window = false) const {
    const double range = p.norm();
    if (!(range > 1e-6)) return Sight::Unsampled;
    const double limit = std::min(range, front_m) - margin_m;
    const double theta = std::min(0.5, lateral_m / range);
    const float elevation = approx_elevation(p), azimuth = approx_azimuth(p);
    const int e0 = elevation_cell(p, elevation), a0 = azimuth_cell(p, azimuth);
    const int de = static_cast<int>(std::ceil(theta / cell_));
    const int da = azimuth_span(p, theta);
    const int he = (de + 1) / 2, ha = (da + 1) / 2;
    if (exact_window) {
      // Hidden: a return nearer than the limit in the inner window.
      for (int e = std::max(0, e0 - he); e <= std::min(elevations_ - 1, e0 + he); ++e) {
        bool hidden = false;
        visit_row(e, a0 - ha, a0 + ha, [&](int, float r) { return hidden = r < limit; });
        if (hidden) return Sight::Hidden;
      }
      if (e0 < lowest_ || e0 > highest_) return Sight::Unsampled;
      // The cells whose centres lie within theta of p's direction (and at
      // least p's own): in cell units, row e's centre is at e + 0.5.
      const double te = (elevation + M_PI / 2) / cell_, ta = (azimuth + M_PI) / cell_;
      const double reach_e = std::max(0.5, theta / cell_);
      const double reach_a = std::max(0.5, theta / (cell_ * std::max(0.05, std::cos(static_cast<double>(elevation)))));
      const int e_lo = static_cast<int>(std::ceil(te - reach_e - 0.5)), e_hi = static_cast<int>(std::floor(te + reach_e - 0.5));
      const int a_lo = static_cast<int>(std::ceil(ta - reach_a - 0.5)), a_hi = static_cast<int>(std::floor(ta + reach_a - 0.5));
      if (any_return(e_lo, e_hi, a_lo, a_hi)) return Sight::Expected;
      if (any_return(e_hi + 1, e0 + gap_cells_, a0 - da, a0 + da) && any_return(e0 - gap_cells_, e_lo - 1, a0 - da, a0 + da))
        return Sight::Unsampled;
      return Sight::Expected;
    }
    // Hidden: a return nearer than the limit in the inner window (half as
    // wide each way). Sampled: any return in the whole window. Once one is
    // found, only the inner window's cells can change the answer.
    bool sampled = false;
    for (int e = std::max(0, e0 - de); e <= std::min(elevations_ - 1, e0 + de); ++e) {
      const bool inner_row = std::abs(e - e0) <= he;
      if (!inner_row) {
        if (!sampled) visit_row(e, a0 - da, a0 + da, [&](int, float) { return sampled = true; });
        continue;
      }
      bool hidden = false;
      if (sampled) {
        visit_row(e, a0 - ha, a0 + ha, [&](int, float r) { return hidden = r < limit; });
      } else {
        visit_row(e, a0 - da, a0 + da, [&](int a, float r) {
          if (r < limit && std::abs(a - a0) <= ha) return hidden = true;
          sampled = true;
          return false;
        });
      }
      if (hidden) return Sight::Hidden;
    }
    // Beyond the last line of the field of view nothing is seen, though
    // that line passes within `lateral_m` (a rung just under it).
    if (e0 < lowest_ || e0 > highest_) return Sight::Unsampled;
    if (sampled) return Sight::Expected;
    // Between two lines of the scan: returns a little above and a little below.
    if (any_return(e0 + de + 1, e0 + gap_cells_, a0 - da, a0 + da) && any_return(e0 - gap_cells_, e0 - de - 1, a0 - da, a0 + da))
      return Sight::Unsampled;
    return Sight::Expected;
  }

 private:
  // Whether any cell of rows e_from..e_to, columns a_from..a_to (around
  // the circle) holds a return.
  bool any_return(int e_from, int e_to, int a_from, int a_to) const {
    bool any = false;
    for (int e = std::max(0, e_from); e <= std::min(elevations_ - 1, e_to) && !any; ++e)
      visit_row(e, a_from, a_to, [&](int, float) { return any = true; });
    return any;
  }
  int azimuth_span(const Eigen::Vector3f& p, double theta) const {
    const double elevation = std::asin(std::clamp(static_cast<double>(p.z()) / p.norm(), -1.0, 1.0));
    return std::min(azimuths_ / 2, static_cast<int>(std::ceil(theta / (cell_ * std::max(0.05, std::cos(elevation))))));
  }
  // visit(a, range) for the cells of row e from column `from` to `to`
  // (taken around the circle) that hold a return, until visit returns
  // true. Cells outside the window hold no return.
  template <class Visit>
  void visit_row(int e, int from, int to, Visit&& visit) const {
    if (e < first_row_ || e >= first_row_ + height_ || to < from) return;
    const float* row = nearest_.data() + static_cast<std::size_t>(e - first_row_) * static_cast<std::size_t>(width_);
    int offset = ((from - first_column_) % azimuths_ + azimuths_) % azimuths_;
    for (int a = from; a <= to; ++a) {
      if (offset < width_ && std::isfinite(row[offset]) && visit(a, row[offset])) return;
      if (++offset == azimuths_) offset = 0;
    }
  }
  std::size_t window_index(int a, int e) const {
    const int offset = ((a - first_column_) % azimuths_ + azimuths_) % azimuths_;
    return static_cast<std::size_t>(e - first_row_) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(offset);
  }
  // The rows the returns span, and the columns around the circle outside
  // the widest run of columns with none.
  void place_window(const std::vector<std::uint32_t>& cell_of) {
    constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
    std::vector<char> used(static_cast<std::size_t>(azimuths_), 0);
    int low = elevations_, high = -1;
    for (std::uint32_t c : cell_of) {
      if (c == none) continue;
      used[c % static_cast<std::uint32_t>(azimuths_)] = 1;
      const int e = static_cast<int>(c / static_cast<std::uint32_t>(azimuths_));
      low = std::min(low, e), high = std::max(high, e);
    }
    if (high < 0) return;  // no return in the cone: an empty window
    int gap_end = 0, gap = 0;  // the widest run of empty columns ends just before gap_end
    for (int start = 0, run = 0; start < 2 * azimuths_; ++start) {
      run = used[static_cast<std::size_t>(start % azimuths_)] ? 0 : run + 1;
      if (run > gap && run <= azimuths_) gap = run, gap_end = (start + 1) % azimuths_;
    }
    first_column_ = gap_end;
    width_ = azimuths_ - gap;
    first_row_ = low;
    height_ = high - low + 1;
    nearest_.assign(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), std::numeric_limits<float>::infinity());
  }
  // The cells are floor((atan2f + offset) / cell) as before, atan2f called
  // only near a cell's edge (angle_cell.hpp); sight() works the polynomial
  // angles out once for both the cells and its exact window.
  static float approx_azimuth(const Eigen::Vector3f& p) { return approx_atan2(p.y(), p.x()); }
  static float approx_elevation(const Eigen::Vector3f& p) { return approx_atan2(p.z(), std::sqrt(p.x() * p.x() + p.y() * p.y())); }
  int azimuth_cell(const Eigen::Vector3f& p, float approx) const {
    const int a = cells_.of(approx, M_PI, [&] { return std::atan2(p.y(), p.x()); });
    return std::clamp(a, 0, azimuths_ - 1);
  }
  int elevation_cell(const Eigen::Vector3f& p, float approx) const {
    const int e = cells_.of(approx, M_PI / 2, [&] { return std::atan2(p.z(), std::hypot(p.x(), p.y())); });
    return std::clamp(e, 0, elevations_ - 1);
  }

  double cell_;
  AngleCells cells_;
  int gap_cells_, azimuths_, elevations_;
  int lowest_ = 0, highest_ = 0;
  int first_column_ = 0, width_ = 0, first_row_ = 0, height_ = 0;  // the window of cells stored
  std::vector<float> nearest_;
};

}  // namespace ladderflow
