// Euclidean clusters, ordered deterministically: by size, then by
// smallest index. The neighbour lists come from FLANN a batch of queries
// at a time: PCL's EuclideanClusterExtraction asks one point per call, and
// each call costs an OpenMP region (see nearest_distances.hpp), several
// times the search itself. Same k-d tree, same clusters (a test checks
// them against PCL's).
//
// A line scanner's points thin out with range: at 5 m a 0.6 deg step
// between scan lines is 5 cm, so a fixed tolerance that holds a ladder
// together at 2 m breaks it into rungs at 5 m. With `tolerance_per_m` > 0
// two points are linked when closer than max(tolerance_m, tolerance_per_m
// times the nearer one's range): the connected components of a symmetric
// relation, so the clusters do not depend on the order points are visited.
#pragma once

#include <pcl/search/flann_search.h>
#include <pcl/search/impl/flann_search.hpp>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <numeric>
#include <vector>

#include "pcl_conversions.hpp"

namespace ladderflow {

namespace detail {

// Connected components of "closer than link_distance(min of the two
// ranges)", from neighbour lists found a batch at a time: queries are
// grouped by the radius they need (within 25%), so near, dense points do
// not pay for the far ones' wider search.
inline std::vector<std::vector<int>> batch_clusters(const PointCloud& cloud, double tolerance_m, double tolerance_per_m,
                                                    int min_size) {
  const auto pcl_cloud = pcl_bridge::to_pcl(cloud);
  pcl::search::FlannSearch<pcl::PointXYZ> index(false);
  index.setInputCloud(pcl_cloud);
  const auto link_distance = [&](double range) { return std::max(tolerance_m, tolerance_per_m * range); };
  const std::size_t n = cloud.size();
  std::vector<double> range(n);
  for (std::size_t i = 0; i < n; ++i) range[i] = cloud.points[i].cast<double>().norm();
  std::vector<int> by_radius(n);
  std::iota(by_radius.begin(), by_radius.end(), 0);
  if (tolerance_per_m > 0)  // a fixed tolerance is one batch, in any order
    std::sort(by_radius.begin(), by_radius.end(), [&](int a, int b) { return range[a] < range[b] || (range[a] == range[b] && a < b); });
  std::vector<std::vector<int>> neighbours(n);
  for (std::size_t first = 0; first < n;) {
    const double radius = link_distance(range[by_radius[first]]) * 1.25;
    std::size_t last = first;
    while (last < n && link_distance(range[by_radius[last]]) <= radius) ++last;
    const pcl::Indices queries(by_radius.begin() + static_cast<long>(first), by_radius.begin() + static_cast<long>(last));
    std::vector<pcl::Indices> found;
    std::vector<std::vector<float>> squared;
    // The queries as a cloud of their own: PCL 1.13's FlannSearch sizes its
    // query matrix by the whole cloud when given indices, and FLANN reads
    // past it (AddressSanitizer).
    pcl::PointCloud<pcl::PointXYZ> query_points;
    query_points.reserve(queries.size());
    for (int q : queries) query_points.push_back((*pcl_cloud)[q]);
    index.radiusSearch(query_points, pcl::Indices(), link_distance(range[by_radius[last - 1]]), found, squared);
    for (std::size_t q = 0; q < queries.size(); ++q) {
      const int i = queries[q];
      for (std::size_t k = 0; k < found[q].size(); ++k) {
        const int j = found[q][k];
        const double limit = link_distance(std::min(range[i], range[j]));
        if (j != i && squared[q][k] <= limit * limit) neighbours[i].push_back(j);
      }
    }
    first = last;
  }
  std::vector<char> visited(n, 0);
  std::vector<std::vector<int>> clusters;
  for (std::size_t seed = 0; seed < n; ++seed) {
    if (visited[seed]) continue;
    std::vector<int> cluster{static_cast<int>(seed)};
    visited[seed] = 1;
    for (std::size_t next = 0; next < cluster.size(); ++next)
      for (int j : neighbours[cluster[next]])
        if (!visited[j]) visited[j] = 1, cluster.push_back(j);
    if (static_cast<int>(cluster.size()) >= min_size) {
      std::sort(cluster.begin(), cluster.end());
      clusters.push_back(std::move(cluster));
    }
  }
  return clusters;
}

inline std::vector<std::vector<int>> pcl_clusters(const PointCloud& cloud, double tolerance_m, int min_size) {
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

enum class Clustering { batch, pcl };

// `pcl` is PCL's EuclideanClusterExtraction (fixed tolerance only), kept to
// check the batch version against (tests/plugin_internals).
inline std::vector<std::vector<int>> euclidean_clusters(const PointCloud& cloud, double tolerance_m, int min_size = 1,
                                                        double tolerance_per_m = 0, Clustering how = Clustering::batch) {
  if (cloud.size() == 0) return {};
  auto clusters = how == Clustering::pcl ? detail::pcl_clusters(cloud, tolerance_m, min_size)
                                         : detail::batch_clusters(cloud, tolerance_m, tolerance_per_m, min_size);
  std::sort(clusters.begin(), clusters.end(), [](const auto& a, const auto& b) {
    return a.size() != b.size() ? a.size() > b.size() : a.front() < b.front();
  });
  return clusters;
}

}  // namespace ladderflow
