// Google Benchmark of the ladder graphs' stages on the bundled scan of
// pattern 1, each stage fed what the graph would feed it. Run:
//   build/bin/ladderflow_bench_stages --benchmark_min_time=0.5
// Times are for one core; compare stages within one run.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "ladderflow/plugin_registry.hpp"
#include "ladderflow/single_node.hpp"

using namespace ladderflow;

namespace {

PluginRegistry& registry() {
  static PluginRegistry instance(PluginRegistry::default_search_dirs());
  return instance;
}

Params params(std::initializer_list<std::pair<const char*, ParamValue>> list) {
  Params p;
  for (const auto& [name, value] : list) p.set(name, value);
  return p;
}

Value run(const std::string& type, const Params& p, std::map<std::string, Value> inputs, const std::string& output) {
  return run_single_node(registry(), type, p, std::move(inputs)).at(output);
}

// The stages' inputs, computed once, with graphs/ladder.yaml's parameters.
struct Inputs {
  Value scan, downsampled, candidates, planar, model, model_cloud, floor_z, fine_scene;
  Inputs() {
    scan = run("io.read_cloud", params({{"path", std::string(LADDERFLOW_SOURCE_DIR "/data/scans/pattern1.pcd")}}), {}, "out");
    const Value cropped = run("filters.crop_box", params({{"center_m", std::vector<double>{4.3, 0, 0.5}},
                                                          {"size_m", std::vector<double>{8, 12, 7}}}),
                              {{"in", scan}}, "out");
    downsampled = run("filters.voxel_grid", params({{"leaf_m", 0.03}}), {{"in", cropped}}, "out");
    auto planes = run_single_node(registry(), "filters.remove_planes", plane_params(), {{"in", downsampled}});
    floor_z = planes.at("floor_z_m");
    planar = run("filters.voxel_grid", params({{"leaf_m", 0.04}}), {{"in", planes.at("kept_planes")}}, "out");
    Value v = run("filters.remove_large_clusters", Params(), {{"in", planes.at("out")}, {"noise_sigma", planes.at("noise_sigma_m")}}, "out");
    v = run("filters.remove_small_patches", params({{"min_extent_m", 0.8}, {"min_points", std::int64_t{20}}, {"tolerance_per_m", 0.015}}),
            {{"in", v}}, "out");
    candidates = run("filters.remove_outliers", params({{"method", std::string("radius")}}), {{"in", v}}, "out");
    auto model_out = run_single_node(registry(), "io.read_model",
                                     params({{"path", std::string(LADDERFLOW_SOURCE_DIR "/data/models/ladder.stl")},
                                             {"points", std::int64_t{5000}}}));
    model = model_out.at("model");
    model_cloud = model_out.at("cloud");
    const Value box = run("filters.crop_box", params({{"center_m", std::vector<double>{2, 0, 0.5}},
                                                      {"size_m", std::vector<double>{1, 1, 4}}}),
                          {{"in", scan}}, "out");
    fine_scene = run("features.normals", params({{"radius_m", 0.03}}),
                     {{"in", run("filters.voxel_grid", params({{"leaf_m", 0.015}}), {{"in", box}}, "out")}}, "out");
  }
  static Params plane_params(const std::string& ransac = "own") {
    return params({{"max_kept_planes", std::int64_t{3}}, {"max_fit_points", std::int64_t{4000}},
                   {"max_iterations", std::int64_t{150}}, {"cell_m", 0.03}, {"noise_adaptive", true}, {"ransac", ransac}});
  }
};

Params axis_params() {
  return params({{"tolerance_m", 0.12}, {"tolerance_per_m", 0.02}, {"min_points", std::int64_t{20}}, {"single_rails", true}});
}

Inputs& inputs() {
  static Inputs instance;
  return instance;
}

void BM_VoxelGrid(benchmark::State& state) {
  inputs();  // built outside the timed loop
  for (auto _ : state) benchmark::DoNotOptimize(run("filters.voxel_grid", params({{"leaf_m", 0.03}}), {{"in", inputs().scan}}, "out"));
}
// Arg: 0 PCL's SACSegmentation, 1 ladderflow's own RANSAC (ladder.yaml's).
void BM_RemovePlanes(benchmark::State& state) {
  inputs();
  const Params p = Inputs::plane_params(state.range(0) ? "own" : "pcl");
  for (auto _ : state) benchmark::DoNotOptimize(run("filters.remove_planes", p, {{"in", inputs().downsampled}}, "out"));
}
void BM_LadderAxis(benchmark::State& state) {
  inputs();
  for (auto _ : state)
    benchmark::DoNotOptimize(run("registration.ladder_axis", axis_params(),
                                 {{"candidates", inputs().candidates}, {"planar", inputs().planar}, {"model", inputs().model},
                                  {"floor_z", inputs().floor_z}},
                                 "pose"));
}
// Arg: max_source_points (0: every visible model point; ladder.yaml fits 1000).
void BM_IcpCloud(benchmark::State& state) {
  const Value initial = run("registration.ladder_axis", axis_params(),
                            {{"candidates", inputs().candidates}, {"planar", inputs().planar}, {"model", inputs().model},
                             {"floor_z", inputs().floor_z}},
                            "pose");
  for (auto _ : state)
    benchmark::DoNotOptimize(run("registration.icp_cloud",
                                 params({{"iterations", std::int64_t{5}}, {"max_source_points", std::int64_t{state.range(0)}}}),
                                 {{"model", inputs().model_cloud}, {"scene", inputs().fine_scene}, {"initial", initial}}, "pose"));
}
void BM_VectorPairKeypoints(benchmark::State& state) {
  const Value with_normals = run("features.normals", Params(), {{"in", inputs().candidates}}, "out");
  for (auto _ : state)
    benchmark::DoNotOptimize(run("features.vector_pair_keypoints", Params(), {{"in", with_normals}}, "keypoints"));
}

}  // namespace

BENCHMARK(BM_VoxelGrid)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RemovePlanes)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LadderAxis)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IcpCloud)->Arg(0)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VectorPairKeypoints)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
