// What the cluster filters share: cluster the cloud, drop the clusters a
// predicate rejects, keep the rest in their original order.
#pragma once

#include <algorithm>
#include <cstdint>

#include "cloud_ops.hpp"
#include "cluster_tolerance.hpp"
#include "euclidean_clusters.hpp"
#include "point_shape.hpp"

namespace ladderflow {

struct ClusterFilterResult {
  PointCloud kept;
  std::int64_t removed = 0;
  std::vector<int> removed_points;  // indices in the input, ascending
};

// `remove(cluster, shape)` says whether a cluster goes. `threads`: the
// workers the neighbour search may use (the clusters are the same).
template <class Remove>
ClusterFilterResult filter_clusters(const PointCloud& cloud, const ClusterTolerance& tolerance, Remove remove, int threads = 1) {
  ClusterFilterResult result;
  std::vector<int> kept;
  for (const auto& cluster : euclidean_clusters(cloud, tolerance.m, 1, tolerance.per_m, Clustering::grid, threads)) {
    const PointShape shape = point_shape(cloud.points, cluster);
    if (remove(cluster, shape)) {
      ++result.removed;
      result.removed_points.insert(result.removed_points.end(), cluster.begin(), cluster.end());
      continue;
    }
    kept.insert(kept.end(), cluster.begin(), cluster.end());
  }
  std::sort(kept.begin(), kept.end());
  std::sort(result.removed_points.begin(), result.removed_points.end());
  result.kept = select(cloud, kept);
  return result;
}

}  // namespace ladderflow
