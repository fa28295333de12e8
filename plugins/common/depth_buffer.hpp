// The nearest range seen in each direction from the sensor, over cells of
// bearing and elevation: what a set of points hides behind it. Used to
// skip the parts of a check that the checked object itself hides (a
// ladder seen near edge on hides its own holes behind the near rail).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace ladderflow {

class DepthBuffer {
 public:
  // Cells `cell_rad` wide in bearing and elevation.
  DepthBuffer(const std::vector<Eigen::Vector3f>& points, double cell_rad) : cell_(cell_rad) {
    nearest_.reserve(points.size());
    for (const auto& p : points) {
      const auto [it, inserted] = nearest_.emplace(key(cell_of(p)), p.norm());
      if (!inserted) it->second = std::min(it->second, p.norm());
    }
  }

  // The nearest range of the buffer in p's cell and the eight around it
  // (infinity where it has none).
  float nearest(const Eigen::Vector3f& p) const {
    const auto [a, e] = cell_of(p);
    float best = std::numeric_limits<float>::infinity();
    for (std::int64_t da = -1; da <= 1; ++da)
      for (std::int64_t de = -1; de <= 1; ++de) {
        const auto it = nearest_.find(key({a + da, e + de}));
        if (it != nearest_.end()) best = std::min(best, it->second);
      }
    return best;
  }

  // Whether a point of the buffer lies in front of `p` by more than
  // `margin_m`, in p's cell or the eight around it.
  bool hidden(const Eigen::Vector3f& p, float margin_m) const {
    const auto [a, e] = cell_of(p);
    const float range = p.norm();
    for (std::int64_t da = -1; da <= 1; ++da)
      for (std::int64_t de = -1; de <= 1; ++de) {
        const auto it = nearest_.find(key({a + da, e + de}));
        if (it != nearest_.end() && it->second < range - margin_m) return true;
      }
    return false;
  }

 private:
  using Cell = std::pair<std::int64_t, std::int64_t>;
  Cell cell_of(const Eigen::Vector3f& p) const {
    return {static_cast<std::int64_t>(std::floor(std::atan2(p.y(), p.x()) / cell_)),
            static_cast<std::int64_t>(std::floor(std::atan2(p.z(), std::hypot(p.x(), p.y())) / cell_))};
  }
  static std::int64_t key(const Cell& c) { return c.first * 2000003 + c.second; }

  double cell_;
  std::unordered_map<std::int64_t, float> nearest_;
};

}  // namespace ladderflow
