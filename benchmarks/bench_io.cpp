// Google Benchmark of the io nodes, ladderflow's own against PCL's
// (io.read_cloud against io.read_cloud_pcl ...), on the bundled scan of
// pattern 1 in each encoding, or on the scan LADDERFLOW_BENCH_SCAN names.
// Part of ladderflow_bench_stages:
//   build/bin/ladderflow_bench_stages --benchmark_filter='Read|Write'
// A read is the whole node: the file from the page cache into a cloud
// (points made finite) and the cloud freed again.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "ladderflow/plugin_registry.hpp"
#include "ladderflow/single_node.hpp"

using namespace ladderflow;
namespace fs = std::filesystem;

namespace {

PluginRegistry& io_registry() {
  static PluginRegistry instance(PluginRegistry::default_search_dirs());
  return instance;
}

Params path_params(const std::string& path, const std::string& format = "") {
  Params p;
  p.set("path", path);
  if (!format.empty()) p.set("format", format);
  return p;
}

// The scan, and copies of it in every encoding the readers take, written
// once (by ladderflow's writer) into a folder removed at exit.
struct Scans {
  fs::path dir = fs::temp_directory_path() / ("ladderflow_bench_io_" + std::to_string(::getpid()));
  std::string source;
  Value cloud;
  Scans() {
    const char* given = std::getenv("LADDERFLOW_BENCH_SCAN");
    source = given ? given : LADDERFLOW_SOURCE_DIR "/data/scans/pattern1.pcd";
    fs::create_directories(dir);
    cloud = run_single_node(io_registry(), "io.read_cloud", path_params(source)).at("out");
    for (const char* format : {"binary", "binary_compressed", "ascii"})
      run_single_node(io_registry(), "io.write_cloud", path_params(path(format), format), {{"in", cloud}});
    run_single_node(io_registry(), "io.write_cloud", path_params(path("ply")), {{"in", cloud}});
  }
  ~Scans() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string path(const std::string& encoding) const {
    return (dir / (encoding + (encoding == "ply" ? ".ply" : ".pcd"))).string();
  }
};

Scans& scans() {
  static Scans instance;
  return instance;
}

const char* kEncodings[] = {"binary", "binary_compressed", "ascii", "ply"};

// Arg 0: the encoding (binary, binary_compressed, ascii, ply); arg 1: 0
// ladderflow's reader, 1 PCL's.
void BM_ReadCloud(benchmark::State& state) {
  const std::string path = scans().path(kEncodings[state.range(0)]);
  const std::string type = state.range(1) ? "io.read_cloud_pcl" : "io.read_cloud";
  const Params params = path_params(path);
  std::size_t points = 0;
  for (auto _ : state) {
    auto out = run_single_node(io_registry(), type, params);
    points = out.at("out").point_count();
    benchmark::DoNotOptimize(out);
  }
  state.SetLabel(std::string(kEncodings[state.range(0)]) + (state.range(1) ? " pcl" : " own") + ", " +
                 std::to_string(points) + " points, " + std::to_string(fs::file_size(path)) + " bytes");
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * fs::file_size(path)));
}

// Arg 0: the encoding; arg 1: 0 ladderflow's writer, 1 PCL's.
void BM_WriteCloud(benchmark::State& state) {
  const std::string encoding = kEncodings[state.range(0)];
  const std::string path = (scans().dir / ("written." + std::string(encoding == "ply" ? "ply" : "pcd"))).string();
  const std::string type = state.range(1) ? "io.write_cloud_pcl" : "io.write_cloud";
  const Params params = path_params(path, encoding == "ply" ? "binary" : encoding);
  for (auto _ : state) benchmark::DoNotOptimize(run_single_node(io_registry(), type, params, {{"in", scans().cloud}}));
  state.SetLabel(encoding + (state.range(1) ? " pcl" : " own"));
}

// The bundled ladder (binary STL) sampled to 5000 points, as ladder.yaml
// does; arg: 0 ladderflow's reader, 1 PCL's (VTK).
void BM_ReadModel(benchmark::State& state) {
  Params params = path_params(LADDERFLOW_SOURCE_DIR "/data/models/ladder.stl");
  params.set("points", std::int64_t{5000});
  const std::string type = state.range(0) ? "io.read_model_pcl" : "io.read_model";
  for (auto _ : state) benchmark::DoNotOptimize(run_single_node(io_registry(), type, params));
  state.SetLabel(state.range(0) ? "pcl" : "own");
}

}  // namespace

BENCHMARK(BM_ReadCloud)->ArgsProduct({{0, 1, 2, 3}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteCloud)->ArgsProduct({{0, 1, 2, 3}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadModel)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
