// Phase A of a point cloud in tiles: the cloud is split into boxes of whole pilot cubes balanced by point
// count, and each box (its core) is analysed with a halo of the points around it, keeping only the core's
// results. Every search a core point's result depends on (its neighbourhood, its pilots' ladders, its
// site's patch) checks that its ball lies inside the halo; a tile where one does not is analysed again
// with a halo as much wider as they reached beyond it. The values the whole cloud decides (the median
// spacing, the largest coordinate, the subsampled levels' sizes) are measured once and given to every
// tile. So the result is bit-identical to AnalyzeSurface on the whole cloud, for any tile size.
#pragma once

#include "geometry/analysis/surface_analysis.h"

namespace surfcap {

struct TiledAnalysisOptions {
  long long tile_points = 1 << 20;  ///< A tile's core holds at most about this many points (> 0); a pilot
                                    ///< cube (16 spacings) is never split, so a tile may hold more.
  /// The first halo's width, in median spacings. The defaults' searches reach up to about 65 (a pilot in
  /// a cube next to the core, 16 spacings out, climbs to patches of up to 33 spacings gathered on cubes of
  /// up to 16). On a noisy 10^6-point scan in tiles of 130,000 and 250,000 points, 64 redid no tile, 60
  /// and 56 one (a redo costs the tile again), 40 all. A tile whose searches leave the halo is redone
  /// with a halo as much wider as they went.
  double halo_in_spacings = 64;
};

struct TiledAnalysisStats {
  int tiles = 0;                      ///< Tiles analysed.
  int tiles_redone = 0;               ///< Tiles analysed again with a wider halo (a search left the first).
  long long core_points = 0;          ///< The finite points (each in one tile's core).
  long long loaded_points = 0;        ///< Points loaded over every tile's last run: cores and halos.
  long long largest_tile_points = 0;  ///< The most points one run loaded.
};

/// AnalyzeSurface on a point cloud (no faces), tile by tile; throws std::invalid_argument on a mesh or a
/// bad option. `progress` counts the cloud's points.
SurfaceAnalysis AnalyzeSurfaceInTiles(const SurfaceSamples& samples, const SurfaceAnalysisOptions& options,
                                      const TiledAnalysisOptions& tiling, const ProgressFn& progress = {},
                                      TiledAnalysisStats* stats = nullptr);

}  // namespace surfcap
