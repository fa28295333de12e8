// All the points of a cloud within a fixed radius of a query, from a grid
// of cells at least that wide: the points of the 27 cells around the
// query's. For one radius over a whole cloud this is several times cheaper
// than a k-d tree (no descent, points of a cell side by side in memory),
// and it may be asked from several threads at once (it is read-only).
//
// The answer is FLANN's (PCL's FlannSearch::radiusSearch, exact search),
// point for point: the squared distance is summed in float in x, y, z
// order as FLANN's L2_Simple does, a point is in when it is strictly less
// than the squared radius (as float, as PCL passes it), and sorted results
// are by distance then index, as FLANN sorts them. A test checks the lists
// against FlannSearch (tests/unit/test_radius_grid.cpp).
//
// A column's points within reach lie side by side, so their distances are
// computed four at a time; the neighbourhoods of every point of the grid
// are found sweeping it column by column (sweep_neighbourhoods).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

#include "parallel.hpp"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace ladderflow {

class RadiusGrid {
 public:
  // `radius_m`: the radius that will be asked for (a larger one is
  // answered too, from more cells).
  RadiusGrid(const std::vector<Eigen::Vector3f>& points, double radius_m) {
    std::vector<std::uint32_t> finite;
    finite.reserve(points.size());
    lo_ = Eigen::Vector3f::Constant(std::numeric_limits<float>::max());
    Eigen::Vector3f hi = -lo_;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!points[i].allFinite()) continue;
      finite.push_back(static_cast<std::uint32_t>(i));
      lo_ = lo_.cwiseMin(points[i]);
      hi = hi.cwiseMax(points[i]);
    }
    if (finite.empty()) return;
    // A little wider than the radius: a point within it is then never two
    // cells away, however the cell index rounds.
    cell_ = static_cast<float>(radius_m * 1.01 + 1e-6);
    const auto cells_along = [&](float extent) { return static_cast<double>(std::floor(extent / cell_)) + 1; };
    // Columns (x, y) are a dense table; a very wide cloud gets wider cells.
    while (cells_along(hi.x() - lo_.x()) * cells_along(hi.y() - lo_.y()) > 4e6) cell_ *= 2;
    nx_ = static_cast<int>(cells_along(hi.x() - lo_.x()));
    ny_ = static_cast<int>(cells_along(hi.y() - lo_.y()));
    const std::size_t columns = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
    std::vector<std::uint32_t> column(finite.size());
    start_.assign(columns + 1, 0);
    for (std::size_t k = 0; k < finite.size(); ++k) {
      const Eigen::Vector3f& p = points[finite[k]];
      column[k] = static_cast<std::uint32_t>(column_of(cell(p.x(), lo_.x(), nx_), cell(p.y(), lo_.y(), ny_)));
      ++start_[column[k] + 1];
    }
    std::partial_sum(start_.begin(), start_.end(), start_.begin());
    // Counting sort by column (index order kept), then each column by height.
    std::vector<std::uint32_t> fill(start_.begin(), start_.end() - 1);
    index_.resize(finite.size());
    for (std::size_t k = 0; k < finite.size(); ++k) index_[fill[column[k]]++] = finite[k];
    std::vector<std::pair<int, std::uint32_t>> by_height;
    for (std::size_t c = 0; c < columns; ++c) {
      if (start_[c + 1] - start_[c] < 2) continue;
      by_height.clear();
      for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) by_height.emplace_back(z_cell(points[index_[k]].z()), index_[k]);
      std::sort(by_height.begin(), by_height.end());
      for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) index_[k] = by_height[k - start_[c]].second;
    }
    x_.resize(index_.size()), y_.resize(index_.size()), z_.resize(index_.size()), zc_.resize(index_.size());
    for (std::size_t k = 0; k < index_.size(); ++k) {
      const Eigen::Vector3f& p = points[index_[k]];
      x_[k] = p.x(), y_[k] = p.y(), z_[k] = p.z(), zc_[k] = z_cell(p.z());
    }
  }

  // visit(index, squared distance) for every point with a squared distance
  // to `q` below `radius_m` squared (as float), in no particular order.
  template <class Visit>
  void visit_within(const Eigen::Vector3f& q, double radius_m, Visit&& visit) const {
    const float limit = static_cast<float>(radius_m * radius_m);
    scan(q, radius_m, limit, [&](std::size_t k, float d) {
      if (d < limit) visit(static_cast<int>(index_[k]), d);
      return false;
    });
  }

  // Where each of the `n` points the grid was made from lies in the grid's
  // order (a point that is not finite: nowhere, the largest value).
  std::vector<std::uint32_t> places(std::size_t n) const {
    std::vector<std::uint32_t> place(n, std::numeric_limits<std::uint32_t>::max());
    for (std::size_t k = 0; k < index_.size(); ++k) place[index_[k]] = static_cast<std::uint32_t>(k);
    return place;
  }

  // visit_within for the grid's own point at `place`, over the points after
  // it in the grid's order only: asked for every point, each pair within
  // the radius is met once (from the first of the two), at half the cost.
  template <class Visit>
  void visit_later_within(std::uint32_t place, double radius_m, Visit&& visit) const {
    if (place >= index_.size()) return;
    const float limit = static_cast<float>(radius_m * radius_m);
    scan(Eigen::Vector3f(x_[place], y_[place], z_[place]), radius_m, limit, [&](std::size_t k, float d) {
      if (d < limit) visit(static_cast<int>(index_[k]), d);
      return false;
    }, place + std::size_t{1});
  }

  // Whether some point's squared distance to `q` (as FLANN sums it) is at
  // most radius_m squared: what "its nearest neighbour is within radius_m"
  // says of FLANN's nearest, without finding the nearest. Stops at the first.
  bool any_within(const Eigen::Vector3f& q, double radius_m) const {
    const double limit = radius_m * radius_m;
    bool found = false;
    // No float above the limit passes it: the float just over it is a bound.
    const float bound = std::nextafter(static_cast<float>(limit), std::numeric_limits<float>::infinity());
    scan(q, radius_m, bound, [&](std::size_t, float d) { return found = d <= limit; });
    return found;
  }

  // The neighbours of `q` within `radius_m`, sorted as FLANN sorts them
  // (by squared distance, then index). `scratch` is the caller's, one per
  // thread: a thread_local here would cost a call into the loader for
  // every query (this is a plugin library, opened at run time). A squared
  // distance is never negative, so its bits order as it does: each
  // neighbour is one 64-bit key (distance bits, then index), and the sort
  // compares integers.
  using Scratch = std::vector<std::uint64_t>;
  void within(const Eigen::Vector3f& q, double radius_m, std::vector<int>& indices, std::vector<float>& squared,
              Scratch& scratch) const {
    scratch.clear();
    visit_within(q, radius_m, [&](int i, float d) { scratch.push_back(neighbour_key(d, static_cast<std::uint32_t>(i))); });
    std::sort(scratch.begin(), scratch.end());
    indices.resize(scratch.size());
    squared.resize(scratch.size());
    for (std::size_t k = 0; k < scratch.size(); ++k) {
      const std::uint32_t bits = static_cast<std::uint32_t>(scratch[k] >> 32);
      std::memcpy(&squared[k], &bits, sizeof bits);
      indices[k] = static_cast<int>(static_cast<std::uint32_t>(scratch[k]));
    }
  }
  static std::uint64_t neighbour_key(float squared, std::uint32_t index) {
    std::uint32_t bits;
    std::memcpy(&bits, &squared, sizeof bits);
    return static_cast<std::uint64_t>(bits) << 32 | index;
  }
  void within(const Eigen::Vector3f& q, double radius_m, std::vector<int>& indices, std::vector<float>& squared) const {
    Scratch scratch;
    within(q, radius_m, indices, squared, scratch);
  }

  // within() for every point the grid was made from, as visit(point,
  // neighbours), each point's list FLANN's (the same as within() gives),
  // on `threads` workers (each a run of columns). The points are taken
  // column by column, each column from the bottom up, so where each
  // neighbouring column's points within reach begin and end only moves up:
  // no binary search per query. Points that are not finite get no
  // neighbours.
  template <class Visit>
  void sweep_neighbourhoods(std::size_t n, double radius_m, int threads, Visit&& visit) const {
    std::vector<char> in_grid(n, 0);
    for (std::uint32_t i : index_) in_grid[i] = 1;
    const std::vector<int> none;
    for (std::size_t i = 0; i < n; ++i)
      if (!in_grid[i]) visit(i, none);
    if (index_.empty()) return;
    const int reach = reach_of(radius_m);
    const float limit = static_cast<float>(radius_m * radius_m);
    const std::size_t columns = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
    // Parts of about equal point counts, whole columns each.
    const std::size_t parts = static_cast<std::size_t>(std::max(1, threads));
    std::vector<std::size_t> first_column(parts + 1, columns);
    first_column[0] = 0;
    for (std::size_t part = 1, c = 0; part < parts; ++part) {
      const std::size_t target = index_.size() * part / parts;
      while (c < columns && start_[c] < target) ++c;
      first_column[part] = c;
    }
    parallel_tasks(parts, threads, [&](std::size_t part) {
      std::vector<int> near;
      std::vector<float> squared;
      Scratch scratch;
      struct Run {
        std::size_t begin, end, lo, hi;
      };
      std::vector<Run> around;
      for (std::size_t c = first_column[part]; c < first_column[part + 1]; ++c) {
        if (start_[c] == start_[c + 1]) continue;
        const int cx = static_cast<int>(c / static_cast<std::size_t>(ny_)), cy = static_cast<int>(c % static_cast<std::size_t>(ny_));
        around.clear();
        for (int x = std::max(0, cx - reach); x <= std::min(nx_ - 1, cx + reach); ++x)
          for (int y = std::max(0, cy - reach); y <= std::min(ny_ - 1, cy + reach); ++y) {
            const std::size_t other = column_of(x, y);
            around.push_back({start_[other], start_[other + 1], start_[other], start_[other]});
          }
        for (std::size_t k = start_[c]; k < start_[c + 1]; ++k) {
          const int cz = zc_[k];
          const Eigen::Vector3f q(x_[k], y_[k], z_[k]);
          scratch.clear();
          const auto keep = [&](std::size_t j, float d) {
            if (d < limit) scratch.push_back(neighbour_key(d, index_[j]));
            return false;
          };
          for (Run& run : around) {
            while (run.lo < run.end && zc_[run.lo] < cz - reach) ++run.lo;
            if (run.hi < run.lo) run.hi = run.lo;
            while (run.hi < run.end && zc_[run.hi] <= cz + reach) ++run.hi;
            scan_run(q, run.lo, run.hi, limit, keep);
          }
          std::sort(scratch.begin(), scratch.end());
          near.resize(scratch.size());
          for (std::size_t m = 0; m < scratch.size(); ++m) near[m] = static_cast<int>(static_cast<std::uint32_t>(scratch[m]));
          visit(static_cast<std::size_t>(index_[k]), near);
        }
      }
    });
  }

 private:
  // Calls look(k, squared distance) for every point in the cells that
  // `radius_m` reaches around `q` (k: its place in the grid's order) whose
  // squared distance is at most `bound` (a float no caller's test can pass
  // above), in the grid's order, until look returns true. Places before
  // `from` are skipped. A column's points within reach are side by side
  // in x_, y_, z_: their distances are computed four at a time (SSE2, in
  // every x86-64), summed as the scalar loop sums them.
  template <class Look>
  void scan(const Eigen::Vector3f& q, double radius_m, float bound, Look&& look, std::size_t from = 0) const {
    if (index_.empty() || !q.allFinite()) return;
    const int reach = reach_of(radius_m);
    const int cx = cell(q.x(), lo_.x(), nx_ + reach), cy = cell(q.y(), lo_.y(), ny_ + reach);
    const int cz = z_cell(q.z());
    for (int x = std::max(0, cx - reach); x <= std::min(nx_ - 1, cx + reach); ++x)
      for (int y = std::max(0, cy - reach); y <= std::min(ny_ - 1, cy + reach); ++y) {
        const std::size_t c = column_of(x, y);
        if (start_[c + 1] <= from) continue;
        const int* first = zc_.data() + start_[c];
        const int* last = zc_.data() + start_[c + 1];
        const int* it = std::max(std::lower_bound(first, last, cz - reach), zc_.data() + from);
        const int* end = it;
        while (end != last && *end <= cz + reach) ++end;
        if (scan_run(q, static_cast<std::size_t>(it - zc_.data()), static_cast<std::size_t>(end - zc_.data()), bound, look)) return;
      }
  }

  // look(k, d) for the places k in [begin, end) with d <= bound, in order;
  // true when look stopped the scan.
  template <class Look>
  bool scan_run(const Eigen::Vector3f& q, std::size_t begin, std::size_t end, float bound, Look& look) const {
    std::size_t k = begin;
#if defined(__SSE2__)
    const __m128 qx = _mm_set1_ps(q.x()), qy = _mm_set1_ps(q.y()), qz = _mm_set1_ps(q.z()), limit = _mm_set1_ps(bound);
    for (; k + 4 <= end; k += 4) {
      // FLANN's L2_Simple: float, summed x, y, z.
      const __m128 dx = _mm_sub_ps(qx, _mm_loadu_ps(x_.data() + k));
      const __m128 dy = _mm_sub_ps(qy, _mm_loadu_ps(y_.data() + k));
      const __m128 dz = _mm_sub_ps(qz, _mm_loadu_ps(z_.data() + k));
      const __m128 d = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
      int near = _mm_movemask_ps(_mm_cmple_ps(d, limit));
      if (!near) continue;
      alignas(16) float ds[4];
      _mm_store_ps(ds, d);
      for (; near; near &= near - 1) {
        const int lane = __builtin_ctz(static_cast<unsigned>(near));
        if (look(k + static_cast<std::size_t>(lane), ds[lane])) return true;
      }
    }
#endif
    for (; k < end; ++k) {
      // FLANN's L2_Simple: float, summed x, y, z from zero.
      float d = 0;
      const float dx = q.x() - x_[k], dy = q.y() - y_[k], dz = q.z() - z_[k];
      d += dx * dx;
      d += dy * dy;
      d += dz * dz;
      if (d <= bound && look(k, d)) return true;
    }
    return false;
  }

  // Cells within reach each way: one for the radius the grid was made for.
  int reach_of(double radius_m) const {
    return radius_m * 1.01 <= cell_ ? 1 : static_cast<int>(std::ceil(radius_m * 1.01 / cell_));
  }

  // Clamped far outside the table (the int must not overflow): a query
  // there finds no column in reach.
  int cell(float v, float lo, int count) const {
    const float c = std::floor((v - lo) / cell_);
    return static_cast<int>(std::clamp(c, -1.0f - static_cast<float>(count), 2.0f * static_cast<float>(count)));
  }
  int z_cell(float z) const {
    const float c = std::floor((z - lo_.z()) / cell_);
    return static_cast<int>(std::clamp(c, -1.0e9f, 1.0e9f));
  }
  std::size_t column_of(int x, int y) const { return static_cast<std::size_t>(x) * static_cast<std::size_t>(ny_) + static_cast<std::size_t>(y); }

  Eigen::Vector3f lo_ = Eigen::Vector3f::Zero();
  float cell_ = 1;
  int nx_ = 0, ny_ = 0;
  std::vector<std::uint32_t> start_, index_;
  std::vector<float> x_, y_, z_;
  std::vector<int> zc_;
};

// visit(i, neighbours) for every point i of `points` with its neighbours
// within `radius_m` (FLANN's list, in FLANN's order), on `threads`
// workers: each call writes only point i's own result.
template <class Visit>
void visit_neighbourhoods(const std::vector<Eigen::Vector3f>& points, double radius_m, int threads, Visit&& visit) {
  const RadiusGrid grid(points, radius_m);
  grid.sweep_neighbourhoods(points.size(), radius_m, threads, visit);
}

}  // namespace ladderflow
