// Reading a 10^6-vertex binary PLY mesh of WP2 (1001 x 1001 top, float32 positions, as surfcap and
// MeshLab write it): surfcap's own reader against assimp's PLY path with its weld (what surfcap used
// before), in the same run. A benchmark, not a test: run build/tests/reader_benchmark.
#include <benchmark/benchmark.h>

#include "geometry/mesh/weld_vertices.h"
#include "geometry/surface/workpiece.h"
#include "pipeline/io/input_validation.h"
#include "pipeline/io/load_surface.h"
#include "pipeline/io/ply_reader.h"
#include "pipeline/io/ply_writer.h"
#include "../pipeline/test_ply.h"

namespace surfcap {
namespace {

const std::string& Wp2Ply() {
  static const std::string data = [] {
    WorkpieceMeshOptions options;
    options.spacing_m = 2 * kWorkpieceHalfWidth_m / 1000;
    const SurfaceSamples mesh = MakeWorkpieceMesh(Workpiece::kWp2, options);
    return EncodePly(test::AsPlyMesh(mesh, true));
  }();
  return data;
}

void BM_OwnPlyReader(benchmark::State& state) {
  const std::string& data = Wp2Ply();
  for (auto _ : state) {
    const InputInfo info = ValidateInput("wp2.ply", data);
    SurfaceSamples s = ReadPly("wp2.ply", data, 1e-3);
    WeldIdenticalVertices(s);
    benchmark::DoNotOptimize(s);
  }
  state.counters["vertices"] = static_cast<double>(ValidateInput("wp2.ply", data).vertex_count);
}
BENCHMARK(BM_OwnPlyReader)->Unit(benchmark::kMillisecond);

void BM_AssimpPlyReader(benchmark::State& state) {
  const std::string& data = Wp2Ply();
  for (auto _ : state) {
    const InputInfo info = ValidateInput("wp2.ply", data);
    SurfaceSamples s = LoadMeshWithAssimp("wp2.ply", data, info, 1e-3);
    WeldIdenticalVertices(s);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_AssimpPlyReader)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace surfcap

BENCHMARK_MAIN();
