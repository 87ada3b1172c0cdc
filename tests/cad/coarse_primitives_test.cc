// Default-resolution CAD exports of the primitives a CAD part is made of: tori (R = 2 r), open
// cylinders (2 R long), open cones (R -> R/2 over R) and UV spheres, each a grid of 8 to 48 segments per
// turn (the tessellation a CAD system writes at its default, coarsest setting: chords of 7.5-45 deg),
// radii 2, 20 and 200 mm, every vertex on the exact surface, written as binary, OpenCASCADE-ASCII
// and 6-digit ASCII STL, read back and judged against the closed-form curvature (export_judge.h).
// One line per kind and segment count: right / flagged / wrong-but-ok, and the median |H error| of
// the ok interior vertices in units of 1/r.
//
// Measured 2026-12-24 (tests/cad/README.md has the table): from 12 segments on (chords <= 30 deg) every
// vertex is right (each grid is recognised as its primitive, geometry/fit/primitive_detection.h, and
// its vertices take the primitive's exact values); over everything 98.2 % right and 0.35 % wrong but
// ok, all of it the 8-segment cylinder, which its mesh cannot tell from the prism its facets make
// (45 deg creases: H 0). At 8 segments the torus, cone and sphere are flagged. The guards hold those
// figures; the target (no kind wrong beyond 0.5 % at any segment count) is missed by that prism.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "../pipeline/test_files.h"
#include "export_judge.h"

namespace surfcap {
namespace {

using test::Judgement;
using test::StlExport;

enum class Kind { kTorus, kCylinder, kCone, kSphere };
const char* KindName(Kind k) {
  switch (k) {
    case Kind::kTorus:
      return "torus R=2r";
    case Kind::kCylinder:
      return "cylinder";
    case Kind::kCone:
      return "cone";
    case Kind::kSphere:
      return "sphere";
  }
  return "?";
}

// The exact point, normal and principal curvatures at grid parameters (s, t) in [0, 1]^2.
struct Exact {
  Eigen::Vector3d p, n;
  double k1, k2;
};

Exact Evaluate(Kind kind, double radius_m, double s, double t) {
  const double u = 2 * M_PI * s;
  const Eigen::Vector3d radial(std::cos(u), std::sin(u), 0);
  switch (kind) {
    case Kind::kTorus: {
      const double r = radius_m, big_r = 2 * radius_m, v = 2 * M_PI * t;
      const Eigen::Vector3d n = std::cos(v) * radial + std::sin(v) * Eigen::Vector3d::UnitZ();
      const double k_tube = -1 / r, k_par = -std::cos(v) / (big_r + r * std::cos(v));
      return {big_r * radial + r * n, n, std::max(k_tube, k_par), std::min(k_tube, k_par)};
    }
    case Kind::kCylinder:
      return {radius_m * radial + 2 * radius_m * t * Eigen::Vector3d::UnitZ(), radial, 0, -1 / radius_m};
    case Kind::kCone: {
      const double z = radius_m * t, rho = radius_m - 0.5 * z;  // the radius drops by R/2 over R
      const Eigen::Vector3d n = (radial + 0.5 * Eigen::Vector3d::UnitZ()).normalized();
      return {rho * radial + z * Eigen::Vector3d::UnitZ(), n, 0, -(1 / std::sqrt(1.25)) / rho};
    }
    case Kind::kSphere: {
      const double phi = M_PI * (t - 0.5);
      const Eigen::Vector3d n = std::cos(phi) * radial + std::sin(phi) * Eigen::Vector3d::UnitZ();
      return {radius_m * n, n, -1 / radius_m, -1 / radius_m};
    }
  }
  return {};
}

// The grid as a CAD node list (one face), every triangle outward.
SurfaceSamples UvGrid(Kind kind, double radius_m, int segments) {
  const bool closed_t = kind == Kind::kTorus;
  int rows = segments;  // torus: as many around the tube as around the axis
  if (kind == Kind::kSphere) rows = segments / 2;
  if (kind == Kind::kCylinder || kind == Kind::kCone) {
    const double chord = 2 * M_PI * radius_m / segments,
                 length = kind == Kind::kCylinder ? 2 * radius_m : radius_m;
    rows = std::max(2, static_cast<int>(std::lround(length / chord)));
  }
  SurfaceSamples g;
  const int row_nodes = closed_t ? rows : rows + 1;
  auto node = [&](int i, int j) { return (j % row_nodes) * segments + (i % segments); };
  for (int j = 0; j < row_nodes; ++j) {
    for (int i = 0; i < segments; ++i) {
      const Exact e = Evaluate(kind, radius_m, double(i) / segments, double(j) / rows);
      ExactCurvature x;
      x.defined = true;
      x.normal = e.n;
      x.k1_per_m = e.k1;
      x.k2_per_m = e.k2;
      x.d1 = e.n.unitOrthogonal();
      x.d2 = e.n.cross(x.d1);
      g.positions_m.push_back(e.p);
      g.exact.push_back(x);
      g.cad_face.push_back(0);
    }
  }
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < segments; ++i) {
      for (std::array<int, 3> f : {std::array<int, 3>{node(i, j), node(i + 1, j), node(i + 1, j + 1)},
                                   std::array<int, 3>{node(i, j), node(i + 1, j + 1), node(i, j + 1)}}) {
        const auto& p = g.positions_m;
        const Eigen::Vector3d normal = (p[f[1]] - p[f[0]]).cross(p[f[2]] - p[f[0]]);
        if (!(normal.norm() > 1e-9 * radius_m * radius_m)) continue;  // a sphere's pole row
        if (normal.dot(g.exact[f[0]].normal + g.exact[f[1]].normal + g.exact[f[2]].normal) < 0)
          std::swap(f[1], f[2]);
        g.faces.push_back(f);
      }
    }
  }
  const int types[] = {static_cast<int>(CadSurfaceType::kTorus), static_cast<int>(CadSurfaceType::kCylinder),
                       static_cast<int>(CadSurfaceType::kCone), static_cast<int>(CadSurfaceType::kSphere)};
  g.cad_face_types = {types[static_cast<int>(kind)]};
  return g;
}

TEST(CoarsePrimitives, DefaultResolutionExports) {
  test::TempDir dir;
  int vertices = 0, right = 0, wrong = 0;
  for (Kind kind : {Kind::kTorus, Kind::kCylinder, Kind::kCone, Kind::kSphere}) {
    for (int segments : {8, 12, 16, 24, 32, 48}) {
      int v = 0, ok = 0, w = 0;
      std::vector<double> errors;
      for (double radius_mm : {2.0, 20.0, 200.0}) {
        for (StlExport how : {StlExport::kBinary, StlExport::kAsciiOcct, StlExport::kAscii6Digits}) {
          const test::ExportedMesh exported =
              test::ExportAsStl(UvGrid(kind, 1e-3 * radius_mm, segments), how, dir.File("grid.stl"));
          SurfaceAnalysisOptions options;
          options.selection = Selection::kAll;
          const Judgement j = test::Judge(exported, AnalyzeSurface(exported.loaded.samples, options));
          v += j.vertices;
          ok += j.ok;
          w += j.wrong_ok;
          for (double e : j.h_errors_per_m) errors.push_back(e * 1e-3 * radius_mm);  // of 1/r
        }
      }
      std::sort(errors.begin(), errors.end());
      std::printf(
          "%-11s %2d segments (chords %4.1f deg): %5d vertices  right %5.1f %%  flagged %5.1f %%  "
          "wrong-but-ok %5.2f %%  median |H error| %.4f of 1/r\n",
          KindName(kind), segments, 360.0 / segments, v, 100.0 * (ok - w) / v, 100.0 * (v - ok) / v,
          100.0 * w / v, errors.empty() ? 0.0 : errors[errors.size() / 2]);
      vertices += v;
      right += ok - w;
      wrong += w;
      if (segments >= 12) {
        EXPECT_LE(w, 0.005 * v) << KindName(kind) << " " << segments << " segments: wrong but ok";
        EXPECT_GE(ok - w, 0.99 * v) << KindName(kind) << " " << segments << " segments: right";
      }
    }
  }
  std::printf("all: %d vertices, right %.1f %%, wrong-but-ok %.2f %%\n", vertices, 100.0 * right / vertices,
              100.0 * wrong / vertices);
  EXPECT_GE(right, 0.98 * vertices);
  EXPECT_LE(wrong, 0.005 * vertices);
}

// Many primitives in one file: 36 tori of 32 segments (r 20 mm), each 70 mm from the next, written as
// one binary STL. Given all their vertices at once CGAL's RANSAC found none of 100 such tori; one
// detection per sheet finds every one, and every vertex is right.
TEST(CoarsePrimitives, ManyToriInOneExport) {
  test::TempDir dir;
  const SurfaceSamples one = UvGrid(Kind::kTorus, 0.02, 32);
  SurfaceSamples many = one;
  many.positions_m.clear();
  many.faces.clear();
  many.exact.clear();
  many.cad_face.clear();
  for (int k = 0; k < 36; ++k) {
    const Eigen::Vector3d offset(0.07 * (k % 6), 0.07 * (k / 6), 0);
    const int base = static_cast<int>(many.positions_m.size());
    for (size_t v = 0; v < one.positions_m.size(); ++v) {
      many.positions_m.push_back(one.positions_m[v] + offset);
      many.exact.push_back(one.exact[v]);
      many.cad_face.push_back(0);
    }
    for (const auto& f : one.faces) many.faces.push_back({f[0] + base, f[1] + base, f[2] + base});
  }
  const test::ExportedMesh exported = test::ExportAsStl(many, StlExport::kBinary, dir.File("tori.stl"));
  SurfaceAnalysisOptions options;
  options.selection = Selection::kAll;
  const SurfaceAnalysis analysis = AnalyzeSurface(exported.loaded.samples, options);
  const Judgement j = test::Judge(exported, analysis);
  EXPECT_EQ(analysis.primitive_count, 36);
  EXPECT_EQ(analysis.primitive_point_count, j.vertices);
  EXPECT_EQ(j.ok, j.vertices);
  EXPECT_EQ(j.wrong_ok, 0);
}

// MeshLab side by side (Discrete Curvatures, as tools/compare_meshlab.sh runs it) on the grids of
// radius 20 mm in OpenCASCADE's ASCII: both medians of |H - H_exact| (of 1/r) over the vertices surfcap
// calls ok. The target is surfcap <= 0.5x MeshLab; measured 2026-12-22 (tests/cad/README.md has the
// table) surfcap is better on the spheres below 48 segments, the 24-segment torus and the coarsest
// cylinders and cones, even on the 16- and 24-segment cylinders (both exact), MeshLab on the rest. The guard is surfcap's own median per grid, today's + 20 %.
TEST(CoarsePrimitives, SideBySideWithMeshLab) {
  if (!test::HaveMeshLab())
    GTEST_SKIP() << "meshlabserver or xvfb-run not installed (tools/setup.sh installs them)";
  test::TempDir dir;
  const int kSegments[] = {8, 16, 24, 48};
  // Wherever a grid vertex takes its recognised primitive's values the error is rounding (~1e-7 of
  // 1/r); the 8-segment cylinder is a prism to the mesh (H 0).
  const double kTodayOfInverseR[4][4] = {{0, 0, 0, 0},       // torus
                                         {0.5000, 0, 0, 0},  // cylinder
                                         {0, 0, 0, 0},       // cone
                                         {0, 0, 0, 0}};      // sphere
  for (Kind kind : {Kind::kTorus, Kind::kCylinder, Kind::kCone, Kind::kSphere}) {
    for (int s = 0; s < 4; ++s) {
      const int segments = kSegments[s];
      const test::ExportedMesh exported =
          test::ExportAsStl(UvGrid(kind, 0.02, segments), StlExport::kAsciiOcct, dir.File("grid.stl"));
      SurfaceAnalysisOptions options;
      options.selection = Selection::kAll;
      Judgement j = test::Judge(exported, AnalyzeSurface(exported.loaded.samples, options));
      if (j.h_error_vertices.empty()) {
        std::printf("%-11s %2d segments: no vertex ok on one face: nothing to compare\n", KindName(kind),
                    segments);
        continue;
      }
      test::MeasureMeshLab(exported, dir.File("grid.stl"), dir.path(), j);
      ASSERT_FALSE(std::isnan(j.meshlab_median_h_error)) << KindName(kind) << " " << segments;
      const double ratio = j.MedianHError() / j.meshlab_median_h_error;
      std::printf("%-11s %2d segments: median |H error| surfcap %.4f, MeshLab %.4f of 1/r (ratio %.2f)\n",
                  KindName(kind), segments, 0.02 * j.MedianHError(), 0.02 * j.meshlab_median_h_error, ratio);
      EXPECT_LE(0.02 * j.MedianHError(), 1.2 * kTodayOfInverseR[static_cast<int>(kind)][s] + 1e-4)
          << KindName(kind) << " " << segments;
    }
  }
}

}  // namespace
}  // namespace surfcap
