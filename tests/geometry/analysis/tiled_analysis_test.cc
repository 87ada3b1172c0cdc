// Tiled Phase A against the whole cloud's: every point's record and the summary bit-identical, for
// tiles from a few pilot cubes to a quarter of the cloud, with the defaults (scale selection) and the
// scan preset, on clouds with and without normals, with outliers and NaN points, and with a halo too
// narrow for the searches (those tiles are redone).
#include "geometry/analysis/tiled_analysis.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "tests/geometry/simulated_processes.h"

namespace surfcap {
namespace {

// A wavy sheet z = a sin(20 x) cos(15 y) over 0.1 x 0.1 m (bent to stand upright when `upright`), its
// grid of `spacing_m` jittered by 0.2 spacings, with normal noise of `noise_m` in height.
SurfaceSamples WavyCloud(double spacing_m, double noise_m, bool normals, bool upright, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.2 * spacing_m, 0.2 * spacing_m);
  std::normal_distribution<double> noise(0, noise_m > 0 ? noise_m : 1);
  SurfaceSamples cloud;
  const int n = static_cast<int>(0.1 / spacing_m);
  const double a = 0.004;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = i * spacing_m + jitter(rng), y = j * spacing_m + jitter(rng);
      const double z = a * std::sin(20 * x) * std::cos(15 * y) + (noise_m > 0 ? noise(rng) : 0.0);
      Eigen::Vector3d p(x, y, z);
      Eigen::Vector3d normal = Eigen::Vector3d(-20 * a * std::cos(20 * x) * std::cos(15 * y),
                                               15 * a * std::sin(20 * x) * std::sin(15 * y), 1)
                                   .normalized();
      if (upright) {  // the sheet in the x-z plane, facing -y
        p = Eigen::Vector3d(x, -z, y);
        normal = Eigen::Vector3d(normal.x(), -normal.z(), normal.y());
      }
      cloud.positions_m.push_back(p.cast<float>().cast<double>());  // as a float32 file holds them
      if (normals) cloud.normals.push_back(normal);
    }
  }
  return cloud;
}

bool SameBits(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::memcmp(a.data(), b.data(), sizeof(double) * 3) == 0;  // NaN positions too
}

// The fields of two records that differ, by name ("" where none does).
std::string Difference(const SurfacePoint& a, const SurfacePoint& b) {
  const MongeFrame &f = a.frame, &g = b.frame;
  if (a.status != b.status) return "status";
  if (!SameBits(f.position_m, g.position_m)) return "position";
  if (f.normal != g.normal || f.d1 != g.d1 || f.d2 != g.d2) return "frame";
  if (f.k1_per_m != g.k1_per_m || f.k2_per_m != g.k2_per_m) return "curvatures";
  if (f.mean_curvature_per_m != g.mean_curvature_per_m ||
      f.gauss_curvature_per_m2 != g.gauss_curvature_per_m2)
    return "H or K";
  if (a.fit_condition != b.fit_condition || a.pca_ratio != b.pca_ratio) return "fit's condition";
  if (a.neighbour_count != b.neighbour_count || a.fit_degree != b.fit_degree) return "neighbourhood";
  if (a.dropped_directions != b.dropped_directions || a.on_primitive != b.on_primitive) return "fit's kind";
  if (a.residual_rms_m != b.residual_rms_m) return "residual";
  if (a.patch_radius_m != b.patch_radius_m) return "patch radius";
  return "";
}

void ExpectIdentical(const SurfaceAnalysis& whole, const SurfaceAnalysis& tiled) {
  ASSERT_EQ(whole.points.size(), tiled.points.size());
  int differing = 0;
  std::string first;
  for (size_t v = 0; v < whole.points.size(); ++v) {
    const std::string d = Difference(whole.points[v], tiled.points[v]);
    if (d.empty()) continue;
    if (differing++ == 0) first = "point " + std::to_string(v) + ": " + d;
  }
  EXPECT_EQ(differing, 0) << "first: " << first;
  EXPECT_EQ(whole.status_counts, tiled.status_counts);
  EXPECT_EQ(whole.median_spacing_m, tiled.median_spacing_m);
  EXPECT_EQ(whole.radius_m, tiled.radius_m);
  EXPECT_EQ(whole.median_residual_rms_m, tiled.median_residual_rms_m);
  EXPECT_EQ(whole.scale_pilot_count, tiled.scale_pilot_count);
  EXPECT_EQ(whole.scale_shared_jet_count, tiled.scale_shared_jet_count);
  EXPECT_EQ(whole.scale_selected_count, tiled.scale_selected_count);
  EXPECT_EQ(whole.selected_radius_median_m, tiled.selected_radius_median_m);
  EXPECT_EQ(whole.selected_radius_p95_m, tiled.selected_radius_p95_m);
  EXPECT_EQ(whole.primitive_tolerance_m, tiled.primitive_tolerance_m);
}

struct Case {
  const char* name;
  double noise_in_spacings;
  bool normals, upright, scan_preset;
};

class TiledAnalysis : public testing::TestWithParam<Case> {};

TEST_P(TiledAnalysis, EqualsTheWholeCloudsForAnyTileSize) {
  const Case& c = GetParam();
  const double spacing_m = c.scan_preset ? 0.001 : 0.0005;  // the preset's radius patches cost more
  const SurfaceSamples cloud = WavyCloud(spacing_m, c.noise_in_spacings * spacing_m, c.normals, c.upright, 7);
  SurfaceAnalysisOptions options;
  if (c.scan_preset) options = ScanPreset(options);
  if (c.upright) options.selection = Selection::kAll;  // it faces -y, outside the approach cone about +z
  const SurfaceAnalysis whole = AnalyzeSurface(cloud, options);
  ASSERT_GT(whole.status_counts[0], cloud.VertexCount() * 9 / 10);
  if (!c.scan_preset && c.noise_in_spacings > 0)
    EXPECT_GT(whole.scale_selected_count, cloud.VertexCount() / 2);
  const long long n = cloud.VertexCount();
  for (long long tile_points : {n / 24, n / 4}) {  // from a few pilot cubes to a quarter of the cloud
    SCOPED_TRACE("tile points " + std::to_string(tile_points));
    TiledAnalysisOptions tiling;
    tiling.tile_points = tile_points;
    TiledAnalysisStats stats;
    const SurfaceAnalysis tiled = AnalyzeSurfaceInTiles(cloud, options, tiling, {}, &stats);
    ExpectIdentical(whole, tiled);
    EXPECT_GE(stats.tiles, cloud.VertexCount() / tile_points);
    EXPECT_EQ(stats.core_points, cloud.VertexCount());
    EXPECT_GT(stats.loaded_points, stats.core_points);
  }
}

INSTANTIATE_TEST_SUITE_P(Clouds, TiledAnalysis,
                         testing::Values(Case{"noisy", 0.05, false, false, false},
                                         Case{"exact_with_normals", 0, true, false, false},
                                         Case{"upright_with_normals", 0.05, true, true, false},
                                         Case{"scan_preset", 0.1, false, false, true}),
                         [](const testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.name);
                         });

// Outliers far off the sheet (their k nearest reach across the cloud), NaN points, and a halo of 5
// spacings, too narrow for the ladders: the tiles whose searches leave it are redone, and the result is
// still the whole cloud's.
TEST(TiledAnalysis, OutliersNanAndANarrowHaloAreRedoneToTheSameResult) {
  SurfaceSamples cloud = WavyCloud(0.0005, 0.05 * 0.0005, false, false, 11);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  cloud.positions_m[100] = Eigen::Vector3d(nan, 0, 0);
  cloud.positions_m.push_back(Eigen::Vector3d(0.05, 0.05, 0.03));
  cloud.positions_m.push_back(Eigen::Vector3d(0.2, -0.1, 0.0));
  cloud.positions_m.push_back(Eigen::Vector3d(0.02, 0.07, nan));
  const SurfaceAnalysis whole = AnalyzeSurface(cloud, SurfaceAnalysisOptions{});
  EXPECT_EQ(whole.status_counts[static_cast<int>(SurfaceStatus::kNonFiniteInput)], 2);
  for (double halo : {80.0, 5.0}) {
    SCOPED_TRACE("halo " + std::to_string(halo));
    TiledAnalysisOptions tiling;
    tiling.tile_points = 5000;
    tiling.halo_in_spacings = halo;
    TiledAnalysisStats stats;
    const SurfaceAnalysis tiled = AnalyzeSurfaceInTiles(cloud, SurfaceAnalysisOptions{}, tiling, {}, &stats);
    ExpectIdentical(whole, tiled);
    EXPECT_GT(stats.tiles_redone, 0);  // the outliers' tiles at least
  }
}

// A point kilometres off (a stray return): the cloud spans more than 2^21 of the levels' cubes, which the
// whole cloud's level counts then take unpacked; the result is still the whole cloud's.
TEST(TiledAnalysis, AFarStrayPointGivesTheWholeCloudsResult) {
  SurfaceSamples cloud = WavyCloud(0.0005, 0.05 * 0.0005, false, false, 13);
  cloud.positions_m.push_back(Eigen::Vector3d(3000, 0, 0));
  const SurfaceAnalysis whole = AnalyzeSurface(cloud, SurfaceAnalysisOptions{});
  EXPECT_GT(whole.status_counts[static_cast<int>(SurfaceStatus::kOk)], cloud.VertexCount() / 2);
  TiledAnalysisOptions tiling;
  tiling.tile_points = cloud.VertexCount() / 8;
  ExpectIdentical(whole, AnalyzeSurfaceInTiles(cloud, SurfaceAnalysisOptions{}, tiling));
}

// Tiles shared between processes (simulated in one, as under mpirun), each taking the tiles that balance
// their estimated costs, their records moved to their vertices in place: the whole cloud's result, for 2,
// 3 and 5 processes, with NaN points among them (which no tile holds).
TEST(TiledAnalysis, TilesSharedBetweenProcessesGiveTheWholeCloudsResult) {
  SurfaceSamples cloud = WavyCloud(0.0005, 0.05 * 0.0005, false, false, 5);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int v : {0, 777, cloud.VertexCount() - 1}) cloud.positions_m[v].y() = nan;
  const SurfaceAnalysis whole = AnalyzeSurface(cloud, SurfaceAnalysisOptions{});
  TiledAnalysisOptions tiling;
  tiling.tile_points = cloud.VertexCount() / 24;
  TiledAnalysisStats alone;
  AnalyzeSurfaceInTiles(cloud, SurfaceAnalysisOptions{}, tiling, {}, &alone);
  for (int parts : {2, 3, 5}) {
    SCOPED_TRACE(std::to_string(parts) + " processes");
    SurfaceAnalysisOptions options;
    options.share = test::SimulatedProcesses(parts);
    TiledAnalysisStats stats;
    ExpectIdentical(whole, AnalyzeSurfaceInTiles(cloud, options, tiling, {}, &stats));
    EXPECT_EQ(stats.tiles, alone.tiles);
    EXPECT_EQ(stats.core_points, cloud.VertexCount() - 3);  // the finite points
    EXPECT_EQ(stats.loaded_points, alone.loaded_points);
  }
}

TEST(TiledAnalysis, RefusesAMeshAndBadOptions) {
  SurfaceSamples mesh = WavyCloud(0.01, 0, false, false, 1);
  mesh.faces.push_back({0, 1, 10});
  EXPECT_THROW(AnalyzeSurfaceInTiles(mesh, SurfaceAnalysisOptions{}, TiledAnalysisOptions{}),
               std::invalid_argument);
  const SurfaceSamples cloud = WavyCloud(0.01, 0, false, false, 1);
  TiledAnalysisOptions bad;
  bad.tile_points = 0;
  EXPECT_THROW(AnalyzeSurfaceInTiles(cloud, SurfaceAnalysisOptions{}, bad), std::invalid_argument);
  bad = TiledAnalysisOptions{};
  bad.halo_in_spacings = -1;
  EXPECT_THROW(AnalyzeSurfaceInTiles(cloud, SurfaceAnalysisOptions{}, bad), std::invalid_argument);
}

}  // namespace
}  // namespace surfcap
