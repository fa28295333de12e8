// The plugins' own building blocks where ladderflow replaces a PCL call
// with a faster one (plugins/common): each is checked against the PCL
// result or a brute-force answer on the same input.
#include <gtest/gtest.h>

#include <random>

#include "../../plugins/common/depth_buffer.hpp"
#include "../../plugins/common/euclidean_clusters.hpp"
#include "../../plugins/common/nearest_distances.hpp"
#include "../../plugins/common/plane_ransac.hpp"

using namespace ladderflow;

namespace {

PointCloud random_blobs(int blobs, int points_per_blob, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> where(-3.f, 3.f);
  std::normal_distribution<float> spread(0.f, 0.08f);
  PointCloud cloud;
  for (int b = 0; b < blobs; ++b) {
    const Eigen::Vector3f centre(where(rng) + 5.f, where(rng), where(rng));
    for (int i = 0; i < points_per_blob; ++i) cloud.points.push_back(centre + Eigen::Vector3f(spread(rng), spread(rng), spread(rng)));
  }
  return cloud;
}

}  // namespace

TEST(EuclideanClusters, BatchClustersAreThoseOfPcl) {
  const PointCloud cloud = random_blobs(40, 150, 7);
  for (double tolerance : {0.02, 0.05, 0.12}) {
    const auto batch = euclidean_clusters(cloud, tolerance, 3);
    const auto pcl = euclidean_clusters(cloud, tolerance, 3, 0, Clustering::pcl);
    EXPECT_EQ(batch, pcl) << "tolerance " << tolerance;
    EXPECT_GT(batch.size(), 10u);
  }
}

TEST(EuclideanClusters, RangeAdaptiveToleranceLinksByTheNearerRange) {
  // Pairs of points 6 cm apart: linked at 5 m with 1.5 cm per metre
  // (7.5 cm), not at 2 m (3 cm), whichever point is visited first.
  PointCloud cloud;
  cloud.points = {{2.0f, 0.f, 0.f}, {2.0f, 0.06f, 0.f}, {5.0f, 0.f, 0.f}, {5.0f, 0.06f, 0.f}};
  const auto clusters = euclidean_clusters(cloud, 0.03, 1, 0.015);
  ASSERT_EQ(clusters.size(), 3u);
  EXPECT_EQ(clusters[0], (std::vector<int>{2, 3}));
}

TEST(NearestDistances, MatchBruteForce) {
  const PointCloud cloud = random_blobs(5, 200, 3), queries = random_blobs(3, 50, 4);
  auto pcl_cloud = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : cloud.points) pcl_cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  const std::vector<float> found = NearestDistances<pcl::PointXYZ>(pcl_cloud).squared_at(queries.points);
  ASSERT_EQ(found.size(), queries.size());
  for (std::size_t q = 0; q < queries.size(); ++q) {
    float best = std::numeric_limits<float>::infinity();
    for (const auto& p : cloud.points) best = std::min(best, (p - queries.points[q]).squaredNorm());
    EXPECT_NEAR(found[q], best, 1e-6f);
  }
  EXPECT_TRUE(std::isinf(NearestDistances<pcl::PointXYZ>(pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>()).squared_at(queries.points)[0]));
}

TEST(PlaneRansac, FindsTheLargestPlaneAmongClutterAndFollowsTheSeed) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<float> u(-2.f, 2.f);
  std::normal_distribution<float> noise(0.f, 0.005f);
  std::vector<Eigen::Vector3f> points;
  const Eigen::Vector3f normal = Eigen::Vector3f(0.2f, -0.1f, 1.f).normalized();
  for (int i = 0; i < 3000; ++i) {  // a tilted floor 1.2 m below
    const Eigen::Vector3f p(u(rng), u(rng), 0.f);
    points.push_back(p - (normal.dot(p) + 1.2f) / normal.z() * Eigen::Vector3f::UnitZ() + noise(rng) * normal);
  }
  for (int i = 0; i < 2000; ++i) points.emplace_back(u(rng), u(rng), u(rng));  // clutter
  const auto plane = PlaneRansac(points).fit(0.02f, 500, 5);
  ASSERT_TRUE(plane);
  const Eigen::Vector3f found = plane->head<3>();
  EXPECT_GT(std::abs(found.dot(normal)), std::cos(0.5f * static_cast<float>(M_PI) / 180.f));
  EXPECT_NEAR(std::abs((*plane)[3]), 1.2f, 0.01f);  // the floor is n.p + 1.2 = 0
  const auto again = PlaneRansac(points).fit(0.02f, 500, 5);
  EXPECT_EQ(*plane, *again);  // same seed, same bits
  EXPECT_FALSE(PlaneRansac({{0, 0, 0}, {1, 1, 1}}).fit(0.02f, 100, 1));
}

// Against the definition: the nearest range among the points whose cell
// (floor of atan2 over the cell, bearing and elevation) is within one of q's.
TEST(DepthBuffer, TheTableAndTheHashMapAnswerAsTheDefinition) {
  const auto cell_of = [](const Eigen::Vector3f& p, double cell) {
    return std::make_pair(static_cast<long>(std::floor(std::atan2(p.y(), p.x()) / cell)),
                          static_cast<long>(std::floor(std::atan2(p.z(), std::hypot(p.x(), p.y())) / cell)));
  };
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<float> unit(-1.f, 1.f);
  // A ladder-sized patch 3 m ahead (a table), and one across the -pi/pi
  // seam behind, spanning a wide elevation with fine cells (the hash map).
  for (const auto& [ahead, cell] : std::vector<std::pair<bool, double>>{{true, 0.01}, {false, 2e-4}}) {
    std::vector<Eigen::Vector3f> points;
    for (int k = 0; k < 3000; ++k)
      points.emplace_back(ahead ? 3.f + 0.05f * unit(rng) : -3.f + 0.05f * unit(rng), 0.3f * unit(rng), 1.5f * unit(rng));
    const DepthBuffer buffer(points, cell);
    for (int k = 0; k < 3000; ++k) {
      const Eigen::Vector3f q = points[static_cast<std::size_t>(k)] * (1.f + 0.2f * unit(rng)) + 0.002f * Eigen::Vector3f(unit(rng), unit(rng), unit(rng));
      const auto cq = cell_of(q, cell);
      float expected = std::numeric_limits<float>::infinity();
      for (const auto& p : points) {
        const auto cp = cell_of(p, cell);
        if (std::abs(cp.first - cq.first) <= 1 && std::abs(cp.second - cq.second) <= 1) expected = std::min(expected, p.norm());
      }
      ASSERT_EQ(buffer.nearest(q), expected) << "query " << k << (ahead ? " ahead" : " across the seam");
      ASSERT_EQ(buffer.hidden(q, 0.01f), expected < q.norm() - 0.01f) << "query " << k;
    }
  }
}

TEST(DepthBuffer, APointIsHiddenOnlyBehindANearerOneInItsDirection) {
  const DepthBuffer buffer({{2.0f, 0.0f, 0.0f}}, 0.01);
  EXPECT_TRUE(buffer.hidden({3.0f, 0.0f, 0.0f}, 0.01f));    // straight behind
  EXPECT_FALSE(buffer.hidden({2.005f, 0.0f, 0.0f}, 0.01f));  // within the margin
  EXPECT_FALSE(buffer.hidden({1.0f, 0.0f, 0.0f}, 0.01f));    // in front
  EXPECT_FALSE(buffer.hidden({3.0f, 0.5f, 0.0f}, 0.01f));    // another direction
}
