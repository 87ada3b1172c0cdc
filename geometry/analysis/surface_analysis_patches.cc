// Phase A, neighbourhoods and patches: which samples a point's fit uses (its mesh rings, the k
// nearest, all within a radius, or a selected patch gathered on a subsampled level) and the normal
// known before the fit. Reads the Setup; touches nothing else.

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "geometry/analysis/surface_analysis_impl.h"

namespace surfcap::analysis_internal {

namespace {

// Whether vertex w may join v's patch: on v's sheet, its normal within the patch's angle of v's.
bool JoinsPatch(const Setup& setup, int v, int w) {
  if (!setup.sheets) return true;
  const MeshSheets& sheets = *setup.sheets;
  return sheets.vertex_sheet[w] == sheets.vertex_sheet[v] &&
         sheets.vertex_normals[w].dot(sheets.vertex_normals[v]) >= setup.min_patch_normal_cos;
}

// A patch of radius r is gathered on the coarsest level that still puts 1.25 times the points per
// fit on a disc of radius r (its area per point measured when it was built).
const PointLevel& LevelFor(const Setup& setup, double radius_m, int points) {
  const double wanted = 1.25 * points;
  const PointLevel* level = &setup.levels[0];
  for (const PointLevel& l : setup.levels) {
    if (M_PI * radius_m * radius_m >= wanted * l.area_per_point_m2) level = &l;
  }
  return *level;
}

// Bits 0..9 of x spread to every third bit (bit i to bit 3 i).
std::uint32_t SpreadBits(std::uint32_t x) {
  x &= 0x3ff;
  x = (x | (x << 16)) & 0x030000ff;
  x = (x | (x << 8)) & 0x0300f00f;
  x = (x | (x << 4)) & 0x030c30c3;
  x = (x | (x << 2)) & 0x09249249;
  return x;
}

// The Morton (z-order) key of an offset within radius_m of a patch's centre, on 1,024 cells per axis
// across the patch: points near each other get keys near each other, whatever the search structure.
std::uint32_t MortonKey(const Eigen::Vector3d& offset_m, double radius_m) {
  auto cell = [radius_m](double x) {
    return static_cast<std::uint32_t>(std::clamp((x / radius_m + 1) * 512, 0.0, 1023.0));
  };
  return SpreadBits(cell(offset_m.x())) | SpreadBits(cell(offset_m.y())) << 1 |
         SpreadBits(cell(offset_m.z())) << 2;
}

}  // namespace

// The outward normal known before the fit: the mesh sheet's, the file's, or zero (none).
Eigen::Vector3d PriorNormal(const Setup& setup, int v) {
  if (setup.sheets) return setup.sheets->vertex_normals[v];
  const SurfaceSamples& samples = setup.samples;
  if (setup.has_file_normals && samples.normals[v].allFinite() && samples.normals[v].norm() > 0) {
    return samples.normals[v].normalized();
  }
  return Eigen::Vector3d::Zero();
}

// The side a fit at v is oriented towards: the known outward normal, else the viewpoint (clouds
// without normals, when given), else the approach direction.
Eigen::Vector3d OrientTowards(const Setup& setup, int v, const Eigen::Vector3d& prior_normal) {
  if (prior_normal.squaredNorm() > 0) return prior_normal;
  if (setup.options.use_viewpoint) return setup.options.viewpoint_m - setup.samples.positions_m[v];
  return setup.approach;
}

// The vertices the fit at v uses: within the radius, on the mesh rings, or the k nearest.
std::vector<int> Neighbourhood(const Setup& setup, int v, Scratch& s) {
  const auto t_start = Clock::now();
  const SurfaceAnalysisOptions& options = setup.options;
  const auto& sheets = setup.sheets;
  std::vector<int> ids;
  const int slot = setup.finite_slot[v];
  if (setup.radius_m > 0) {
    ids = setup.index->WithinRadius(slot, setup.radius_m, options.max_radius_points);
    for (int& id : ids) id = setup.finite_ids[id];
  } else if (sheets) {
    ids = MeshRingNeighbourhood(setup.samples, *sheets, v, options.neighbours, options.max_neighbours,
                                setup.min_patch_normal_cos, s.ring);
  } else {
    ids = setup.index->Nearest(slot, options.neighbours);
    for (int& id : ids) id = setup.finite_ids[id];
  }
  if (sheets && setup.radius_m > 0) {
    // Radius search on a mesh: keep only the vertex's own sheet (no wall leaks in).
    std::vector<int> kept{ids[0]};
    for (size_t i = 1; i < ids.size(); ++i) {
      if (sheets->vertex_sheet[ids[i]] == sheets->vertex_sheet[v]) kept.push_back(ids[i]);
    }
    ids.swap(kept);
  }
  s.neighbourhood_s += Since(t_start);
  return ids;
}

int SheetOf(const Setup& setup, int v) { return setup.sheets ? setup.sheets->vertex_sheet[v] : 0; }

// The vertices within radius_m of v that may join its patch, v first, evenly subsampled to the scale
// selection's points per fit: every k-th in the Morton order of their offsets from v (which keeps
// neighbours together, as the search tree's order did; ties by index), so that the patch depends on
// the points alone, not on the tree (a tile's tree is another).
std::vector<int> PatchAtRadius(const Setup& setup, int v, double radius_m, int points, Scratch& s) {
  const auto t_start = Clock::now();
  const PointLevel* level = &LevelFor(setup, radius_m, points);
  const auto& positions = setup.samples.positions_m;
  std::vector<std::pair<std::uint32_t, int>> found;
  for (int slot : level->index->AllWithinRadius(positions[v], radius_m)) {
    const int w = level->vertices[slot];
    if (w != v && JoinsPatch(setup, v, w))
      found.emplace_back(MortonKey(positions[w] - positions[v], radius_m), w);
  }
  std::sort(found.begin(), found.end());
  const size_t keep = std::min<size_t>(found.size(), points - 1);
  std::vector<int> ids{v};
  for (size_t j = 0; j < keep; ++j) ids.push_back(found[j * found.size() / keep].second);
  s.neighbourhood_s += Since(t_start);
  return ids;
}

}  // namespace surfcap::analysis_internal
