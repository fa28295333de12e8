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
//
// `Clustering::grid`, the default, finds the same neighbour lists from a
// grid of cells one batch radius wide (common/radius_grid.hpp: FLANN's
// lists point for point, without the tree), on the run's workers: each
// query's list is its own, and the lists are merged into disjoint sets a
// block of queries at a time, so memory holds one block's lists (not every
// point's: at 50 million random points that was 4 GiB) and the clusters
// are the same for any thread count.
#pragma once

#include <pcl/search/flann_search.h>
#include <pcl/search/impl/flann_search.hpp>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <memory>
#include <numeric>
#include <vector>

#include "parallel.hpp"
#include "pcl_conversions.hpp"
#include "radius_grid.hpp"

namespace ladderflow {

namespace detail {

// Points joined as their links are found (union by the smaller index,
// path halving): the components are the same whatever order the links
// come in, and no point's whole neighbour list is ever held.
class DisjointSets {
 public:
  explicit DisjointSets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), 0); }
  int find(int i) {
    while (parent_[i] != i) i = parent_[i] = parent_[parent_[i]];
    return i;
  }
  void unite(int a, int b) {
    a = find(a), b = find(b);
    if (a != b) parent_[std::max(a, b)] = std::min(a, b);
  }
  std::size_t size() const { return parent_.size(); }

 private:
  std::vector<int> parent_;
};

// The components of at least min_size points, each in index order, in the
// order of their smallest index.
inline std::vector<std::vector<int>> components(DisjointSets& sets, int min_size) {
  const int n = static_cast<int>(sets.size());
  std::vector<int> cluster_of(n, -1);
  std::vector<std::vector<int>> clusters;
  for (int i = 0; i < n; ++i) {
    int& c = cluster_of[sets.find(i)];
    if (c < 0) c = static_cast<int>(clusters.size()), clusters.emplace_back();
    clusters[c].push_back(i);
  }
  clusters.erase(std::remove_if(clusters.begin(), clusters.end(),
                                [&](const std::vector<int>& c) { return static_cast<int>(c.size()) < min_size; }),
                 clusters.end());
  return clusters;
}

// Queries per block: the neighbour lists of one block are held at a time.
constexpr std::size_t kQueryBlock = 16384;

// Connected components of "closer than link_distance(min of the two
// ranges)", from neighbour lists found a batch at a time: queries are
// grouped by the radius they need (within 25%), so near, dense points do
// not pay for the far ones' wider search. search(queries, radius,
// every_point, keep) calls keep(q, j, squared) for the neighbours j of
// queries[q] (from several threads at once, each q from one); the lists of
// a block of queries are merged into the components before the next block
// is asked. `every_point`: this batch holds every point (one radius for
// all), so a pair may be reported from one of its two points only.
template <class Search>
DisjointSets linked_components(const PointCloud& cloud, double tolerance_m, double tolerance_per_m, Search&& search) {
  const auto link_distance = [&](double range) { return std::max(tolerance_m, tolerance_per_m * range); };
  const std::size_t n = cloud.size();
  std::vector<double> range(n);
  for (std::size_t i = 0; i < n; ++i) range[i] = cloud.points[i].cast<double>().norm();
  std::vector<int> by_radius(n);
  std::iota(by_radius.begin(), by_radius.end(), 0);
  if (tolerance_per_m > 0)  // a fixed tolerance is one batch, in any order
    std::sort(by_radius.begin(), by_radius.end(), [&](int a, int b) { return range[a] < range[b] || (range[a] == range[b] && a < b); });
  DisjointSets sets(n);
  std::vector<std::vector<int>> found;
  for (std::size_t first = 0; first < n;) {
    const double radius = link_distance(range[by_radius[first]]) * 1.25;
    std::size_t last = first;
    while (last < n && link_distance(range[by_radius[last]]) <= radius) ++last;
    const double batch_radius = link_distance(range[by_radius[last - 1]]);
    for (std::size_t block = first; block < last; block += kQueryBlock) {
      const std::vector<int> queries(by_radius.begin() + static_cast<long>(block),
                                     by_radius.begin() + static_cast<long>(std::min(last, block + kQueryBlock)));
      found.assign(queries.size(), {});
      const auto keep = [&](std::size_t q, int j, float squared) {
        const int i = queries[q];
        const double limit = link_distance(std::min(range[i], range[j]));
        if (j != i && squared <= limit * limit) found[q].push_back(j);
      };
      search(queries, batch_radius, first == 0 && last == n, keep);
      for (std::size_t q = 0; q < queries.size(); ++q)
        for (int j : found[q]) sets.unite(queries[q], j);
    }
    first = last;
  }
  return sets;
}

// The neighbour lists from FLANN's k-d tree.
inline std::vector<std::vector<int>> batch_clusters(const PointCloud& cloud, double tolerance_m, double tolerance_per_m,
                                                    int min_size) {
  const auto pcl_cloud = pcl_bridge::to_pcl(cloud);
  pcl::search::FlannSearch<pcl::PointXYZ> index(false);
  index.setInputCloud(pcl_cloud);
  DisjointSets sets = linked_components(cloud, tolerance_m, tolerance_per_m, [&](const std::vector<int>& queries, double radius, bool,
                                                                                  auto& keep) {
    std::vector<pcl::Indices> found;
    std::vector<std::vector<float>> squared;
    // The queries as a cloud of their own: PCL 1.13's FlannSearch sizes its
    // query matrix by the whole cloud when given indices, and FLANN reads
    // past it (AddressSanitizer).
    pcl::PointCloud<pcl::PointXYZ> query_points;
    query_points.reserve(queries.size());
    for (int q : queries) query_points.push_back((*pcl_cloud)[q]);
    index.radiusSearch(query_points, pcl::Indices(), radius, found, squared);
    for (std::size_t q = 0; q < queries.size(); ++q)
      for (std::size_t k = 0; k < found[q].size(); ++k) keep(q, found[q][k], squared[q][k]);
  });
  return components(sets, min_size);
}

// The same lists from a grid one batch radius wide, the queries of a block
// on the run's workers (each writes only its own queries' lists). When one
// radius serves every point (a fixed tolerance, or every range within 25%
// of it), each query looks only at the points after it in the grid's
// order: every pair is still met once, the components are the same, and
// the search is half as long.
inline std::vector<std::vector<int>> grid_clusters(const PointCloud& cloud, double tolerance_m, double tolerance_per_m, int min_size,
                                                   int threads) {
  std::unique_ptr<RadiusGrid> grid;
  double grid_radius = -1;
  std::vector<std::uint32_t> places;
  DisjointSets sets = linked_components(cloud, tolerance_m, tolerance_per_m, [&](const std::vector<int>& queries, double radius,
                                                                                  bool every_point, auto& keep) {
    if (radius != grid_radius) grid = std::make_unique<RadiusGrid>(cloud.points, radius), grid_radius = radius, places.clear();
    if (every_point && places.empty()) places = grid->places(cloud.size());
    parallel_ranges(queries.size(), threads, [&](std::size_t begin, std::size_t end) {
      for (std::size_t q = begin; q < end; ++q) {
        const auto visit = [&](int j, float squared) { keep(q, j, squared); };
        if (every_point)
          grid->visit_later_within(places[static_cast<std::size_t>(queries[q])], radius, visit);
        else
          grid->visit_within(cloud.points[queries[q]], radius, visit);
      }
    }, 512);
  });
  return components(sets, min_size);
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

enum class Clustering { grid, batch, pcl };

// `batch` asks FLANN's k-d tree for the same lists as `grid`; `pcl` is
// PCL's EuclideanClusterExtraction (fixed tolerance only). Both are kept to
// check the grid against (tests/plugin_internals, tests/unit/test_radius_grid.cpp).
inline std::vector<std::vector<int>> euclidean_clusters(const PointCloud& cloud, double tolerance_m, int min_size = 1,
                                                        double tolerance_per_m = 0, Clustering how = Clustering::grid,
                                                        int threads = 1) {
  if (cloud.size() == 0) return {};
  auto clusters = how == Clustering::pcl     ? detail::pcl_clusters(cloud, tolerance_m, min_size)
                  : how == Clustering::batch ? detail::batch_clusters(cloud, tolerance_m, tolerance_per_m, min_size)
                                             : detail::grid_clusters(cloud, tolerance_m, tolerance_per_m, min_size, threads);
  std::sort(clusters.begin(), clusters.end(), [](const auto& a, const auto& b) {
    return a.size() != b.size() ? a.size() > b.size() : a.front() < b.front();
  });
  return clusters;
}

}  // namespace ladderflow
