// The faster building blocks of issue #10 against the PCL routines they
// replace, which stay selectable: the radius grid against FlannSearch, the
// grid clustering against FLANN's and PCL's, the voxel centroids against
// VoxelGrid, bit for bit; and each gives the same answer on any number of
// workers. This target sees PCL, as a plugin does.
#include <gtest/gtest.h>

#include <pcl/filters/voxel_grid.h>

#include <limits>
#include <random>
#include <set>

#include "../../plugins/common/euclidean_clusters.hpp"
#include "../../plugins/common/pcl_conversions.hpp"
#include "../../plugins/common/radius_grid.hpp"
#include "../../plugins/common/sensor_view.hpp"
#include "../../plugins/common/voxel_downsample.hpp"

using namespace ladderflow;

namespace {

// Blobs, a dense wall and a floor, in the range of a scan: dense and
// sparse parts, duplicates, points on cell borders.
PointCloud mixed_scene(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> where(-4.f, 4.f), unit(0.f, 1.f);
  std::normal_distribution<float> spread(0.f, 0.06f);
  PointCloud cloud;
  for (int b = 0; b < 30; ++b) {
    const Eigen::Vector3f centre(where(rng) + 5.f, where(rng), 0.5f * where(rng));
    for (int i = 0; i < 200; ++i) cloud.points.push_back(centre + Eigen::Vector3f(spread(rng), spread(rng), spread(rng)));
  }
  for (int i = 0; i < 6000; ++i) cloud.points.emplace_back(7.f, 6.f * unit(rng) - 3.f, 3.f * unit(rng) - 1.f);
  for (int i = 0; i < 6000; ++i) cloud.points.emplace_back(8.f * unit(rng), 8.f * unit(rng) - 4.f, -1.2f);
  for (int i = 0; i < 50; ++i) cloud.points.push_back(cloud.points[static_cast<std::size_t>(i) * 37]);  // duplicates
  for (int i = -20; i <= 20; ++i) cloud.points.emplace_back(0.08f * i, 0.08f * i, 0.f);               // on cell borders
  return cloud;
}

}  // namespace

TEST(RadiusGrid, ListsAreThoseOfFlannSearchInTheSameOrder) {
  const PointCloud cloud = mixed_scene(3);
  const auto pcl_cloud = pcl_bridge::to_pcl(cloud);
  pcl::search::FlannSearch<pcl::PointXYZ> index;  // sorted, as remove_veil_points asks it
  index.setInputCloud(pcl_cloud);
  for (double radius : {0.03, 0.08, 0.2}) {
    const RadiusGrid grid(cloud.points, radius);
    std::vector<pcl::Indices> flann;
    std::vector<std::vector<float>> flann_squared;
    index.radiusSearch(*pcl_cloud, pcl::Indices(), radius, flann, flann_squared);
    std::vector<int> near;
    std::vector<float> squared;
    std::size_t total = 0;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      grid.within(cloud.points[i], radius, near, squared);
      ASSERT_EQ(near, std::vector<int>(flann[i].begin(), flann[i].end())) << "radius " << radius << " point " << i;
      ASSERT_EQ(squared, flann_squared[i]) << "radius " << radius << " point " << i;
      total += near.size();
    }
    EXPECT_GT(total, 2 * cloud.size()) << "radius " << radius;  // more than the points themselves
  }
  // A query outside the cloud, and a grid asked for a wider radius than it was made for.
  const RadiusGrid grid(cloud.points, 0.05);
  std::vector<int> near;
  std::vector<float> squared;
  grid.within(Eigen::Vector3f(100, 100, 100), 0.05, near, squared);
  EXPECT_TRUE(near.empty());
  grid.within(cloud.points[0], 0.3, near, squared);
  std::vector<pcl::Indices> wide;
  std::vector<std::vector<float>> wide_squared;
  pcl::PointCloud<pcl::PointXYZ> query;
  query.push_back((*pcl_cloud)[0]);
  index.radiusSearch(query, pcl::Indices(), 0.3, wide, wide_squared);
  EXPECT_EQ(near, std::vector<int>(wide[0].begin(), wide[0].end()));
}

TEST(EuclideanClusters, GridClustersAreFlannsAndPclsOnAnyNumberOfWorkers) {
  const PointCloud cloud = mixed_scene(5);
  for (double tolerance : {0.03, 0.05, 0.12}) {
    const auto grid = euclidean_clusters(cloud, tolerance, 3);
    EXPECT_EQ(grid, euclidean_clusters(cloud, tolerance, 3, 0, Clustering::pcl)) << "tolerance " << tolerance;
    EXPECT_EQ(grid, euclidean_clusters(cloud, tolerance, 3, 0, Clustering::grid, 3)) << "tolerance " << tolerance;
    // With range: the batches of growing radius.
    const auto ranged = euclidean_clusters(cloud, tolerance, 3, 0.02);
    EXPECT_EQ(ranged, euclidean_clusters(cloud, tolerance, 3, 0.02, Clustering::batch)) << "tolerance " << tolerance;
    EXPECT_EQ(ranged, euclidean_clusters(cloud, tolerance, 3, 0.02, Clustering::grid, 2)) << "tolerance " << tolerance;
    EXPECT_GT(ranged.size(), 3u);
  }
}

TEST(VoxelCentroids, AreThoseOfPclVoxelGridBitForBit) {
  const PointCloud cloud = mixed_scene(7);
  for (float leaf : {0.01f, 0.03f, 0.1f}) {
    pcl::VoxelGrid<pcl::PointXYZ> filter;
    filter.setInputCloud(pcl_bridge::to_pcl(cloud));
    filter.setLeafSize(leaf, leaf, leaf);
    pcl::PointCloud<pcl::PointXYZ> expected;
    filter.filter(expected);
    for (int threads : {1, 2, 3}) {
      const auto own = voxel_centroids(cloud.points, leaf, threads);
      ASSERT_EQ(own.size(), expected.size()) << "leaf " << leaf;
      for (std::size_t i = 0; i < own.size(); ++i)
        ASSERT_EQ(own[i], expected[i].getVector3fMap()) << "leaf " << leaf << " voxel " << i << " threads " << threads;
    }
  }
  EXPECT_TRUE(voxel_centroids({}, 0.1f).empty());
}

TEST(SensorView, IsTheSameOnAnyNumberOfWorkers) {
  const PointCloud cloud = mixed_scene(11);
  const SensorView one(cloud.points, Eigen::Vector3f::Zero(), M_PI);
  const SensorView two(cloud.points, Eigen::Vector3f::Zero(), M_PI, 0.25 * M_PI / 180, 4 * M_PI / 180, 2);
  const SensorView cone(cloud.points, Eigen::Vector3f(6, 0, 0), 0.3, 0.25 * M_PI / 180, 4 * M_PI / 180, 3);
  const SensorView cone_one(cloud.points, Eigen::Vector3f(6, 0, 0), 0.3);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<float> where(-8.f, 8.f);
  int hidden = 0;
  for (int k = 0; k < 2000; ++k) {
    const Eigen::Vector3f p(where(rng), where(rng), 0.3f * where(rng));
    EXPECT_EQ(one.sight(p, 0.03, 0.25), two.sight(p, 0.03, 0.25));
    EXPECT_EQ(cone.sight(p, 0.03, 0.25), cone_one.sight(p, 0.03, 0.25));
    hidden += one.sight(p, 0.03, 0.25) == SensorView::Sight::Hidden;
  }
  EXPECT_GT(hidden, 50);
}

TEST(AngleCell, ThePolynomialDecidesOnlyCellsAtanfWouldGiveToo) {
  const double cell = 0.25 * M_PI / 180;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> any(-50.f, 50.f);
  std::uniform_int_distribution<int> which_cell(-720, 720);
  double worst = 0;
  int differ = 0;
  const auto check = [&](float y, float x) {
    const float exact = std::atan2(y, x);
    worst = std::max(worst, static_cast<double>(std::abs(approx_atan2(y, x) - exact)));
    const int reference = static_cast<int>(std::floor((static_cast<double>(exact) + M_PI) / cell));
    differ += angle_cell(approx_atan2(y, x), M_PI, cell, [&] { return std::atan2(y, x); }) != reference;
    // From zero, as the model's depth buffer bins: negative cells too.
    const int from_zero = static_cast<int>(std::floor(static_cast<double>(exact) / cell));
    differ += angle_cell(approx_atan2(y, x), 0.0, cell, [&] { return std::atan2(y, x); }) != from_zero;
  };
  for (int k = 0; k < 2000000; ++k) check(any(rng), any(rng));
  // Right at the cells' edges, a float step either side.
  for (int k = 0; k < 200000; ++k) {
    const double edge = which_cell(rng) * cell - M_PI;
    const float r = 1.f + std::abs(any(rng));
    const float x = r * static_cast<float>(std::cos(edge)), y = r * static_cast<float>(std::sin(edge));
    check(y, x), check(std::nextafter(y, 1e9f), x), check(y, std::nextafter(x, -1e9f));
  }
  for (const auto& [y, x] : std::vector<std::pair<float, float>>{{0, 0}, {0, -1}, {-0.f, -1}, {1, 0}, {-1, 0}, {0, 1}})
    check(y, x);
  EXPECT_EQ(differ, 0);
  EXPECT_LT(worst, kAngleCellMargin / 4) << "the polynomial's error must stay well inside the margin";
}

// Asked for every point, visit_later_within meets each pair within the
// radius once, from the first of the two in the grid's order: the pairs of
// visit_within's lists, none twice, none lost.
TEST(RadiusGrid, LaterVisitsMeetEveryPairOnce) {
  PointCloud cloud;
  std::mt19937 rng(17);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int i = 0; i < 3000; ++i) cloud.points.emplace_back(u(rng), u(rng), 0.3f * u(rng));
  cloud.points.emplace_back(std::nanf(""), 0.f, 0.f);
  const RadiusGrid grid(cloud.points, 0.08);
  const std::vector<std::uint32_t> places = grid.places(cloud.size());
  EXPECT_EQ(places.back(), std::numeric_limits<std::uint32_t>::max());
  std::set<std::pair<int, int>> all, later;
  std::size_t visits = 0;
  for (int i = 0; i < static_cast<int>(cloud.size()); ++i) {
    grid.visit_within(cloud.points[static_cast<std::size_t>(i)], 0.08, [&](int j, float) {
      if (j != i) all.insert({std::min(i, j), std::max(i, j)});
    });
    grid.visit_later_within(places[static_cast<std::size_t>(i)], 0.08, [&](int j, float) {
      ++visits;
      EXPECT_NE(j, i);
      later.insert({std::min(i, j), std::max(i, j)});
    });
  }
  ASSERT_GT(all.size(), 3000u);
  EXPECT_EQ(later, all);
  EXPECT_EQ(visits, all.size());
}

// visit_neighbourhoods sweeps the grid column by column: every point's list
// is still within()'s (FLANN's, in its order), for any thread count, and a
// point that is not finite gets none.
TEST(RadiusGrid, SweptNeighbourhoodsAreWithinsLists) {
  PointCloud cloud;
  std::mt19937 rng(29);
  std::uniform_real_distribution<float> u(-1, 1);
  for (int i = 0; i < 4000; ++i) cloud.points.emplace_back(u(rng), 0.5f * u(rng), 2.0f * u(rng));
  cloud.points.insert(cloud.points.begin() + 100, Eigen::Vector3f(std::nanf(""), 0.f, 0.f));
  for (double radius : {0.03, 0.1, 0.25}) {
    const RadiusGrid grid(cloud.points, radius);
    std::vector<std::vector<int>> expected(cloud.size());
    std::vector<float> squared;
    for (std::size_t i = 0; i < cloud.size(); ++i) grid.within(cloud.points[i], radius, expected[i], squared);
    for (int threads : {1, 3}) {
      std::vector<std::vector<int>> swept(cloud.size(), std::vector<int>{-1});
      visit_neighbourhoods(cloud.points, radius, threads, [&](std::size_t i, const std::vector<int>& near) { swept[i] = near; });
      EXPECT_EQ(swept, expected) << radius << " " << threads;
    }
    EXPECT_TRUE(expected[100].empty());
  }
}
