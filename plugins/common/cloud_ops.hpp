// Small cloud operations shared by plugins (no PCL needed).
#pragma once

#include <vector>

#include "ladderflow/types.hpp"

namespace ladderflow {

// Keeps the points (and normals) at `indices`, in that order.
inline PointCloud select(const PointCloud& cloud, const std::vector<int>& indices) {
  PointCloud out;
  out.points.reserve(indices.size());
  for (int i : indices) out.points.push_back(cloud.points[i]);
  if (cloud.has_normals()) {
    out.normals.reserve(indices.size());
    for (int i : indices) out.normals.push_back(cloud.normals[i]);
  }
  return out;
}

}  // namespace ladderflow
