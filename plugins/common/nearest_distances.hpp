// Squared distance from each query point to its nearest neighbour in a
// cloud, all queries in one call. PCL's KdTreeFLANN answers one point per
// call, and FLANN opens an OpenMP parallel region per call, single-threaded
// or not: measured on the refinement, that cost several times the tree
// descent (perf: GOMP_parallel under NNIndex::knnSearch). FlannSearch's
// batch query opens one region for all of them. Same k-d tree, same exact
// neighbours.
#pragma once

#include <pcl/point_cloud.h>
#include <pcl/search/flann_search.h>
#include <pcl/search/impl/flann_search.hpp>

#include <limits>
#include <memory>
#include <vector>

namespace ladderflow {

template <class Point>
class NearestDistances {
 public:
  explicit NearestDistances(typename pcl::PointCloud<Point>::ConstPtr cloud) {
    if (cloud && !cloud->empty()) index_.setInputCloud(cloud);
    empty_ = !cloud || cloud->empty();
  }

  // For each query (the points of `queries` listed in `which`, or all of
  // them when it is empty): the index of its nearest neighbour in the cloud
  // and the squared distance to it; -1 and infinity when the cloud is empty.
  void nearest(const pcl::PointCloud<Point>& queries, const pcl::Indices& which, std::vector<int>& index,
               std::vector<float>& squared) const {
    const std::size_t n = which.empty() ? queries.size() : which.size();
    index.assign(n, -1);
    squared.assign(n, std::numeric_limits<float>::infinity());
    if (empty_ || n == 0) return;
    std::vector<pcl::Indices> found;
    std::vector<std::vector<float>> distances;
    index_.nearestKSearch(queries, which, 1, found, distances);
    for (std::size_t k = 0; k < n; ++k)
      if (!found[k].empty()) index[k] = found[k][0], squared[k] = distances[k][0];
  }

  std::vector<float> squared(const pcl::PointCloud<Point>& queries) const {
    std::vector<int> index;
    std::vector<float> out;
    nearest(queries, pcl::Indices(), index, out);
    return out;
  }

  template <class Vectors>
  std::vector<float> squared_at(const Vectors& points) const {
    pcl::PointCloud<Point> queries;
    queries.reserve(points.size());
    for (const auto& p : points) {
      Point q;
      q.x = static_cast<float>(p.x()), q.y = static_cast<float>(p.y()), q.z = static_cast<float>(p.z());
      queries.push_back(q);
    }
    return squared(queries);
  }

 private:
  mutable pcl::search::FlannSearch<Point> index_;
  bool empty_ = true;
};

}  // namespace ladderflow
