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

// The stages' inputs, computed once.
struct Inputs {
  Value scan, downsampled, candidates, model, model_cloud, floor_z, fine_scene;
  Inputs() {
    scan = run("io.read_cloud", params({{"path", std::string(LADDERFLOW_SOURCE_DIR "/data/scans/pattern1.pcd")}}), {}, "out");
    const Value cropped = run("filters.crop_box", params({{"center_m", std::vector<double>{4.3, 0, 0.5}},
                                                          {"size_m", std::vector<double>{8, 12, 7}}}),
                              {{"in", scan}}, "out");
    downsampled = run("filters.voxel_grid", params({{"leaf_m", 0.02}}), {{"in", cropped}}, "out");
    auto planes = run_single_node(registry(), "filters.remove_planes",
                                  params({{"max_kept_planes", std::int64_t{3}}, {"max_fit_points", std::int64_t{6000}}}),
                                  {{"in", downsampled}});
    floor_z = planes.at("floor_z_m");
    Value v = run("filters.remove_large_clusters", Params(), {{"in", planes.at("out")}}, "out");
    v = run("filters.remove_small_patches", params({{"min_extent_m", 0.8}}), {{"in", v}}, "out");
    candidates = run("filters.remove_outliers", params({{"method", std::string("radius")}}), {{"in", v}}, "out");
    auto model_out = run_single_node(registry(), "io.read_model",
                                     params({{"path", std::string(LADDERFLOW_SOURCE_DIR "/data/models/ladder.stl")},
                                             {"points", std::int64_t{5000}}}));
    model = model_out.at("model");
    model_cloud = model_out.at("cloud");
    const Value box = run("filters.crop_box", params({{"center_m", std::vector<double>{2, 0, 0.5}},
                                                      {"size_m", std::vector<double>{1, 1, 4}}}),
                          {{"in", scan}}, "out");
    fine_scene = run("features.normals", Params(), {{"in", run("filters.voxel_grid", Params(), {{"in", box}}, "out")}}, "out");
  }
};

Inputs& inputs() {
  static Inputs instance;
  return instance;
}

void BM_VoxelGrid(benchmark::State& state) {
  inputs();  // built outside the timed loop
  for (auto _ : state) benchmark::DoNotOptimize(run("filters.voxel_grid", params({{"leaf_m", 0.02}}), {{"in", inputs().scan}}, "out"));
}
void BM_RemovePlanes(benchmark::State& state) {
  inputs();
  for (auto _ : state)
    benchmark::DoNotOptimize(run("filters.remove_planes", params({{"max_kept_planes", std::int64_t{3}}, {"max_fit_points", std::int64_t{6000}}}),
                                 {{"in", inputs().downsampled}}, "out"));
}
void BM_LadderAxis(benchmark::State& state) {
  inputs();
  for (auto _ : state)
    benchmark::DoNotOptimize(run("registration.ladder_axis", params({{"tolerance_m", 0.12}}),
                                 {{"candidates", inputs().candidates}, {"model", inputs().model}, {"floor_z", inputs().floor_z}},
                                 "pose"));
}
void BM_IcpCloud(benchmark::State& state) {
  const Value initial = run("registration.ladder_axis", params({{"tolerance_m", 0.12}}),
                            {{"candidates", inputs().candidates}, {"model", inputs().model}, {"floor_z", inputs().floor_z}}, "pose");
  for (auto _ : state)
    benchmark::DoNotOptimize(run("registration.icp_cloud", params({{"iterations", std::int64_t{5}}}),
                                 {{"model", inputs().model_cloud}, {"scene", inputs().fine_scene}, {"initial", initial}}, "pose"));
}
void BM_VectorPairKeypoints(benchmark::State& state) {
  const Value with_normals = run("features.normals", Params(), {{"in", inputs().candidates}}, "out");
  for (auto _ : state)
    benchmark::DoNotOptimize(run("features.vector_pair_keypoints", Params(), {{"in", with_normals}}, "keypoints"));
}

}  // namespace

BENCHMARK(BM_VoxelGrid)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RemovePlanes)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LadderAxis)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_IcpCloud)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_VectorPairKeypoints)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
