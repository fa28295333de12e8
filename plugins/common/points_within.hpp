// How many query points have a cloud point within their own radius (each
// at most `widest`): what verification counts, for model points (is the
// model confirmed here?) and for hole samples (is a hole filled?).
//
// `Search::grid`, the default, looks in a grid of cells `widest` wide and
// stops at the first point found (common/radius_grid.hpp); `Search::flann`
// asks FLANN's k-d tree for each query's nearest neighbour, PCL's way.
// The squared distances are FLANN's float sums either way and "nearest
// within r" is "some point within r", so both give the same counts (a test
// checks them against each other on the ladder graph's scans).
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "nearest_distances.hpp"
#include "pcl_conversions.hpp"
#include "radius_grid.hpp"

namespace ladderflow {

class PointsWithin {
 public:
  enum class Search { grid, flann };

  PointsWithin(const PointCloud& cloud, double widest_m, Search how) : empty_(cloud.size() == 0) {
    if (how == Search::grid)
      grid_ = std::make_unique<RadiusGrid>(cloud.points, widest_m);
    else
      flann_ = std::make_unique<NearestDistances<pcl::PointXYZ>>(pcl_bridge::to_pcl(cloud));
  }

  // The number of `queries` q with a cloud point within radius_of(q).
  template <class Radius>
  std::size_t count(const std::vector<Eigen::Vector3f>& queries, Radius&& radius_of) const {
    std::size_t n = 0;
    if (empty_) return 0;
    if (grid_) {
      for (const auto& q : queries) n += grid_->any_within(q, radius_of(q));
      return n;
    }
    const std::vector<float> squared = flann_->squared_at(queries);
    for (std::size_t k = 0; k < queries.size(); ++k) {
      const double r = radius_of(queries[k]);
      n += squared[k] <= r * r;
    }
    return n;
  }

 private:
  bool empty_;
  std::unique_ptr<RadiusGrid> grid_;
  std::unique_ptr<NearestDistances<pcl::PointXYZ>> flann_;
};

}  // namespace ladderflow
