// Each filter on a small synthetic cloud whose right answer is known.
#include <gtest/gtest.h>

#include <random>

#include "../support/test_support.hpp"
#include "ladderflow/single_node.hpp"

using namespace ladderflow;

namespace {

std::map<std::string, Value> run(const std::string& type, const Params& params, const PointCloud& cloud) {
  return run_single_node(test::registry(), type, params, {{"in", Value::of(cloud)}});
}

// A 3 x 3 m floor at z = 0, sampled every 2 cm.
void add_floor(PointCloud& cloud) {
  for (double x = 0.5; x < 3.5; x += 0.02)
    for (double y = -1.5; y < 1.5; y += 0.02) cloud.points.emplace_back(x, y, 0);
}

// The front of a ladder at x = 2: two 2.5 cm rails 0.45 m apart, 3 m
// high, and a rung every 0.3 m, sampled every 1 cm. Returns its size.
std::size_t add_ladder_front(PointCloud& cloud) {
  const std::size_t before = cloud.size();
  for (double z = 0.05; z < 3.0; z += 0.01)
    for (double side : {-0.2375, 0.2375})
      for (double dy = -0.0125; dy <= 0.0125; dy += 0.01) cloud.points.emplace_back(2.0, side + dy, z);
  for (double z = 0.3; z < 2.95; z += 0.3)
    for (double y = -0.225; y <= 0.225; y += 0.01)
      for (double dz = -0.01; dz <= 0.01; dz += 0.01) cloud.points.emplace_back(2.0, y, z + dz);
  return cloud.size() - before;
}

// The visible half of a drum: radius 0.3 m, 0.9 m high, at (1, 1).
void add_drum(PointCloud& cloud) {
  for (double a = M_PI / 2; a < 3 * M_PI / 2; a += 0.02)
    for (double z = 0.02; z < 0.9; z += 0.02) cloud.points.emplace_back(1 + 0.3 * std::cos(a), 1 + 0.3 * std::sin(a), z);
}

std::size_t count_near_x(const PointCloud& cloud, double x, double tolerance) {
  std::size_t n = 0;
  for (const auto& p : cloud.points) n += std::abs(p.x() - x) < tolerance && p.z() > 0.03;
  return n;
}

}  // namespace

TEST(CropBox, KeepsPointsInAnOrientedBox) {
  PointCloud cloud;
  cloud.points = {{0, 0, 0}, {0.9, 0, 0}, {0, 0.9, 0}, {2, 0, 0}};
  Params params;
  params.set("center_m", std::vector<double>{0, 0, 0});
  params.set("size_m", std::vector<double>{2, 0.2, 0.2});
  params.set("rpy_deg", std::vector<double>{0, 0, 90});  // the long side now along y
  const auto out = run("filters.crop_box", params, cloud);
  EXPECT_EQ(out.at("indices").get<Indices>().values, (std::vector<int>{0, 2}));
  EXPECT_EQ(out.at("out").get<PointCloud>().size(), 2u);
}

TEST(VoxelGrid, OnePointPerOccupiedVoxelAndRefusesOverflow) {
  PointCloud cloud;
  for (int i = 0; i < 1000; ++i) cloud.points.emplace_back(0.001f * i, 0, 0);  // 1 m along x
  Params params;
  params.set("leaf_m", 0.1);
  EXPECT_NEAR(static_cast<double>(run("filters.voxel_grid", params, cloud).at("out").get<PointCloud>().size()), 10.0, 1.0);
  cloud.points.emplace_back(1000, 1000, 1000);
  params.set("leaf_m", 0.0005);
  try {
    run("filters.voxel_grid", params, cloud);
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("is too small for a cloud spanning"), std::string::npos) << e.what();
  }
}

TEST(RemovePlanes, RemovesTheFloorAndKeepsTheLadder) {
  PointCloud cloud;
  add_floor(cloud);
  const std::size_t ladder = add_ladder_front(cloud);
  Params params;
  const auto out = run("filters.remove_planes", params, cloud);
  const auto& kept = out.at("out").get<PointCloud>();
  EXPECT_EQ(out.at("planes").get<std::int64_t>(), 1);
  EXPECT_GE(count_near_x(kept, 2.0, 0.01), ladder * 95 / 100);
  for (const auto& p : kept.points) EXPECT_TRUE(p.z() > 0.015 || std::abs(p.x() - 2.0) < 0.01);
}

TEST(RemovePlanes, SameSeedSameResult) {
  PointCloud cloud;
  add_floor(cloud);
  add_ladder_front(cloud);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0, 3);
  for (int i = 0; i < 2000; ++i) cloud.points.emplace_back(u(rng), u(rng) - 1.5f, u(rng));
  Params params;
  params.set("seed", std::int64_t{7});
  const auto a = run("filters.remove_planes", params, cloud).at("out").get<PointCloud>();
  const auto b = run("filters.remove_planes", params, cloud).at("out").get<PointCloud>();
  EXPECT_EQ(a.points, b.points);
}

TEST(RemoveLargeClusters, RemovesADrumAndKeepsTheLadder) {
  PointCloud cloud;
  add_drum(cloud);
  const std::size_t ladder = add_ladder_front(cloud);
  Params params;
  const auto out = run("filters.remove_large_clusters", params, cloud);
  EXPECT_EQ(out.at("removed").get<std::int64_t>(), 1);
  EXPECT_EQ(out.at("out").get<PointCloud>().size(), ladder);
}

TEST(RemoveSmallPatches, RemovesABoxFaceAndKeepsTheLadder) {
  PointCloud cloud;
  for (double y = 0.5; y < 0.9; y += 0.01)
    for (double z = 0.1; z < 0.5; z += 0.01) cloud.points.emplace_back(1.0, y, z);  // a 40 cm square
  const std::size_t ladder = add_ladder_front(cloud);
  Params params;
  const auto out = run("filters.remove_small_patches", params, cloud);
  EXPECT_EQ(out.at("removed").get<std::int64_t>(), 1);
  EXPECT_EQ(out.at("out").get<PointCloud>().size(), ladder);
}

TEST(RemoveSmallPatches, RangeAdaptiveToleranceKeepsAFarLadderWhole) {
  // A 1.5 m strip 5.5 m away sampled as a line scanner does there: 6 cm
  // between scan lines. A fixed 5 cm tolerance breaks it into rows that are
  // each too short and removes it all; 1.5 cm per metre (8 cm at 5.5 m)
  // keeps it, and still breaks a nearby strip with the same gaps.
  PointCloud cloud;
  for (double z = 0; z < 1.5; z += 0.06)
    for (double y = -0.25; y <= 0.25; y += 0.02) cloud.points.emplace_back(5.5, y, z);
  const std::size_t far = cloud.size();
  for (double z = 0; z < 1.5; z += 0.06)
    for (double y = -0.25; y <= 0.25; y += 0.02) cloud.points.emplace_back(1.0, y + 2, z);
  Params fixed;
  fixed.set("min_extent_m", 1.0);
  EXPECT_EQ(run("filters.remove_small_patches", fixed, cloud).at("out").get<PointCloud>().size(), 0u);
  Params adaptive = fixed;
  adaptive.set("tolerance_per_m", 0.015);
  const PointCloud kept = run("filters.remove_small_patches", adaptive, cloud).at("out").get<PointCloud>();
  ASSERT_EQ(kept.size(), far);
  for (const auto& p : kept.points) EXPECT_FLOAT_EQ(p.x(), 5.5f);
}

TEST(RemoveOutliers, RemovesIsolatedPointsBothWays) {
  PointCloud cloud;
  const std::size_t ladder = add_ladder_front(cloud);
  for (int i = 0; i < 20; ++i) cloud.points.emplace_back(5.0 + i, 3.0, 1.0);  // one point a metre
  for (const char* method : {"statistical", "radius", "radius_pcl"}) {
    Params params;
    params.set("method", std::string(method));
    const PointCloud kept = run("filters.remove_outliers", params, cloud).at("out").get<PointCloud>();
    EXPECT_GE(count_near_x(kept, 2.0, 0.01), count_near_x(cloud, 2.0, 0.01) * 99 / 100) << method;  // the ladder stays
    EXPECT_LE(kept.size(), ladder) << method;                                                      // the strays go
  }
}

TEST(RemoveOutliers, BatchRadiusTestKeepsWhatPclKeeps) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(0.f, 2.f);
  PointCloud cloud;
  for (int i = 0; i < 3000; ++i) cloud.points.emplace_back(u(rng), u(rng), 0.2f * u(rng));
  for (int min_neighbours : {1, 3, 6}) {
    Params params;
    params.set("method", std::string("radius"));
    params.set("radius_m", 0.06);
    params.set("min_neighbours", std::int64_t{min_neighbours});
    const PointCloud batch = run("filters.remove_outliers", params, cloud).at("out").get<PointCloud>();
    params.set("method", std::string("radius_pcl"));
    const PointCloud pcl = run("filters.remove_outliers", params, cloud).at("out").get<PointCloud>();
    ASSERT_EQ(batch.size(), pcl.size()) << min_neighbours;
    EXPECT_LT(batch.size(), cloud.size());
    EXPECT_GT(batch.size(), 0u);
    for (std::size_t i = 0; i < batch.size(); ++i) EXPECT_EQ(batch.points[i], pcl.points[i]);
  }
}

TEST(FacingViewpoint, KeepsTheSideFacingTheViewer) {
  PointCloud cloud;
  cloud.points = {{0, 0, 0}, {0, 0, 0}};
  cloud.normals = {{0, 1, 0}, {0, -1, 0}};
  Params params;
  const auto out = run_single_node(test::registry(), "filters.facing_viewpoint", params,
                                   {{"in", Value::cloud_with_normals(cloud)}});
  const auto& kept = out.at("out").get<PointCloud>();
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept.normals[0], Eigen::Vector3f(0, 1, 0));
}
