// One centroid per occupied voxel, as PCL's VoxelGrid<PointXYZ> computes
// it, without its costs: the conversion to a PCL cloud and back, a vector
// of (voxel, point) pairs grown one push at a time and a comparison sort.
// Here the voxel keys are computed on the run's workers into a vector made
// at its full size, sorted by the same boost spreadsort PCL calls, and the
// centroids summed on the workers. The voxels are PCL's (the same float
// arithmetic for the key, the same numbering from the cloud's lowest
// corner), in PCL's order, and so are the centroids, bit for bit: the
// sort meets the same entries in the same order, so it leaves the points
// of a voxel in PCL's order, and they are summed in float as PCL sums them
// (tests/unit/test_speed_plugins.cpp compares the two).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <boost/sort/spreadsort/integer_sort.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include "parallel.hpp"

namespace ladderflow {

// A point and its voxel; ordered by the voxel alone, as PCL's
// cloud_point_index_idx, so that the sort below treats ties as PCL's does.
struct VoxelEntry {
  std::uint32_t voxel = 0, point = 0;
  bool operator<(const VoxelEntry& other) const { return voxel < other.voxel; }
};

// The order the points of a voxel are summed in: PCL's (what its sort
// leaves), or the scan's (a stable radix sort, several times cheaper; a
// centroid of three points or more may then differ from PCL's in its last
// bits).
enum class VoxelOrder { pcl, scan };

// Sorts by voxel, keeping the order of equal voxels: least significant
// 13 bits first, as many passes as the largest voxel number needs.
inline void stable_sort_by_voxel(std::vector<VoxelEntry>& entries) {
  std::uint32_t largest = 0;
  for (const auto& e : entries) largest = std::max(largest, e.voxel);
  constexpr int kBits = 13;
  constexpr std::size_t kBuckets = std::size_t{1} << kBits;
  std::vector<VoxelEntry> other(entries.size());
  std::vector<std::size_t> start(kBuckets + 1);
  for (int shift = 0; shift < 32 && (largest >> shift) != 0; shift += kBits) {
    std::fill(start.begin(), start.end(), 0);
    for (const auto& e : entries) ++start[((e.voxel >> shift) & (kBuckets - 1)) + 1];
    for (std::size_t b = 1; b <= kBuckets; ++b) start[b] += start[b - 1];
    for (const auto& e : entries) other[start[(e.voxel >> shift) & (kBuckets - 1)]++] = e;
    entries.swap(other);
  }
}

inline std::vector<Eigen::Vector3f> voxel_centroids(const std::vector<Eigen::Vector3f>& points, float leaf, int threads = 1,
                                                    VoxelOrder order = VoxelOrder::pcl) {
  std::vector<Eigen::Vector3f> out;
  std::vector<std::uint32_t> finite;
  finite.reserve(points.size());
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;
    finite.push_back(static_cast<std::uint32_t>(i));
    lo = lo.cwiseMin(points[i]);
    hi = hi.cwiseMax(points[i]);
  }
  if (finite.empty()) return out;
  // PCL: inverse leaf in float, voxel bounds floor(min * inverse), each
  // point's voxel floor(p * inverse) - min_b along each axis.
  const float inverse = 1.0f / leaf;
  Eigen::Array3i min_b, max_b;
  for (int a = 0; a < 3; ++a) {
    min_b[a] = static_cast<int>(std::floor(lo[a] * inverse));
    max_b[a] = static_cast<int>(std::floor(hi[a] * inverse));
  }
  const Eigen::Array3i div_b = max_b - min_b + 1;
  if (static_cast<double>(div_b[0]) * div_b[1] * div_b[2] > static_cast<double>(std::numeric_limits<std::int32_t>::max()))
    throw std::runtime_error("leaf_m " + std::to_string(leaf) + " is too small for this cloud (more than 2^31 voxels)");
  const std::uint32_t mul_y = static_cast<std::uint32_t>(div_b[0]);
  const std::uint32_t mul_z = static_cast<std::uint32_t>(div_b[0]) * static_cast<std::uint32_t>(div_b[1]);
  const std::size_t n = finite.size();
  std::vector<VoxelEntry> entries(n);
  parallel_ranges(n, threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t k = begin; k < end; ++k) {
      const Eigen::Vector3f& p = points[finite[k]];
      const int i = static_cast<int>(std::floor(p.x() * inverse) - static_cast<float>(min_b[0]));
      const int j = static_cast<int>(std::floor(p.y() * inverse) - static_cast<float>(min_b[1]));
      const int l = static_cast<int>(std::floor(p.z() * inverse) - static_cast<float>(min_b[2]));
      entries[k] = {static_cast<std::uint32_t>(i) + static_cast<std::uint32_t>(j) * mul_y + static_cast<std::uint32_t>(l) * mul_z, finite[k]};
    }
  });
  // PCL's sort, on the same entries in the same order: the points of a
  // voxel come out in PCL's order, and their float sum is PCL's.
  if (order == VoxelOrder::pcl)
    boost::sort::spreadsort::integer_sort(entries.begin(), entries.end(),
                                          [](const VoxelEntry& e, unsigned offset) { return e.voxel >> offset; });
  else
    stable_sort_by_voxel(entries);
  std::vector<std::size_t> runs;
  for (std::size_t r = 0; r < n; ++r)
    if (r == 0 || entries[r].voxel != entries[r - 1].voxel) runs.push_back(r);
  runs.push_back(n);
  out.resize(runs.size() - 1);
  parallel_ranges(out.size(), threads, [&](std::size_t begin, std::size_t end) {
    for (std::size_t v = begin; v < end; ++v) {
      Eigen::Vector3f sum = Eigen::Vector3f::Zero();
      for (std::size_t r = runs[v]; r < runs[v + 1]; ++r) sum += points[entries[r].point];
      out[v] = sum / static_cast<float>(runs[v + 1] - runs[v]);
    }
  });
  return out;
}

}  // namespace ladderflow
