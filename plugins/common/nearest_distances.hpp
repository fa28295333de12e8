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

  // Infinity for every query when the cloud is empty.
  std::vector<float> squared(const pcl::PointCloud<Point>& queries) const {
    std::vector<float> out(queries.size(), std::numeric_limits<float>::infinity());
    if (empty_ || queries.empty()) return out;
    std::vector<pcl::Indices> nearest;
    std::vector<std::vector<float>> distances;
    index_.nearestKSearch(queries, pcl::Indices(), 1, nearest, distances);
    for (std::size_t k = 0; k < distances.size(); ++k)
      if (!distances[k].empty()) out[k] = distances[k][0];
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
