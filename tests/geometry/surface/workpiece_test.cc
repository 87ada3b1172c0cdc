#include "geometry/surface/workpiece.h"

#include <gtest/gtest.h>

#include <map>

namespace surfcap {
namespace {

// Derivatives of the closed forms (exact, through a Taylor type) against central differences of f:
// h = 1e-6 m: truncation h^2 f^(4) / 6 ~ 1e-7 (f^(4) up to ~1e5 1/m^3), rounding ~ 1e-16 / h; tolerance 1e-6.
TEST(Workpiece, DerivativesMatchFiniteDifferences) {
  const double h = 1e-6;
  for (Workpiece w : {Workpiece::kWp1, Workpiece::kWp2}) {
    for (double x : {-0.11, -0.03, 0.0, 0.07}) {
      for (double y : {-0.09, 0.0, 0.04, 0.12}) {
        const HeightDerivatives d = WorkpieceHeight(w, x, y);
        auto f = [&](double a, double b) { return WorkpieceHeight(w, a, b).z_m; };
        auto fx = [&](double a, double b) { return WorkpieceHeight(w, a, b).fx; };
        EXPECT_NEAR(d.fx, (f(x + h, y) - f(x - h, y)) / (2 * h), 1e-6);
        EXPECT_NEAR(d.fy, (f(x, y + h) - f(x, y - h)) / (2 * h), 1e-6);
        EXPECT_NEAR(d.fxx, (fx(x + h, y) - fx(x - h, y)) / (2 * h), 1e-6 * (1 + std::abs(d.fxx)));
        EXPECT_NEAR(d.fxy, (fx(x, y + h) - fx(x, y - h)) / (2 * h), 1e-6 * (1 + std::abs(d.fxy)));
        EXPECT_NEAR(d.fyy, (WorkpieceHeight(w, x, y + h).fy - WorkpieceHeight(w, x, y - h).fy) / (2 * h),
                    1e-6 * (1 + std::abs(d.fyy)));
      }
    }
  }
}

// WP2's normalisation: the top spans exactly 5..75 mm over the peaks function's full range; on the
// 250 mm square it stays inside it.
TEST(Workpiece, HeightRanges) {
  double lo = 1e9, hi = -1e9;
  for (int i = 0; i <= 250; ++i) {
    for (int j = 0; j <= 250; ++j) {
      const double z = WorkpieceHeight(Workpiece::kWp2, (i - 125) * 1e-3, (j - 125) * 1e-3).z_m;
      lo = std::min(lo, z);
      hi = std::max(hi, z);
    }
  }
  EXPECT_GE(lo, 0.005 - 1e-9);
  EXPECT_LE(hi, 0.075 + 1e-9);
  EXPECT_GT(hi - lo, 0.06);
}

// The block is a closed, consistently outward-oriented 2-manifold: every edge is used exactly once
// in each direction, and the divergence theorem gives the volume of the solid under f.
TEST(Workpiece, ClosedBlockIsWatertightAndOutward) {
  for (Workpiece w : {Workpiece::kWp1, Workpiece::kWp2}) {
    const SurfaceSamples m = MakeWorkpieceMesh(w, {0.01, true});
    std::map<std::pair<int, int>, int> directed;
    double volume = 0;
    for (const auto& f : m.faces) {
      for (int c = 0; c < 3; ++c) ++directed[{f[c], f[(c + 1) % 3]}];
      volume += m.positions_m[f[0]].dot(m.positions_m[f[1]].cross(m.positions_m[f[2]])) / 6;
    }
    for (const auto& [edge, count] : directed) {
      EXPECT_EQ(count, 1);
      EXPECT_EQ(directed.count({edge.second, edge.first}), 1u);
    }
    // Midpoint-free check: the volume of the prism under the triangulated top, by the trapezoid
    // rule on the same grid, is what the mesh encloses (up to the triangulation, ~h^2 f'').
    double grid = 0;
    const int n = WorkpieceGridSide(0.01);
    const double h = 0.25 / (n - 1);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const double wt = ((i == 0 || i == n - 1) ? 0.5 : 1) * ((j == 0 || j == n - 1) ? 0.5 : 1);
        grid += wt * h * h * m.positions_m[i + j * n].z();
      }
    }
    EXPECT_NEAR(volume, grid, 2e-3 * grid);
    EXPECT_GT(volume, 0);
  }
}

TEST(Workpiece, GridVerticesLieOnTheClosedForm) {
  const SurfaceSamples m = MakeWorkpieceMesh(Workpiece::kWp1, {0.002, true});
  const int n = WorkpieceGridSide(0.002);
  EXPECT_EQ(n, 126);
  for (int k = 0; k < n * n; k += 97) {
    const Eigen::Vector3d& p = m.positions_m[k];
    EXPECT_DOUBLE_EQ(p.z(), WorkpieceHeight(Workpiece::kWp1, p.x(), p.y()).z_m);
  }
  EXPECT_DOUBLE_EQ(m.positions_m[n - 1].x(), 0.125);
  EXPECT_THROW(MakeWorkpieceMesh(Workpiece::kWp1, {0.0, true}), std::invalid_argument);
  EXPECT_THROW(ParseWorkpiece("wp3"), std::invalid_argument);
}

}  // namespace
}  // namespace surfcap
