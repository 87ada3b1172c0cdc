// Time of the serial-looking steps that turn a 10^6-vertex part into what Phase A reads: welding an
// STL triangle soup, finding the mesh's sheets and building the kd-tree, on 1 and on 2 threads. A benchmark,
// not a test: run build/tests/mesh_setup_benchmark (Google Benchmark prints ms per call).
#include <benchmark/benchmark.h>
#include <tbb/global_control.h>

#include "geometry/mesh/mesh_sheets.h"
#include "geometry/mesh/point_neighbours.h"
#include "geometry/mesh/weld_vertices.h"
#include "geometry/surface/workpiece.h"

namespace surfcap {
namespace {

const SurfaceSamples& Wp2Mesh() {  // 1001 x 1001 top, ~10^6 vertices in all, as `surfcap bench`
  static const SurfaceSamples mesh = [] {
    WorkpieceMeshOptions options;
    options.spacing_m = 2 * kWorkpieceHalfWidth_m / 1000;
    return MakeWorkpieceMesh(Workpiece::kWp2, options);
  }();
  return mesh;
}

// The mesh as an STL reader hands it over: three corners per face, none shared.
SurfaceSamples Soup(const SurfaceSamples& mesh) {
  SurfaceSamples soup;
  for (const auto& f : mesh.faces) {
    const int first = static_cast<int>(soup.positions_m.size());
    for (int v : f) soup.positions_m.push_back(mesh.positions_m[v]);
    soup.faces.push_back({first, first + 1, first + 2});
  }
  return soup;
}

void BM_WeldStlSoup(benchmark::State& state) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, state.range(0));
  const SurfaceSamples soup = Soup(Wp2Mesh());
  for (auto _ : state) {
    state.PauseTiming();
    SurfaceSamples s = soup;
    state.ResumeTiming();
    benchmark::DoNotOptimize(WeldIdenticalVertices(s));
  }
  state.SetItemsProcessed(state.iterations() * soup.positions_m.size());
}
BENCHMARK(BM_WeldStlSoup)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MeshSheets(benchmark::State& state) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, state.range(0));
  const SurfaceSamples& mesh = Wp2Mesh();
  for (auto _ : state) benchmark::DoNotOptimize(ComputeMeshSheets(mesh, {}));
  state.SetItemsProcessed(state.iterations() * mesh.positions_m.size());
}
BENCHMARK(BM_MeshSheets)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

// On 1 thread CGAL's Parallel_tag build runs as the serial one: the ratio is what the parallel build buys.
void BM_PointIndex(benchmark::State& state) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, state.range(0));
  const SurfaceSamples& mesh = Wp2Mesh();
  for (auto _ : state) {
    PointIndex index(mesh.positions_m);
    benchmark::DoNotOptimize(&index);
  }
  state.SetItemsProcessed(state.iterations() * mesh.positions_m.size());
}
BENCHMARK(BM_PointIndex)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace surfcap

BENCHMARK_MAIN();
