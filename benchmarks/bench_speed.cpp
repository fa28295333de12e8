// Google Benchmark of the stages issue #10 made faster, each beside the
// library way it replaces (still selectable), on the bundled scan of
// pattern 1 cropped as graphs/ladder.yaml crops it. Run:
//   build/bin/ladderflow_bench_speed --benchmark_min_time=0.5
// Compare within one run: the machine's speed drifts between runs.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "../plugins/common/sensor_view.hpp"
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

struct Inputs {
  Value cropped, downsampled, planes_out;
  Inputs() {
    const Value scan = run("io.read_cloud", params({{"path", std::string(LADDERFLOW_SOURCE_DIR "/data/scans/pattern1.pcd")}}), {}, "out");
    cropped = run("filters.crop_box", params({{"center_m", std::vector<double>{0, 0, 0.5}}, {"size_m", std::vector<double>{16, 16, 7}}}),
                  {{"in", scan}}, "out");
    downsampled = run("filters.voxel_grid", params({{"leaf_m", 0.03}}), {{"in", cropped}}, "out");
    planes_out = run("filters.remove_planes", planes_params("own"), {{"in", downsampled}}, "out");
  }
  static Params planes_params(const std::string& ransac) {
    return params({{"distance_m", 0.02}, {"min_area_m2", 1.5}, {"max_kept_planes", std::int64_t{3}}, {"max_fit_points", std::int64_t{4000}},
                   {"max_iterations", std::int64_t{150}}, {"cell_m", 0.03}, {"noise_adaptive", true}, {"ransac", ransac}});
  }
};

const Inputs& inputs() {
  static const Inputs instance;
  return instance;
}

void VoxelGrid(benchmark::State& state, const std::string& method) {
  const Params p = params({{"leaf_m", 0.03}, {"method", method}});
  for (auto _ : state) benchmark::DoNotOptimize(run("filters.voxel_grid", p, {{"in", inputs().cropped}}, "out"));
  state.counters["points_in"] = static_cast<double>(inputs().cropped.point_count());
}
BENCHMARK_CAPTURE(VoxelGrid, own, std::string("own"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(VoxelGrid, pcl, std::string("pcl"))->Unit(benchmark::kMillisecond);

void VeilPoints(benchmark::State& state, const std::string& search) {
  const Params p = params({{"radius_m", 0.08}, {"max_cosine", 0.2}, {"search", search}});
  for (auto _ : state) benchmark::DoNotOptimize(run("filters.remove_veil_points", p, {{"in", inputs().planes_out}}, "out"));
  state.counters["points_in"] = static_cast<double>(inputs().planes_out.point_count());
}
BENCHMARK_CAPTURE(VeilPoints, grid, std::string("grid"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(VeilPoints, flann, std::string("flann"))->Unit(benchmark::kMillisecond);

void RemovePlanes(benchmark::State& state) {
  const Params p = Inputs::planes_params("own");
  for (auto _ : state) benchmark::DoNotOptimize(run("filters.remove_planes", p, {{"in", inputs().downsampled}}, "out"));
  state.counters["points_in"] = static_cast<double>(inputs().downsampled.point_count());
}
BENCHMARK(RemovePlanes)->Unit(benchmark::kMillisecond);

void LargeClusters(benchmark::State& state) {
  const Params p = params({{"tolerance_m", 0.05}, {"max_thickness_m", 0.10}, {"min_extent_m", 0.3}});
  for (auto _ : state) benchmark::DoNotOptimize(run("filters.remove_large_clusters", p, {{"in", inputs().planes_out}}, "out"));
}
BENCHMARK(LargeClusters)->Unit(benchmark::kMillisecond);

// The verification's view of the whole scan: a cone toward pattern 1's
// ladder (what one check builds), and every return.
void SensorViewBuild(benchmark::State& state) {
  static const Value scan = run("io.read_cloud", params({{"path", std::string(LADDERFLOW_SOURCE_DIR "/data/scans/pattern1.pcd")}}), {}, "out");
  const auto& points = scan.get<PointCloud>().points;
  const Eigen::Vector3f centre = state.range(0) ? Eigen::Vector3f(4.3f, 0.f, 0.5f) : Eigen::Vector3f::Zero();
  for (auto _ : state) {
    const SensorView view(points, centre, 0.3);
    benchmark::DoNotOptimize(&view);
  }
  state.counters["points_in"] = static_cast<double>(points.size());
}
BENCHMARK(SensorViewBuild)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
