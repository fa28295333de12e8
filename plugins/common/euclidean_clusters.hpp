// Euclidean clusters through PCL (k-d tree + EuclideanClusterExtraction),
// ordered deterministically: by size, then by smallest index.
#pragma once

#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <vector>

#include "pcl_conversions.hpp"

namespace ladderflow {

inline std::vector<std::vector<int>> euclidean_clusters(const PointCloud& cloud, double tolerance_m, int min_size = 1) {
  std::vector<std::vector<int>> clusters;
  if (cloud.size() == 0) return clusters;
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
  for (auto& c : found) {
    std::sort(c.indices.begin(), c.indices.end());
    clusters.emplace_back(c.indices.begin(), c.indices.end());
  }
  std::sort(clusters.begin(), clusters.end(), [](const auto& a, const auto& b) {
    return a.size() != b.size() ? a.size() > b.size() : a.front() < b.front();
  });
  return clusters;
}

}  // namespace ladderflow
