// The picture step at 10^6 vertices: rasterising WP2's mesh along -z (surfcap's z-buffer, once per run),
// shading it in a map's colours (once per map), then drawing the figure around it with Cairo and
// encoding it as PNG or SVG. A benchmark, not a test: run
// build/tests/picture_benchmark (Google Benchmark prints ms per call).
#include <benchmark/benchmark.h>

#include "geometry/surface/workpiece.h"
#include "pipeline/outputs/map_picture.h"
#include "pipeline/outputs/top_view.h"

namespace surfcap {
namespace {

const PlyMesh& Wp2Map() {  // 1001 x 1001 top, ~10^6 vertices in all, as `surfcap bench`, in mm
  static const PlyMesh mesh = [] {
    WorkpieceMeshOptions options;
    options.spacing_m = 2 * kWorkpieceHalfWidth_m / 1000;
    const SurfaceSamples s = MakeWorkpieceMesh(Workpiece::kWp2, options);
    PlyMesh m;
    for (size_t v = 0; v < s.positions_m.size(); ++v) {
      m.positions.push_back((s.positions_m[v] * 1e3).cast<float>());
      m.normals.push_back(Eigen::Vector3f::UnitZ());  // the shading; its cost does not depend on it
      m.colours.push_back(MapColour(ColourMap::kViridis, 0.5 + 0.5 * std::sin(40 * s.positions_m[v].x())));
    }
    m.faces = s.faces;
    return m;
  }();
  return mesh;
}

MapPicture Picture() {
  MapPicture p;
  p.title = {"wp2: velocity capability (paper Fig. 10)", "robot ur5, branch right-up-noflip"};
  p.colour_bar = ColourBar{ColourMap::kViridis, {0, 0.4}, "velocity capability (m/s per rad/s)"};
  p.legend = {NotOkLegend(501, "not ok")};
  p.base_in_part_m = Eigen::Vector3d(0, 0.525, 0.097);
  return p;
}

// Once per run: the surface's faces and weights per pixel.
void BM_RasteriseSurface(benchmark::State& state) {
  const PlyMesh& mesh = Wp2Map();
  for (auto _ : state) benchmark::DoNotOptimize(RasteriseSurface(mesh, {}));
}
BENCHMARK(BM_RasteriseSurface)->Unit(benchmark::kMillisecond);

// Once per map: its colours on those pixels.
void BM_ShadeTopView(benchmark::State& state) {
  const SurfaceView view = RasteriseSurface(Wp2Map(), {});
  for (auto _ : state) benchmark::DoNotOptimize(ShadeTopView(view, Wp2Map().colours, {}));
}
BENCHMARK(BM_ShadeTopView)->Unit(benchmark::kMillisecond);

void BM_DrawMapFigure(benchmark::State& state) {
  const SurfaceView view = RasteriseSurface(Wp2Map(), {});
  const MapFigure figure = MapPictureFigure(view, Wp2Map().colours, {}, "mm", 1e-3, Picture());
  const PlotFormat format = state.range(0) == 0 ? PlotFormat::kPng : PlotFormat::kSvg;
  size_t bytes = 0;
  for (auto _ : state) bytes = DrawMap(figure, format).size();
  state.counters["bytes"] = static_cast<double>(bytes);
  state.SetLabel(PlotFormatName(format));
}
BENCHMARK(BM_DrawMapFigure)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace surfcap

BENCHMARK_MAIN();
