// Euclidean clusters through PCL (k-d tree + EuclideanClusterExtraction),
// ordered deterministically: by size, then by smallest index.
//
// A line scanner's points thin out with range: at 5 m a 0.6 deg step
// between scan lines is 5 cm, so a fixed tolerance that holds a ladder
// together at 2 m breaks it into rungs at 5 m. With `tolerance_per_m` > 0
// two points are linked when closer than max(tolerance_m, tolerance_per_m
// times the nearer one's range): the connected components of a symmetric
// relation, so the clusters do not depend on the order points are visited.
#pragma once

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <vector>

#include "pcl_conversions.hpp"

namespace ladderflow {

namespace detail {

inline std::vector<std::vector<int>> range_adaptive_clusters(const PointCloud& cloud, double tolerance_m,
                                                             double tolerance_per_m, int min_size) {
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(pcl_bridge::to_pcl(cloud));
  const auto link_distance = [&](double range) { return std::max(tolerance_m, tolerance_per_m * range); };
  std::vector<double> range(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) range[i] = cloud.points[i].cast<double>().norm();
  std::vector<char> visited(cloud.size(), 0);
  std::vector<std::vector<int>> clusters;
  pcl::Indices neighbours;
  std::vector<float> squared;
  for (std::size_t seed = 0; seed < cloud.size(); ++seed) {
    if (visited[seed]) continue;
    std::vector<int> cluster{static_cast<int>(seed)};
    visited[seed] = 1;
    for (std::size_t next = 0; next < cluster.size(); ++next) {
      const int i = cluster[next];
      const auto& p = cloud.points[static_cast<std::size_t>(i)];
      tree.radiusSearch(pcl::PointXYZ(p.x(), p.y(), p.z()), link_distance(range[i]), neighbours, squared);
      for (std::size_t k = 0; k < neighbours.size(); ++k) {
        const int j = neighbours[k];
        if (visited[j]) continue;
        const double limit = link_distance(std::min(range[i], range[j]));
        if (squared[k] > limit * limit) continue;
        visited[j] = 1;
        cluster.push_back(j);
      }
    }
    if (static_cast<int>(cluster.size()) >= min_size) {
      std::sort(cluster.begin(), cluster.end());
      clusters.push_back(std::move(cluster));
    }
  }
  return clusters;
}

inline std::vector<std::vector<int>> fixed_tolerance_clusters(const PointCloud& cloud, double tolerance_m, int min_size) {
  const auto pcl_cloud = pcl_bridge::to_pcl(cloud);
  auto tree = pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(pcl_cloud);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
  extraction.setClusterTolerance(tolerance_m);
  extraction.setMinClusterSize(min_size);
  extraction.setMaxClusterSize(std::numeric_limits<int>::max());
  extraction.setSearchMethod(tree);
  extraction.setInputCloud(pcl_cloud);
  std::vector<pcl::PointIndices> found;
  extraction.extract(found);
  std::vector<std::vector<int>> clusters;
  for (auto& c : found) {
    std::sort(c.indices.begin(), c.indices.end());
    clusters.emplace_back(c.indices.begin(), c.indices.end());
  }
  return clusters;
}

}  // namespace detail

inline std::vector<std::vector<int>> euclidean_clusters(const PointCloud& cloud, double tolerance_m, int min_size = 1,
                                                        double tolerance_per_m = 0) {
  if (cloud.size() == 0) return {};
  auto clusters = tolerance_per_m > 0 ? detail::range_adaptive_clusters(cloud, tolerance_m, tolerance_per_m, min_size)
                                      : detail::fixed_tolerance_clusters(cloud, tolerance_m, min_size);
  std::sort(clusters.begin(), clusters.end(), [](const auto& a, const auto& b) {
    return a.size() != b.size() ? a.size() > b.size() : a.front() < b.front();
  });
  return clusters;
}

}  // namespace ladderflow
