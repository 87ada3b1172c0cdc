#include "geometry/fit/jet_fit.h"

#include <gtest/gtest.h>

#include "tests/geometry/test_surfaces.h"

namespace surfcap {
namespace {

std::vector<Eigen::Vector3d> Patch(const test::HeightFn& f, double x0, double y0, double h, int rings) {
  std::vector<Eigen::Vector3d> pts{{x0, y0, f(x0, y0).z_m}};
  for (int j = -rings; j <= rings; ++j) {
    for (int i = -rings; i <= rings; ++i) {
      if (i == 0 && j == 0) continue;
      const double x = x0 + i * h, y = y0 + j * h;
      pts.emplace_back(x, y, f(x, y).z_m);
    }
  }
  return pts;
}

// Exact samples of spheres of several radii, a cylinder and a saddle, 5x5 patch at spacing r/50:
// with d = 4 the truncation error is ~ (h / r)^3 ~ 1e-5 relative; bound 1e-4.
TEST(JetFit, AnalyticSurfaces) {
  JetFitOptions opt;
  for (double r : {0.02, 0.2, 2.0}) {
    for (const auto& [f, name] :
         {std::pair{test::SphereCap(r), "sphere"}, std::pair{test::Cylinder(r), "cylinder"}}) {
      const double x0 = 0.2 * r, y0 = -0.1 * r;
      const SurfaceFrame exact = test::ExactFrame(f, x0, y0);
      const JetFitResult fit = FitJet(Patch(f, x0, y0, r / 50, 2), Eigen::Vector3d::UnitZ(), opt);
      ASSERT_EQ(fit.status, JetFitStatus::kOk) << name << " r = " << r;
      EXPECT_NEAR(fit.k1_per_m, exact.k1_per_m, 1e-4 / r) << name << " r = " << r;
      EXPECT_NEAR(fit.k2_per_m, exact.k2_per_m, 1e-4 / r) << name << " r = " << r;
      EXPECT_GT(fit.normal.dot(exact.normal), 1 - 1e-8);
    }
  }
  const test::HeightFn saddle = test::Saddle(0.1);
  const SurfaceFrame exact = test::ExactFrame(saddle, 0.01, 0.02);
  const JetFitResult fit = FitJet(Patch(saddle, 0.01, 0.02, 0.002, 2), Eigen::Vector3d::UnitZ(), opt);
  EXPECT_NEAR(fit.k1_per_m, exact.k1_per_m, 1e-6);
  EXPECT_NEAR(fit.k2_per_m, exact.k2_per_m, 1e-6);
}

// The normal's sign follows the given direction; curvatures flip with it, k1 >= k2 stays.
TEST(JetFit, OrientationFollowsGivenNormal) {
  const test::HeightFn f = test::SphereCap(0.1);
  const auto pts = Patch(f, 0, 0, 0.002, 2);
  const JetFitResult up = FitJet(pts, Eigen::Vector3d::UnitZ(), {});
  const JetFitResult down = FitJet(pts, -Eigen::Vector3d::UnitZ(), {});
  EXPECT_GT(up.normal.z(), 0.99);
  EXPECT_LT(down.normal.z(), -0.99);
  EXPECT_NEAR(up.k1_per_m, -10, 1e-4);
  EXPECT_NEAR(down.k2_per_m, 10, 1e-4);
  EXPECT_GE(down.k1_per_m, down.k2_per_m);
  EXPECT_NEAR(up.d1.cross(up.d2).dot(up.normal), 1, 1e-12);
  EXPECT_NEAR(down.d1.cross(down.d2).dot(down.normal), 1, 1e-12);
}

TEST(JetFit, DegenerateNeighbourhoodsGetStatuses) {
  JetFitOptions opt;
  std::vector<Eigen::Vector3d> few(14, Eigen::Vector3d::Zero());  // d = 4 needs 15
  for (size_t i = 0; i < few.size(); ++i) few[i] = Eigen::Vector3d(0.001 * i, 0.0005 * i * i, 0);
  EXPECT_EQ(FitJet(few, Eigen::Vector3d::UnitZ(), opt).status, JetFitStatus::kTooFewNeighbours);

  std::vector<Eigen::Vector3d> nan = Patch(test::SphereCap(0.1), 0, 0, 0.002, 2);
  nan[3].x() = std::nan("");
  EXPECT_EQ(FitJet(nan, Eigen::Vector3d::UnitZ(), opt).status, JetFitStatus::kNonFinite);

  std::vector<Eigen::Vector3d> same(30, Eigen::Vector3d(0.1, 0.2, 0.3));
  const JetFitResult s = FitJet(same, Eigen::Vector3d::UnitZ(), opt);
  EXPECT_NE(s.status, JetFitStatus::kOk);

  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 30; ++i) line.emplace_back(0.001 * i, 0.002 * i, 0);
  const JetFitResult l = FitJet(line, Eigen::Vector3d::UnitZ(), opt);
  EXPECT_NE(l.status, JetFitStatus::kOk) << "condition " << l.condition;
}

}  // namespace
}  // namespace surfcap

namespace surfcap {
namespace {

// The fast traits (fixed-size matrices, QR) against CGAL's default (Jacobi SVD) on the same
// neighbourhoods: the same Monge form to rounding (1e-12 relative), every degree, several surfaces.
TEST(JetFit, FixedQrMatchesCgalDefault) {
  double worst_k = 0, worst_n = 0;
  for (const auto& f :
       {test::SphereCap(0.1), test::Cylinder(0.05), test::Saddle(0.1), test::WorkpieceTop(Workpiece::kWp2)}) {
    for (int degree : {2, 3, 4}) {
      for (int rings : {2, 3, 5}) {  // 25, 49, 121 points
        const auto pts = Patch(f, 0.004, -0.003, 0.002, rings);
        JetFitOptions fast, baseline;
        fast.jet_degree = baseline.jet_degree = degree;
        baseline.fitter = JetFitter::kCgalDefault;
        const JetFitResult a = FitJet(pts, Eigen::Vector3d::UnitZ(), fast),
                           b = FitJet(pts, Eigen::Vector3d::UnitZ(), baseline);
        ASSERT_EQ(a.status, JetFitStatus::kOk);
        ASSERT_EQ(b.status, JetFitStatus::kOk);
        const double scale = std::abs(b.k1_per_m) + std::abs(b.k2_per_m) + 1e-3;
        worst_k = std::max(
            {worst_k, std::abs(a.k1_per_m - b.k1_per_m) / scale, std::abs(a.k2_per_m - b.k2_per_m) / scale});
        worst_n = std::max(worst_n, (a.normal - b.normal).norm());
        // QR's condition estimate is within a small factor of the SVD's (measured 0.2-0.8 with CGAL 5.5.1).
        EXPECT_GT(a.condition, 0.05 * b.condition);
        EXPECT_LT(a.condition, 2 * b.condition);
      }
    }
  }
  EXPECT_LT(worst_k, 1e-12);
  EXPECT_LT(worst_n, 1e-12);
  {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", worst_k);
    RecordProperty("worst_relative_curvature_difference", b);
  }
}

}  // namespace
}  // namespace surfcap
