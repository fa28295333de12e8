// The compute plugins (filters, features, registration, verification)
// compile the PCL classes they use from PCL's templates (PCL_NO_PRECOMPILE)
// instead of linking libpcl_segmentation and libpcl_features, whose loading
// was 30 to 45 ms of every start-up. This program links PCL's libraries and
// checks that a node's PCL path gives the bits of PCL's own compiled code.
#include <gtest/gtest.h>

#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/statistical_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <random>

#include "../../plugins/common/seeded_order.hpp"
#include "../support/test_support.hpp"
#include "ladderflow/single_node.hpp"

using namespace ladderflow;

namespace {

// A wall, a floor and scattered points: planes, dense and sparse parts.
PointCloud room(unsigned seed) {
  PointCloud cloud;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(0, 1);
  std::normal_distribution<float> noise(0, 0.004f);
  for (int i = 0; i < 6000; ++i) cloud.points.emplace_back(4 * u(rng), 3 * u(rng) - 1.5f, noise(rng));
  for (int i = 0; i < 4000; ++i) cloud.points.emplace_back(3 + noise(rng), 3 * u(rng) - 1.5f, 2 * u(rng));
  for (int i = 0; i < 800; ++i) cloud.points.emplace_back(4 * u(rng), 3 * u(rng) - 1.5f, 2 * u(rng));
  return cloud;
}

pcl::PointCloud<pcl::PointXYZ>::Ptr to_pcl(const PointCloud& cloud) {
  auto out = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : cloud.points) out->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return out;
}

PointCloud run_filter(const std::string& type, const Params& params, const PointCloud& in) {
  return run_single_node(test::registry(), type, params, {{"in", Value::of(in)}}).at("out").get<PointCloud>();
}

std::vector<Eigen::Vector3f> points_of(const pcl::PointCloud<pcl::PointXYZ>& cloud) {
  std::vector<Eigen::Vector3f> out;
  for (const auto& p : cloud) out.emplace_back(p.x, p.y, p.z);
  return out;
}

}  // namespace

TEST(PclTemplatesInPlugins, VoxelGridIsLibpclFiltersOwn) {
  const PointCloud cloud = room(3);
  Params params;
  params.set("leaf_m", 0.05);
  params.set("method", std::string("pcl"));
  const PointCloud node = run_filter("filters.voxel_grid", params, cloud);

  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setInputCloud(to_pcl(cloud));
  grid.setLeafSize(0.05f, 0.05f, 0.05f);
  pcl::PointCloud<pcl::PointXYZ> library;
  grid.filter(library);
  ASSERT_GT(library.size(), 1000u);
  EXPECT_EQ(node.points, points_of(library));
}

TEST(PclTemplatesInPlugins, StatisticalOutlierRemovalIsLibpclFiltersOwn) {
  const PointCloud cloud = room(4);
  Params params;
  params.set("method", std::string("statistical"));
  params.set("k", std::int64_t{16});
  params.set("stddev", 0.8);
  const PointCloud node = run_filter("filters.remove_outliers", params, cloud);

  pcl::StatisticalOutlierRemoval<pcl::PointXYZ> filter;
  filter.setInputCloud(to_pcl(cloud));
  filter.setMeanK(16);
  filter.setStddevMulThresh(0.8);
  pcl::PointCloud<pcl::PointXYZ> library;
  filter.filter(library);
  ASSERT_LT(library.size(), cloud.size());
  ASSERT_GT(library.size(), cloud.size() / 2);
  EXPECT_EQ(node.points, points_of(library));
}

TEST(PclTemplatesInPlugins, RadiusOutlierRemovalIsLibpclFiltersOwn) {
  const PointCloud cloud = room(5);
  Params params;
  params.set("method", std::string("radius_pcl"));
  params.set("radius_m", 0.06);
  params.set("min_neighbours", std::int64_t{4});
  const PointCloud node = run_filter("filters.remove_outliers", params, cloud);

  pcl::RadiusOutlierRemoval<pcl::PointXYZ> filter;
  filter.setInputCloud(to_pcl(cloud));
  filter.setRadiusSearch(0.06);
  filter.setMinNeighborsInRadius(4);
  pcl::PointCloud<pcl::PointXYZ> library;
  filter.filter(library);
  ASSERT_LT(library.size(), cloud.size());
  EXPECT_EQ(node.points, points_of(library));
}

// remove_planes (ransac: pcl) fits its first plane with SACSegmentation to
// all the points in its seeded order (seed + 1) and removes those within
// distance_m: on a tilted 9 m^2 plane with stray points above it, the
// points left are those off libpcl's plane.
TEST(PclTemplatesInPlugins, PlaneRemovalTakesLibpclSegmentationsPlane) {
  PointCloud cloud;
  std::mt19937 rng(6);
  std::uniform_real_distribution<float> u(0, 1);
  std::normal_distribution<float> noise(0, 0.006f);
  for (int i = 0; i < 3000; ++i) {
    const float x = 3 * u(rng), y = 3 * u(rng);
    cloud.points.emplace_back(x, y, 0.1f * x + 0.05f * y + noise(rng));
  }
  for (int i = 0; i < 150; ++i) cloud.points.emplace_back(3 * u(rng), 3 * u(rng), 0.5f + u(rng));
  Params params;
  params.set("ransac", std::string("pcl"));
  params.set("seed", std::int64_t{7});
  params.set("cell_m", 0.1);  // 3000 points cover most of 9 m^2 in 10 cm cells
  const PointCloud node = run_filter("filters.remove_planes", params, cloud);

  auto sample = pcl::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int i : seeded_permutation(cloud.size(), 8)) {
    const auto& p = cloud.points[static_cast<std::size_t>(i)];
    sample->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  pcl::SACSegmentation<pcl::PointXYZ> sac;
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setDistanceThreshold(0.02);
  sac.setMaxIterations(500);
  sac.setInputCloud(sample);
  pcl::PointIndices inliers;
  pcl::ModelCoefficients c;
  sac.segment(inliers, c);
  ASSERT_EQ(c.values.size(), 4u);
  Eigen::Vector4d plane(c.values[0], c.values[1], c.values[2], c.values[3]);
  plane /= plane.head<3>().norm();
  std::vector<Eigen::Vector3f> off_plane;
  for (const auto& p : cloud.points)
    if (std::abs(plane.head<3>().dot(p.cast<double>()) + plane[3]) > 0.02) off_plane.push_back(p);
  ASSERT_GT(off_plane.size(), 150u);
  ASSERT_LT(off_plane.size(), 600u);
  EXPECT_EQ(node.points, off_plane);
}
