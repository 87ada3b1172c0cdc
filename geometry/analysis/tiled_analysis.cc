#include "geometry/analysis/tiled_analysis.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

#include "geometry/analysis/surface_analysis_impl.h"
#include "geometry/mesh/median_spacing.h"

namespace surfcap {
namespace {

using namespace analysis_internal;
using Cube = std::array<long long, 3>;

// A tile's core: the pilot cubes lo..hi (inclusive) on each axis, and the points in them (slots of
// the finite points, in input order).
struct Tile {
  Cube lo, hi;
  std::vector<int> points;
};

// The tight range of the cubes of `ids`.
Tile RangeOf(const std::vector<Cube>& cube, const std::vector<int>& ids) {
  Tile t{cube[ids[0]], cube[ids[0]], {}};
  for (int i : ids) {
    for (int a = 0; a < 3; ++a) {
      t.lo[a] = std::min(t.lo[a], cube[i][a]);
      t.hi[a] = std::max(t.hi[a], cube[i][a]);
    }
  }
  return t;
}

// Splits the points `ids` (of cubes `cube`) into tiles of at most max_points, halving each at the
// median cube along its widest axis until it fits or is one cube.
std::vector<Tile> SplitIntoTiles(const std::vector<Cube>& cube, std::vector<int> ids, long long max_points) {
  std::vector<Tile> tiles;
  std::vector<std::vector<int>> todo;
  todo.push_back(std::move(ids));
  while (!todo.empty()) {
    std::vector<int> part = std::move(todo.back());
    todo.pop_back();
    const Tile range = RangeOf(cube, part);
    int axis = 0;
    for (int a = 1; a < 3; ++a) {
      if (range.hi[a] - range.lo[a] > range.hi[axis] - range.lo[axis]) axis = a;
    }
    if (static_cast<long long>(part.size()) <= max_points || range.hi[axis] == range.lo[axis]) {
      tiles.push_back(range);
      std::sort(part.begin(), part.end());
      tiles.back().points = std::move(part);
      continue;
    }
    auto at = [&](int i) { return cube[i][axis]; };
    std::nth_element(part.begin(), part.begin() + part.size() / 2, part.end(),
                     [&](int a, int b) { return at(a) < at(b); });
    long long split = at(part[part.size() / 2]);
    if (split == range.lo[axis]) {  // at least half in the lowest cube: split just above it
      split = range.hi[axis];
      for (int i : part) {
        if (at(i) > range.lo[axis]) split = std::min(split, at(i));
      }
    }
    std::vector<int> low, high;
    for (int i : part) (at(i) < split ? low : high).push_back(i);
    todo.push_back(std::move(high));
    todo.push_back(std::move(low));
  }
  return tiles;
}

// How many distinct cubes `keys` holds at each of `levels` levels, the first level's and each next one's
// the halved indices of the one below (floor(c / 2)).
std::vector<long long> DistinctCubesPerLevel(std::vector<Cube> keys, size_t levels) {
  std::vector<long long> counts;
  for (size_t level = 0; level < levels; ++level) {
    if (level > 0) {
      for (Cube& k : keys) {
        for (long long& c : k) c = c >= 0 ? c / 2 : -((-c + 1) / 2);  // floor(c / 2)
      }
    }
    tbb::parallel_sort(keys.begin(), keys.end());
    keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
    counts.push_back(static_cast<long long>(keys.size()));
  }
  return counts;
}

// How many points each subsampled level of scale selection holds over the whole cloud: its non-empty
// cubes (a level keeps the first point of each). The cubes nest (a level's cell is twice the one
// below's, and halving a quotient is exact), so each level's cubes are the halved indices of the
// level below's: only the first level looks at the points. The first level's cubes are packed 21 bits an
// axis into one integer, offset by the lowest cube rounded down to a multiple of 2^levels (so that
// halving commutes with the offset): sorting 8-byte keys instead of 24-byte ones (on WP2's 10^6-point
// cloud, 0.2 s of a 250,000-point tiled run's 0.56 s of tiling overhead, one thread, was these sorts). A
// cloud wider than 2^21 cubes (outliers far off) takes the unpacked keys.
std::vector<long long> LevelPointCounts(const std::vector<Eigen::Vector3d>& points_m,
                                        const SurfaceAnalysisOptions& options, double spacing_m) {
  const std::vector<double> cells = LevelCellSizes(options, spacing_m);
  if (cells.empty() || points_m.empty()) return {};
  const auto cube_of = [&](size_t i) {
    const CellKey k = CellOf(points_m[i], cells[0], 0);
    return Cube{k.x, k.y, k.z};
  };
  Cube low = cube_of(0), high = low;
  for (size_t i = 0; i < points_m.size(); ++i) {
    const Cube k = cube_of(i);
    for (int a = 0; a < 3; ++a) low[a] = std::min(low[a], k[a]), high[a] = std::max(high[a], k[a]);
  }
  constexpr long long kAxis = 1LL << 21;
  const long long align = 1LL << cells.size();
  bool fits = true;
  for (int a = 0; a < 3; ++a) {
    low[a] =
        (low[a] >= 0 ? low[a] / align : -((-low[a] + align - 1) / align)) * align;  // floor to a multiple
    fits &= high[a] - low[a] < kAxis;
  }
  if (!fits) {
    std::vector<Cube> keys(points_m.size());
    for (size_t i = 0; i < keys.size(); ++i) keys[i] = cube_of(i);
    return DistinctCubesPerLevel(std::move(keys), cells.size());
  }
  std::vector<std::uint64_t> packed(points_m.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, packed.size(), 65536),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i != r.end(); ++i) {
                        const Cube k = cube_of(i);
                        packed[i] = std::uint64_t(k[0] - low[0]) << 42 | std::uint64_t(k[1] - low[1]) << 21 |
                                    std::uint64_t(k[2] - low[2]);
                      }
                    });
  std::vector<long long> counts;
  constexpr std::uint64_t kField = kAxis - 1;
  for (size_t level = 0; level < cells.size(); ++level) {
    if (level > 0) {
      for (std::uint64_t& k : packed) {
        k = ((k >> 42 & kField) >> 1) << 42 | ((k >> 21 & kField) >> 1) << 21 | (k & kField) >> 1;
      }
    }
    tbb::parallel_sort(packed.begin(), packed.end());
    packed.erase(std::unique(packed.begin(), packed.end()), packed.end());
    counts.push_back(static_cast<long long>(packed.size()));
  }
  return counts;
}

// The whole cloud's values every tile is given, and its finite points: the input's own when every point is
// finite (the usual cloud: no copy of 24 bytes a point), else a copy of the finite ones.
struct Whole {
  std::vector<int> finite_ids;
  const std::vector<Eigen::Vector3d>* input = nullptr;  // the input's positions
  std::vector<Eigen::Vector3d> finite_copy;             // where some are not finite
  const std::vector<Eigen::Vector3d>& finite_points() const {
    return finite_ids.size() < input->size() ? finite_copy : *input;
  }
  Eigen::AlignedBox3d bounds_m;
  TileContext context;  // core and box left empty
};

Whole MeasureWhole(const SurfaceSamples& samples, const SurfaceAnalysisOptions& options) {
  Whole whole;
  whole.finite_ids.reserve(samples.positions_m.size());
  for (int v = 0; v < samples.VertexCount(); ++v) {
    if (!samples.positions_m[v].allFinite()) continue;
    whole.finite_ids.push_back(v);
    whole.bounds_m.extend(samples.positions_m[v]);
  }
  whole.input = &samples.positions_m;
  if (whole.finite_ids.size() < samples.positions_m.size()) {
    whole.finite_copy.reserve(whole.finite_ids.size());
    for (int v : whole.finite_ids) whole.finite_copy.push_back(samples.positions_m[v]);
  }
  TileContext& c = whole.context;
  c.finite_point_count = static_cast<long long>(whole.finite_ids.size());
  c.coordinate_precision_m = CoordinatePrecision(samples);
  if (!whole.finite_ids.empty()) c.median_spacing_m = MedianSpacingBySort(whole.finite_points());
  if (c.median_spacing_m > 0)
    c.level_point_counts = LevelPointCounts(whole.finite_points(), options, c.median_spacing_m);
  return whole;
}

// The samples of the finite points inside `box_m` (in input order), and their input indices.
SurfaceSamples TileSamples(const SurfaceSamples& samples, const Whole& whole,
                           const Eigen::AlignedBox3d& box_m, std::vector<int>& ids) {
  SurfaceSamples tile;
  tile.coordinate_precision_m = samples.coordinate_precision_m;
  const bool normals = samples.normals.size() == samples.positions_m.size() && !samples.normals.empty();
  ids.clear();
  for (size_t i = 0; i < whole.finite_ids.size(); ++i) {
    if (!box_m.contains(whole.finite_points()[i])) continue;
    const int v = whole.finite_ids[i];
    ids.push_back(v);
    tile.positions_m.push_back(samples.positions_m[v]);
    if (normals) tile.normals.push_back(samples.normals[v]);
  }
  return tile;
}

// What one process's tiles add to the summary (plain data: exchanged between processes as bytes).
struct TileCounts {
  int tiles = 0, tiles_redone = 0, pilots = 0, sites = 0;
  long long core_points = 0, loaded_points = 0, largest_tile_points = 0;
};

// Tile t analysed with a halo that its searches stay in (widened until they do, or it holds every
// point); returns its core points' records, in the order of t.points.
std::vector<SurfacePoint> AnalyseTile(const SurfaceSamples& samples, const Whole& whole, const Tile& t,
                                      double cube_m, const SurfaceAnalysisOptions& options,
                                      const TiledAnalysisOptions& tiling, TileCounts& counts) {
  const double spacing_m = whole.context.median_spacing_m, infinity = std::numeric_limits<double>::infinity();
  const Eigen::Vector3d core_low =
      cube_m * Eigen::Vector3d(double(t.lo[0]), double(t.lo[1]), double(t.lo[2]));
  const Eigen::Vector3d core_high =
      cube_m * Eigen::Vector3d(double(t.hi[0] + 1), double(t.hi[1] + 1), double(t.hi[2] + 1));
  std::vector<int> ids;
  // A tile whose searches left the halo is redone with a halo wider by how far they went, plus a pilot
  // cube (the levels' boxes are cut to whole cubes, and the searches may go on further once they have
  // their points), and at least by a quarter.
  for (double halo_m = tiling.halo_in_spacings * spacing_m, reach_m = 0;;
       halo_m = std::max(1.25 * halo_m, halo_m + reach_m + cube_m)) {
    const Eigen::AlignedBox3d box(core_low - Eigen::Vector3d::Constant(halo_m),
                                  core_high + Eigen::Vector3d::Constant(halo_m));
    const bool everything = box.contains(whole.bounds_m);
    TileContext context = whole.context;
    context.complete_box_m = everything ? Eigen::AlignedBox3d(Eigen::Vector3d::Constant(-infinity),
                                                              Eigen::Vector3d::Constant(infinity))
                                        : box;
    const SurfaceSamples tile_samples = TileSamples(samples, whole, box, ids);
    context.core.assign(ids.size(), 0);
    size_t marked = 0;
    for (size_t i = 0; i < ids.size() && marked < t.points.size(); ++i) {
      if (ids[i] == whole.finite_ids[t.points[marked]]) context.core[i] = 1, ++marked;  // both in input order
    }
    if (marked != t.points.size()) throw std::logic_error("a tile's halo does not hold its core");
    SurfaceAnalysisOptions tile_options = options;
    tile_options.tile = &context;
    tile_options.share = {};  // the processes share tiles, not a tile's points
    const SurfaceAnalysis part = AnalyzeSurface(tile_samples, tile_options);
    if (part.incomplete_queries > 0 && !everything) {
      ++counts.tiles_redone;
      reach_m = part.incomplete_reach_m;
      continue;
    }
    std::vector<SurfacePoint> records;
    records.reserve(t.points.size());
    for (size_t i = 0; i < ids.size(); ++i) {
      if (context.core[i]) records.push_back(part.points[i]);
    }
    ++counts.tiles;
    counts.pilots += part.scale_pilot_count;
    counts.sites += part.scale_shared_jet_count;
    counts.core_points += static_cast<long long>(t.points.size());
    counts.loaded_points += static_cast<long long>(ids.size());
    counts.largest_tile_points = std::max<long long>(counts.largest_tile_points, ids.size());
    return records;
  }
}

// Each tile's estimated cost: the points its first halo loads, counted on whole pilot cubes (the cubes
// within `halo_cubes` of its core's). A tile's time follows the points it loads more than its core:
// on WP2's 10^6-point cloud in 250,000-point tiles, 0.20 s for 122,000 core points loading 174,000,
// 0.32 s for 128,000 loading 218,000.
std::vector<long long> TileCosts(const std::vector<Tile>& tiles, const std::vector<Cube>& cube,
                                 long long halo_cubes) {
  // Each non-empty cube and its points, gathered tile by tile (a cube lies in one tile's core).
  std::vector<std::vector<std::pair<Cube, long long>>> per_tile(tiles.size());
  tbb::parallel_for(size_t(0), tiles.size(), [&](size_t i) {
    std::vector<Cube> cubes;
    cubes.reserve(tiles[i].points.size());
    for (int p : tiles[i].points) cubes.push_back(cube[p]);
    std::sort(cubes.begin(), cubes.end());
    for (const Cube& c : cubes) {
      if (per_tile[i].empty() || per_tile[i].back().first != c) per_tile[i].push_back({c, 0});
      ++per_tile[i].back().second;
    }
  });
  std::vector<std::pair<Cube, long long>> counts;
  for (const auto& t : per_tile) counts.insert(counts.end(), t.begin(), t.end());
  std::vector<long long> cost(tiles.size(), 0);
  tbb::parallel_for(size_t(0), tiles.size(), [&](size_t i) {
    for (const auto& [c, n] : counts) {
      bool inside = true;
      for (int a = 0; a < 3; ++a)
        inside &= c[a] >= tiles[i].lo[a] - halo_cubes && c[a] <= tiles[i].hi[a] + halo_cubes;
      if (inside) cost[i] += n;
    }
  });
  return cost;
}

// The tiles each process analyses, in increasing order, balanced by estimated cost: the costliest tile
// first, each to the process with the least so far (a tile's cost is not its core's size: halos differ).
std::vector<std::vector<size_t>> TilesPerProcess(const std::vector<long long>& cost, int parts) {
  std::vector<size_t> order(cost.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return cost[a] > cost[b]; });
  std::vector<std::vector<size_t>> mine(parts);
  std::vector<long long> load(parts, 0);
  for (size_t i : order) {
    const int r = static_cast<int>(std::min_element(load.begin(), load.end()) - load.begin());
    mine[r].push_back(i);
    load[r] += cost[i];
  }
  for (std::vector<size_t>& m : mine) std::sort(m.begin(), m.end());
  return mine;
}

// The vertex each slot of the processes' shared records goes to: process r's block (slots r * block on)
// holds its tiles' core points in order; the padding after them, and the slots up to `total`, take the
// vertices no tile holds (the non-finite ones) and then nv, nv + 1, ... (dropped afterwards): a
// permutation of [0, total).
std::vector<int> SlotVertices(const std::vector<Tile>& tiles, const std::vector<std::vector<size_t>>& mine_of,
                              long long block, const Whole& whole, size_t total) {
  std::vector<int> target(total, -1);
  std::vector<char> taken(total, 0);
  for (size_t r = 0; r < mine_of.size(); ++r) {
    size_t at = static_cast<size_t>(block) * r;
    for (size_t i : mine_of[r]) {
      for (int k : tiles[i].points) taken[target[at++] = whole.finite_ids[k]] = 1;
    }
  }
  size_t next = 0;
  for (int& t : target) {
    if (t >= 0) continue;
    while (taken[next]) ++next;
    taken[next] = 1;
    t = static_cast<int>(next);
  }
  return target;
}

// Moves the record in slot s to slot target[s], for every s, in place: each cycle of the permutation is
// followed once, carrying one record (a second array of records would cost 168 bytes a point more).
void PermuteInPlace(ParallelTouchVector<SurfacePoint>& points, const std::vector<int>& target) {
  std::vector<char> done(target.size(), 0);
  for (size_t s = 0; s < target.size(); ++s) {
    if (done[s]) continue;
    done[s] = 1;
    SurfacePoint carried = points[s];
    for (size_t j = static_cast<size_t>(target[s]); j != s; j = static_cast<size_t>(target[j])) {
      std::swap(carried, points[j]);
      done[j] = 1;
    }
    points[s] = carried;
  }
}

}  // namespace

SurfaceAnalysis AnalyzeSurfaceInTiles(const SurfaceSamples& samples, const SurfaceAnalysisOptions& options,
                                      const TiledAnalysisOptions& tiling, const ProgressFn& progress,
                                      TiledAnalysisStats* stats) {
  options.Check();
  if (samples.IsMesh()) throw std::invalid_argument("tiles are for point clouds; a mesh is analysed whole");
  if (!(tiling.tile_points > 0)) throw std::invalid_argument("tile points must be > 0");
  if (!(tiling.halo_in_spacings > 0) || !std::isfinite(tiling.halo_in_spacings))
    throw std::invalid_argument("the halo must be > 0 spacings");
  const Whole whole = MeasureWhole(samples, options);
  const double spacing_m = whole.context.median_spacing_m;
  if (!(spacing_m > 0)) return AnalyzeSurface(samples, options, progress);  // nothing to tile

  const double cube_m = options.pilot_cell_in_spacings * spacing_m;  // as scale selection's pilots
  std::vector<Cube> cube(whole.finite_ids.size());
  std::vector<int> all(cube.size());
  for (size_t i = 0; i < cube.size(); ++i) {
    const CellKey k = CellOf(whole.finite_points()[i], cube_m, 0);
    cube[i] = {k.x, k.y, k.z};
    all[i] = static_cast<int>(i);
  }
  const std::vector<Tile> tiles = SplitIntoTiles(cube, std::move(all), tiling.tile_points);

  // Shared between processes, each fills its block of the records with its tiles' (blocks of equal size,
  // padded) and its TileCounts, and the shares give every process all of them, then moved to their
  // vertices. Alone, each tile's records go straight to their vertices.
  const bool shared = static_cast<bool>(options.share.run);
  const int parts = shared ? std::max(1, options.share.parts) : 1;
  const auto halo_cubes =
      static_cast<long long>(std::ceil(tiling.halo_in_spacings / options.pilot_cell_in_spacings));
  const std::vector<std::vector<size_t>> mine_of = TilesPerProcess(
      parts > 1 ? TileCosts(tiles, cube, halo_cubes) : std::vector<long long>(tiles.size(), 0), parts);
  long long block = 1;
  for (const std::vector<size_t>& m : mine_of) {
    long long points = 0;
    for (size_t i : m) points += static_cast<long long>(tiles[i].points.size());
    block = std::max(block, points);
  }
  SurfaceAnalysis out;
  const int nv = samples.VertexCount();
  const size_t slots = shared ? static_cast<size_t>(block) * parts : 0;
  out.points.resize(std::max<size_t>(nv, slots));
  std::vector<TileCounts> counts(parts);
  std::vector<TileCounts> own(parts);  // a process fills its own entry only
  ShareItems(options.share, out.points.data(), long(slots), [&](long begin, long) {
    const int r = static_cast<int>(begin / block);
    long done = 0;
    for (size_t i : mine_of[r]) {
      const std::vector<SurfacePoint> records =
          AnalyseTile(samples, whole, tiles[i], cube_m, options, tiling, own[r]);
      for (size_t k = 0; k < records.size(); ++k) {
        out.points[shared ? begin + done + k : whole.finite_ids[tiles[i].points[k]]] = records[k];
      }
      done += static_cast<long>(tiles[i].points.size());
      if (progress) progress(done, long(block));
    }
  });
  ShareItems(options.share, counts.data(), long(parts),
             [&](long begin, long) { counts[begin] = own[begin]; });
  if (shared) PermuteInPlace(out.points, SlotVertices(tiles, mine_of, block, whole, out.points.size()));
  out.points.resize(nv);
  for (int v = 0; v < nv; ++v) {
    if (samples.positions_m[v].allFinite()) continue;
    out.points[v] = SurfacePoint{};
    out.points[v].frame.position_m = samples.positions_m[v];
    out.points[v].status = SurfaceStatus::kNonFiniteInput;
  }

  TiledAnalysisStats counted;
  for (int r = 0; r < parts; ++r) {
    const TileCounts& c = counts[r];
    out.scale_pilot_count += c.pilots;
    out.scale_shared_jet_count += c.sites;
    counted.tiles += c.tiles;
    counted.tiles_redone += c.tiles_redone;
    counted.core_points += c.core_points;
    counted.loaded_points += c.loaded_points;
    counted.largest_tile_points = std::max(counted.largest_tile_points, c.largest_tile_points);
  }
  out.median_spacing_m = spacing_m;
  out.radius_m = options.radius_m > 0 ? options.radius_m : options.radius_in_spacings * spacing_m;
  out.primitive_tolerance_m = PrimitiveTolerance(samples, whole.context.coordinate_precision_m);
  SummarisePoints(out);
  if (stats) *stats = counted;
  return out;
}

}  // namespace surfcap
