// What a job holds in memory, estimated from its point count, and the tile size a cap (--memory GB)
// leaves room for. The figures are peak resident memory (getrusage; MB = 10^6 bytes), measured with
// `surfcap analyze` and `surfcap curvature` (every output on, 2 threads) on WP2's exact cloud and mesh at
// 0.5 and 0.25 mm (250,000 and 10^6 points): a line through the two, rounded up by 2-5 % (the whole
// cloud's by 10 %: at 2.5 x 10^7 points `curvature --no-table` peaked at 10.35 GB, 409 B a point).
//
//   run                                        fixed     per point
//   a cloud, whole, curvature                  110 MB    420 B
//   a cloud, whole, analyze                    225 MB    700 B
//   a cloud in tiles, held whole, curvature     90 MB    345 B  (the input, the records, the outputs)
//   a cloud in tiles, held whole, analyze      190 MB    650 B
//   one tile's own structures and records                440 B per point it loads (core and halo)
//   a mesh (never tiled), curvature             95 MB    500 B per vertex
//   a mesh, analyze                            215 MB    720 B per vertex
//
// So tiles bound the search structures, not the records: at 10^6 points a cloud's `curvature` peaked at
// 488 MB whole and 452 MB in tiles of 50,000.
#pragma once

#include "geometry/analysis/tiled_analysis.h"

namespace surfcap {

/// The run whose memory is estimated.
struct MemoryJob {
  long long points = 0;
  bool mesh = false;   ///< A mesh is analysed whole (tiles are for point clouds).
  bool robot = false;  ///< Phase B too (`analyze`), not only Phase A (`curvature`).
};

/// Peak bytes of the job run whole.
double WholeRunBytes(const MemoryJob& job);

/// Peak bytes a tiled run holds for the whole cloud (input, records, outputs), its tiles aside.
double TiledRunHeldBytes(const MemoryJob& job);

/// What a tiled run (a mesh: the whole run) holds for each point, beyond its fixed part.
double HeldBytesPerPoint(const MemoryJob& job);
/// What the whole run holds for each point, beyond its fixed part.
double WholeBytesPerPoint(const MemoryJob& job);

/// Bytes of one tile's own search structures and records, for `loaded` points (core and halo).
double TileBytes(long long loaded);

/// Points a tile of `core` points loads with a halo of `halo_in_spacings` median spacings round it, on a
/// surface (points about one spacing apart in two dimensions): (sqrt(core) + 2 halo)^2.
double LoadedPoints(long long core, double halo_in_spacings);

/// The smallest tile a cap chooses: its halos (64 spacings) load 2.5 times the core, and smaller ones more.
constexpr long long kSmallestTilePoints = 50000;
/// Where a cap cannot be met (what is held whole exceeds it), the tiles' own structures add at most this
/// share to what is held (tiles of at least kSmallestTilePoints).
constexpr double kFallbackShare = 0.1;

struct MemoryPlan {
  long long tile_points = 0;  ///< 0: the whole cloud (or mesh) at once.
  double estimate_bytes = 0;  ///< The peak expected with that choice.
  bool within_cap = true;     ///< False: even the held data exceed the cap (the run goes on, warned).
};

/// The tile size for a cap of `cap_bytes` (> 0): the whole run where it fits (fastest), else the largest
/// tile (at least kSmallestTilePoints) whose own structures fit beside what is held whole, else tiles
/// adding kFallbackShare and within_cap false. A mesh, or a cloud of at most kSmallestTilePoints, is
/// planned whole.
MemoryPlan PlanMemory(double cap_bytes, const MemoryJob& job,
                      double halo_in_spacings = TiledAnalysisOptions().halo_in_spacings);

/// This process's peak resident memory so far, bytes (getrusage RUSAGE_SELF).
double PeakResidentBytes();
/// The largest peak of this process's finished children (the isolated file readers), bytes.
double PeakChildResidentBytes();
/// The machine's physical memory, bytes (0 if unknown).
double PhysicalMemoryBytes();

}  // namespace surfcap
