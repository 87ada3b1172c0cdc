#include "pipeline/outputs/surface_maps.h"

#include <tbb/parallel_invoke.h>

#include <cmath>
#include <cstdio>
#include <future>
#include <memory>

#include "pipeline/io/text_format.h"
#include "pipeline/outputs/map_picture.h"

#ifndef SURFCAP_VERSION
#define SURFCAP_VERSION "dev"
#endif

namespace surfcap {
namespace {

// The glyph scale: as given, or the 90th percentile of the glyphs' largest semi-axis fills 0.45
// spacing (big ones barely touch).
double SurfaceGlyphScale(const MapSources& sources, const std::vector<int>& glyph_points, double spacing_m) {
  if (sources.glyphs.surface_scale != 0) return sources.glyphs.surface_scale;
  std::vector<double> k;
  for (int v : glyph_points) {
    const auto& f = sources.analysis.points[v].frame;
    k.push_back(std::max(std::abs(f.k1_per_m), std::abs(f.k2_per_m)));
  }
  // Floored like the colour range: on a flat part, rounding noise must not be blown up to glyphs.
  const double k90 = std::max(Percentile(k, 0.9), CurvatureColourFloor(sources.extent_m));
  return k90 > 0 ? 0.45 * spacing_m / k90 : 1e-3;
}

PlyMesh SurfaceEllipses(const MapSources& sources, const std::vector<int>& glyph_points,
                        const GlyphLayout& layout, double scale) {
  const double m = sources.metres_per_unit;
  PlyMesh glyphs;
  glyphs.comments = {"surfcap " SURFCAP_VERSION ": surface velocity ellipses (paper Figs. 5-7)",
                     "omega = S_C v for unit tangent v: semi-axes |k2| along d1 and |k1| along d2",
                     "scale " + JsonNumber(scale) + " m per 1/m; positions in " + sources.unit};
  for (int v : glyph_points) {
    const MongeFrame& f = sources.analysis.points[v].frame;
    // S_C v for v = cos t d1 + sin t d2 is -k1 cos t d2 + k2 sin t d1: an ellipse in the tangent plane.
    const Eigen::Vector3d a = -f.k1_per_m * f.d2 * scale, b = f.k2_per_m * f.d1 * scale;
    AddEllipseRibbon(glyphs, f.position_m / m, a / m, b / m, f.normal, layout.width_m / m, layout.lift_m / m,
                     {20, 20, 20, 255});
  }
  return glyphs;
}

}  // namespace

SurfaceMaps WriteSurfaceMaps(ParallelWriter& writer, const MapSources& sources, const GlyphLayout& layout,
                             const std::string& prefix) {
  const SurfaceAnalysis& analysis = sources.analysis;
  const int n = sources.samples.VertexCount();
  std::vector<bool> ok(n);
  for (int v = 0; v < n; ++v) ok[v] = analysis.points[v].status == SurfaceStatus::kOk;
  const auto frame = [&](int v) -> const MongeFrame& { return analysis.points[v].frame; };
  const Values H = MapValues(ok, [&](int v) { return frame(v).mean_curvature_per_m; });
  const Values K = MapValues(ok, [&](int v) { return frame(v).gauss_curvature_per_m2; });
  // The ok values of H and K give the statistics first (StatsOf reorders them), then the colour
  // ranges (which overwrite them).
  Values ok_H = OkValues(ok, [&](int v) { return H[v]; });
  Values ok_K = OkValues(ok, [&](int v) { return K[v]; });
  SurfaceMaps out;
  tbb::parallel_invoke([&] { out.H_per_m = StatsOf(ok_H); }, [&] { out.K_per_m2 = StatsOf(ok_K); },
                       [&] { out.k1_per_m = OkStats(ok, [&](int v) { return frame(v).k1_per_m; }); },
                       [&] { out.k2_per_m = OkStats(ok, [&](int v) { return frame(v).k2_per_m; }); });
  const std::string convention =
      "curvature sign: H > 0 where the surface curves towards the outward normal (a valley), H < 0 on a bump";
  PlyMesh& curvature_mesh = out.spare_meshes[0];
  const std::array<double, 2> H_range =
      MakeScalarMap(curvature_mesh, sources, H, ok, ok_H, ColourMap::kCoolWarm,
                    {"mean curvature H",
                     "H in 1/m",
                     "1/m",
                     {convention, "grey = not analysed (see NAME_points.csv status)"},
                     CurvatureColourFloor(sources.extent_m)});
  writer.Ply(prefix + "_curvature.ply", curvature_mesh);
  if (sources.write_png || sources.report_pictures) {
    // The pictures' rasterisation (~0.2 s at 10^6 vertices) runs beside the other maps and the glyphs.
    TopViewOptions view_options;
    view_options.view_direction = -sources.approach;
    out.view = std::async(std::launch::async, [&curvature_mesh, view_options] {
                 return RasteriseSurface(curvature_mesh, view_options);
               }).share();
  }
  const std::array<double, 2> K_range = MakeScalarMap(out.spare_meshes[1], sources, K, ok, ok_K, ColourMap::kCoolWarm,
                {"Gauss curvature K",
                 "K in 1/m^2",
                 "1/m^2",
                 {"grey = not analysed"},
                 std::pow(CurvatureColourFloor(sources.extent_m), 2)});
  writer.Ply(prefix + "_gauss.ply", out.spare_meshes[1]);

  const std::vector<int> glyph_points =
      EvenlySpacedSubset(sources.samples.positions_m, ok, layout.spacing_m, sources.approach);
  out.glyph_points = static_cast<int>(glyph_points.size());
  out.surface_scale = SurfaceGlyphScale(sources, glyph_points, layout.spacing_m);
  const PlyMesh glyphs = SurfaceEllipses(sources, glyph_points, layout, out.surface_scale);
  writer.Ply(prefix + "_surface_ellipses.ply", glyphs);
  if (sources.write_png || sources.report_pictures) {
    const bool values = out.H_per_m.count > 0;
    MapPicture H_picture;
    H_picture.title = {sources.part_name + ": mean curvature H",
                       "H > 0 where the surface curves towards the outward normal (a valley), H < 0 on a bump"};
    H_picture.legend = {NotOkLegend(n - out.H_per_m.count, "not analysed (grey; NAME_points.csv surface_status says why)")};
    MapPicture K_picture = H_picture;
    K_picture.title = {sources.part_name + ": Gauss curvature K = k1 k2",
                       "K > 0 where the surface is dome- or bowl-shaped, K < 0 on a saddle, 0 on a cylinder or plane"};
    if (values) {
      H_picture.colour_bar = ColourBar{ColourMap::kCoolWarm, H_range, "H (1/m)"};
      K_picture.colour_bar = ColourBar{ColourMap::kCoolWarm, K_range, "K (1/m^2)"};
    } else {
      H_picture.centre_note = K_picture.centre_note = "no point analysed: the summary's surface status counts say why";
    }
    char scale[160];
    std::snprintf(scale, sizeof scale,
                  "surface velocity ellipses (paper Figs. 5-7): semi-axes |k2| along d1, |k1| along d2; "
                  "1 %s = %.3g 1/m",
                  sources.unit.c_str(), sources.metres_per_unit / out.surface_scale);
    H_picture.legend.push_back({LegendEntry::Mark::kLine, {20, 20, 20, 255}, scale});
    if (sources.report_pictures) out.pictures.resize(values ? 3 : 2);
    const auto slot = [&](int i) { return sources.report_pictures ? &out.pictures[i] : nullptr; };
    const std::shared_future<SurfaceView>& view = out.view;
    WriteMapPicture(writer, prefix + "_curvature", sources, slot(0),
                    "mean curvature H with the surface velocity ellipses, seen from the approach side",
                    [&, H_picture] {
                      return MapPictureFigure(view.get(), curvature_mesh.colours, {&glyphs}, sources.unit,
                                              sources.metres_per_unit, H_picture);
                    });
    WriteMapPicture(writer, prefix + "_gauss", sources, slot(1), "Gauss curvature K, seen from the approach side",
                    [&, K_picture] {
                      return MapPictureFigure(view.get(), out.spare_meshes[1].colours, {}, sources.unit,
                                              sources.metres_per_unit, K_picture);
                    });
    if (sources.report_pictures && values) {
      out.pictures[2] = HistogramPicture("distribution of H over the analysed points",
                                         sources.part_name + ": mean curvature H, " +
                                             std::to_string(out.H_per_m.count) + " points analysed",
                                         "H (1/m)", H, ok, H_range, ColourMap::kCoolWarm);
    }
  }
  writer.Flush();
  return out;
}

}  // namespace surfcap
