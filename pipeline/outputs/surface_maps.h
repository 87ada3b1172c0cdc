// The outputs of Phase A: NAME_curvature.ply (mean curvature H), NAME_gauss.ply (Gauss curvature K),
// NAME_surface_ellipses.ply (the surface velocity ellipses, paper Figs. 5-7), NAME_curvature.png and
// NAME_gauss.png.
#pragma once

#include <future>
#include <memory>
#include <string>

#include "pipeline/io/parallel_writer.h"
#include "pipeline/outputs/html_report.h"
#include "pipeline/outputs/top_view.h"
#include "pipeline/outputs/scalar_map.h"

namespace surfcap {

struct SurfaceMaps {
  Stats H_per_m, K_per_m2, k1_per_m, k2_per_m;  ///< Over the ok points.
  int glyph_points = 0;                         ///< Surface ellipses drawn.
  double surface_scale = 0;                     ///< Metres of ellipse per 1/m of curvature (as used).
  /// With sources.report_pictures: the curvature and Gauss pictures and H's histogram.
  std::vector<ReportPicture> pictures;
  /// With pictures: the surface rasterised along the view, which every map's picture shades (on a
  /// thread of its own while the maps are built and written; ready once WriteSurfaceMaps returns).
  std::shared_future<SurfaceView> view;
  /// The curvature and Gauss meshes, written: their storage, for the next maps to reuse.
  PlyMesh spare_meshes[2];
};

/// Builds and writes the surface maps through `writer` (files PREFIX_curvature.ply, ...); returns when
/// they are written.
SurfaceMaps WriteSurfaceMaps(ParallelWriter& writer, const MapSources& sources, const GlyphLayout& layout,
                             const std::string& prefix);

}  // namespace surfcap
