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
};

// `remove(cluster, shape)` says whether a cluster goes.
template <class Remove>
ClusterFilterResult filter_clusters(const PointCloud& cloud, const ClusterTolerance& tolerance, Remove remove) {
  ClusterFilterResult result;
  std::vector<int> kept;
  for (const auto& cluster : euclidean_clusters(cloud, tolerance.m, 1, tolerance.per_m)) {
    const PointShape shape = point_shape(cloud.points, cluster);
    if (remove(cluster, shape)) {
      ++result.removed;
      continue;
    }
    kept.insert(kept.end(), cluster.begin(), cluster.end());
  }
  std::sort(kept.begin(), kept.end());
  result.kept = select(cloud, kept);
  return result;
}

}  // namespace ladderflow
