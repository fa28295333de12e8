// The nearest range seen in each direction from the sensor, over cells of
// bearing and elevation: what a set of points hides behind it. Used to
// skip the parts of a check that the checked object itself hides (a
// ladder seen near edge on hides its own holes behind the near rail).
//
// The cells are kept as a table over the box of cells the points span
// (verification asks nine cells for each of thousands of points, seven
// poses a scan), or in a hash map when that box would be large (an object
// across the bearing's -pi/pi seam, seen from far with fine cells); the
// cells' bearing and elevation come from angle_cell.hpp.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

#include "angle_cell.hpp"

namespace ladderflow {

class DepthBuffer {
 public:
  // Cells `cell_rad` wide in bearing and elevation.
  DepthBuffer(const std::vector<Eigen::Vector3f>& points, double cell_rad) : cell_(cell_rad), cells_(cell_rad) {
    std::vector<Cell> cells;
    cells.reserve(points.size());
    for (const auto& p : points) cells.push_back(cell_of(p));
    for (const auto& c : cells) {
      lo_ = {std::min(lo_.first, c.first), std::min(lo_.second, c.second)};
      hi_ = {std::max(hi_.first, c.first), std::max(hi_.second, c.second)};
    }
    const double span = cells.empty() ? 0.0
                                      : static_cast<double>(hi_.first - lo_.first + 1) * static_cast<double>(hi_.second - lo_.second + 1);
    table_ = span > 0 && span <= kMaxTable;
    if (table_) {
      rows_ = hi_.second - lo_.second + 1;
      dense_.assign(static_cast<std::size_t>(span), std::numeric_limits<float>::infinity());
    } else {
      sparse_.reserve(points.size());
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      const float range = points[i].norm();
      if (table_) {
        float& cell = dense_[slot(cells[i])];
        cell = std::min(cell, range);
      } else {
        const auto [it, inserted] = sparse_.emplace(key(cells[i]), range);
        if (!inserted) it->second = std::min(it->second, range);
      }
    }
  }

  // The nearest range of the buffer in p's cell and the eight around it
  // (infinity where it has none).
  float nearest(const Eigen::Vector3f& p) const {
    const auto [a, e] = cell_of(p);
    float best = std::numeric_limits<float>::infinity();
    for (std::int64_t da = -1; da <= 1; ++da)
      for (std::int64_t de = -1; de <= 1; ++de) best = std::min(best, at({a + da, e + de}));
    return best;
  }

  // Whether a point of the buffer lies in front of `p` by more than
  // `margin_m`, in p's cell or the eight around it.
  bool hidden(const Eigen::Vector3f& p, float margin_m) const {
    const auto [a, e] = cell_of(p);
    const float range = p.norm();
    for (std::int64_t da = -1; da <= 1; ++da)
      for (std::int64_t de = -1; de <= 1; ++de)
        if (at({a + da, e + de}) < range - margin_m) return true;
    return false;
  }

 private:
  using Cell = std::pair<std::int64_t, std::int64_t>;
  static constexpr double kMaxTable = 1 << 22;  // 16 MB of floats

  Cell cell_of(const Eigen::Vector3f& p) const {
    const float flat = std::sqrt(p.x() * p.x() + p.y() * p.y());
    return {cells_.of(approx_atan2(p.y(), p.x()), 0.0, [&] { return std::atan2(p.y(), p.x()); }),
            cells_.of(approx_atan2(p.z(), flat), 0.0, [&] { return std::atan2(p.z(), std::hypot(p.x(), p.y())); })};
  }
  static std::int64_t key(const Cell& c) { return c.first * 2000003 + c.second; }
  std::size_t slot(const Cell& c) const {
    return static_cast<std::size_t>(c.first - lo_.first) * static_cast<std::size_t>(rows_) + static_cast<std::size_t>(c.second - lo_.second);
  }
  float at(const Cell& c) const {
    if (table_) {
      if (c.first < lo_.first || c.first > hi_.first || c.second < lo_.second || c.second > hi_.second)
        return std::numeric_limits<float>::infinity();
      return dense_[slot(c)];
    }
    const auto it = sparse_.find(key(c));
    return it == sparse_.end() ? std::numeric_limits<float>::infinity() : it->second;
  }

  double cell_;
  AngleCells cells_;
  Cell lo_{std::numeric_limits<std::int64_t>::max(), std::numeric_limits<std::int64_t>::max()};
  Cell hi_{std::numeric_limits<std::int64_t>::min(), std::numeric_limits<std::int64_t>::min()};
  bool table_ = false;
  std::int64_t rows_ = 0;
  std::vector<float> dense_;
  std::unordered_map<std::int64_t, float> sparse_;
};

}  // namespace ladderflow
