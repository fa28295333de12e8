// The faster ways of the detection's nodes (issue #10) give what the
// library ways they replace give, and a graph gives the same results on one
// worker and on several.
#include <gtest/gtest.h>

#include <random>

#include "../../plugins/common/voxel_downsample.hpp"
#include "../support/test_support.hpp"
#include "ladderflow/single_node.hpp"

using namespace ladderflow;

namespace {

std::map<std::string, Value> run(const std::string& type, const Params& params, std::map<std::string, Value> inputs) {
  return run_single_node(test::registry(), type, params, std::move(inputs));
}

// A floor, a wall and a veil strung behind an edge, as a scanner at the origin sees them.
PointCloud scan_like(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> unit(0.f, 1.f);
  std::normal_distribution<float> noise(0.f, 0.005f);
  PointCloud cloud;
  for (int i = 0; i < 20000; ++i) cloud.points.emplace_back(1 + 5 * unit(rng), 6 * unit(rng) - 3, -1.2f + noise(rng));
  for (int i = 0; i < 15000; ++i) cloud.points.emplace_back(6 + noise(rng), 6 * unit(rng) - 3, 3 * unit(rng) - 1.2f);
  for (double z = -0.5; z <= 0.5; z += 0.02)
    for (double r = 2.05; r < 2.45; r += 0.02) cloud.points.emplace_back(r, 0.3 * r / 2.0, z);
  return cloud;
}

}  // namespace

TEST(VoxelGridMethods, OwnGivesPclsPointsBitForBit) {
  const PointCloud cloud = scan_like(1);
  for (double leaf : {0.015, 0.03, 0.04}) {
    Params own, pcl;
    own.set("leaf_m", leaf);
    pcl.set("leaf_m", leaf);
    pcl.set("method", std::string("pcl"));
    const auto a = run("filters.voxel_grid", own, {{"in", Value::of(cloud)}}).at("out").get<PointCloud>();
    const auto b = run("filters.voxel_grid", pcl, {{"in", Value::of(cloud)}}).at("out").get<PointCloud>();
    ASSERT_EQ(a.size(), b.size()) << "leaf " << leaf;
    EXPECT_TRUE(a.points == b.points) << "leaf " << leaf;
  }
  Params bad;
  bad.set("method", std::string("octree"));
  try {
    run("filters.voxel_grid", bad, {{"in", Value::of(cloud)}});
    ADD_FAILURE() << "expected an error";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("method must be own, scan_order or pcl, not 'octree'"), std::string::npos) << e.what();
  }
}

// scan_order: PCL's voxels in PCL's order, each centroid the mean of the
// same points (summed in another order: equal to within float rounding),
// and the same bits for one thread and three.
TEST(VoxelGridMethods, ScanOrderGivesPclsVoxelsInItsOrder) {
  const PointCloud cloud = scan_like(1);
  for (double leaf : {0.015, 0.03, 0.04}) {
    Params own, scan;
    own.set("leaf_m", leaf);
    scan.set("leaf_m", leaf);
    scan.set("method", std::string("scan_order"));
    const auto a = run("filters.voxel_grid", own, {{"in", Value::of(cloud)}}).at("out").get<PointCloud>();
    const auto b = run("filters.voxel_grid", scan, {{"in", Value::of(cloud)}}).at("out").get<PointCloud>();
    ASSERT_EQ(a.size(), b.size()) << "leaf " << leaf;
    std::size_t differ = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_LT((a.points[i] - b.points[i]).norm(), 1e-5f * (1 + a.points[i].norm())) << i;
      differ += a.points[i] != b.points[i];
    }
    EXPECT_LT(differ, a.size() / 2) << "leaf " << leaf;
    std::vector<Eigen::Vector3f> many(cloud.points);
    EXPECT_EQ(voxel_centroids(many, static_cast<float>(leaf), 3, VoxelOrder::scan), b.points) << "leaf " << leaf;
  }
}

TEST(RemoveVeilPointsSearch, GridAndFlannRemoveTheSamePoints) {
  const PointCloud cloud = scan_like(2);
  Params grid, flann;
  flann.set("search", std::string("flann"));
  const auto a = run("filters.remove_veil_points", grid, {{"in", Value::of(cloud)}});
  const auto b = run("filters.remove_veil_points", flann, {{"in", Value::of(cloud)}});
  EXPECT_EQ(a.at("surface").get<Indices>().values, b.at("surface").get<Indices>().values);
  EXPECT_EQ(a.at("removed").get<std::int64_t>(), b.at("removed").get<std::int64_t>());
  EXPECT_GT(a.at("removed").get<std::int64_t>(), 200);
}

// The stages that split their work over the workers, in one graph: every
// output the same on one worker and on three.
TEST(WorkerThreads, TheCandidateStagesGiveTheSameOnAnyNumberOfWorkers) {
  const std::string yaml = R"(
graph: workers
nodes:
  - {id: source, type: testing.synthetic_cloud, params: {shape: box, count: 60000, center_m: [4, 0, 0], size_m: [3, 6, 3], seed: 3}}
  - {id: level, type: geometry.gravity_frame, params: {gravity: "[0, 0, -1]", floor_snap_deg: 0}}
  - {id: down, type: filters.voxel_grid, params: {leaf_m: 0.05}}
  - {id: planes, type: filters.remove_planes, params: {distance_m: 0.02, min_area_m2: 0.5, max_fit_points: 4000, ransac: own}}
  - {id: veil, type: filters.remove_veil_points, params: {radius_m: 0.12}}
  - {id: thick, type: filters.remove_large_clusters, params: {tolerance_m: 0.08, tolerance_per_m: 0.02, max_thickness_m: 0.3}}
  - {id: patches, type: filters.remove_small_patches, params: {tolerance_m: 0.08, min_extent_m: 0.2, min_points: 5}}
edges:
  - source.out -> level.in
  - level.out -> down.in
  - down.out -> planes.in
  - planes.out -> veil.in
  - planes.out -> thick.in
  - veil.surface -> thick.surface
  - thick.out -> patches.in
outputs:
  level: level.out
  down: down.out
  planes: planes.out
  veil: veil.surface
  thick: thick.out
  patches: patches.out
)";
  const auto one = test::run_yaml(yaml, {}, 1);
  const auto three = test::run_yaml(yaml, {}, 3);
  for (const char* name : {"level", "down", "planes", "thick", "patches"})
    EXPECT_TRUE(one.output(name).get<PointCloud>().points == three.output(name).get<PointCloud>().points) << name;
  EXPECT_EQ(one.output("veil").get<Indices>().values, three.output("veil").get<Indices>().values);
  EXPECT_GT(one.output("down").get<PointCloud>().size(), 10000u);
}
