#include "geometry/fit/chord_curvature.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>

namespace surfcap {
namespace {

// A point of the torus (major radius big_r about z, tube radius r) at angles (u around z, v around the
// tube), and its outward normal.
Eigen::Vector3d TorusPoint(double big_r, double r, double u, double v) {
  return {(big_r + r * std::cos(v)) * std::cos(u), (big_r + r * std::cos(v)) * std::sin(u), r * std::sin(v)};
}
Eigen::Vector3d TorusNormal(double u, double v) {
  return {std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v)};
}

// The 8 grid neighbours of (u, v) on a torus grid of steps (du, dv).
std::vector<Eigen::Vector3d> TorusRing(double big_r, double r, double u, double v, double du, double dv) {
  std::vector<Eigen::Vector3d> ring;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      if (i || j) ring.push_back(TorusPoint(big_r, r, u + i * du, v + j * dv));
  return ring;
}

// On a sphere every chord is an arc of a great circle through the vertex: exact (to rounding) at any
// chord angle; here 30 deg chords, six of them, and the sign: a sphere bends away from its outward
// normal, k = -1/R.
TEST(ChordCurvature, ExactOnASphereAtCoarseChords) {
  const double radius = 0.04;
  const Eigen::Vector3d centre(0.1, -0.2, 0.3), n = Eigen::Vector3d(1, 2, 2).normalized();
  const Eigen::Vector3d t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  std::vector<Eigen::Vector3d> ring;
  const double chord = 30 * M_PI / 180;
  for (int k = 0; k < 6; ++k) {
    const double phi = k * M_PI / 3 + 0.1;
    const Eigen::Vector3d dir = std::cos(phi) * t1 + std::sin(phi) * t2;
    ring.push_back(centre + radius * (std::sin(chord) * dir - (1 - std::cos(chord)) * n));
  }
  const ChordCurvature c = FitChordCurvature(centre, n, ring);
  ASSERT_TRUE(c.determined);
  EXPECT_NEAR(c.k1_per_m, -1 / radius, 1e-9 / radius);
  EXPECT_NEAR(c.k2_per_m, -1 / radius, 1e-9 / radius);
  EXPECT_LT(c.residual_per_m, 1e-9 / radius);
}

// A coarse torus grid, as a CAD system's default export writes one (R 20, r 10 mm, 26 x 26 segments:
// chords of 13.8 deg): H within 1.2 % of 1/r at every grid vertex (a degree-4 jet on rings of >= 32
// points was 8-14 % off there); at 28 deg chords (13 segments) within 4 % (measured 1.07 % and 3.57 %:
// the diagonal chords lie on no circle of the torus through the vertex).
TEST(ChordCurvature, CoarseTorusGrids) {
  const double big_r = 0.02, r = 0.01;
  for (int segments : {26, 13}) {
    const double step = 2 * M_PI / segments, tolerance = segments == 26 ? 0.012 : 0.04;
    double worst = 0;
    for (int j = 0; j < segments; ++j) {
      const double v = j * step;
      const ChordCurvature c =
          FitChordCurvature(TorusPoint(big_r, r, 0.3, v), TorusNormal(0.3, v), TorusRing(big_r, r, 0.3, v, step, step));
      ASSERT_TRUE(c.determined) << segments << " " << j;
      // Exact: k_tube = -1/r, k_ring = -cos v / (R + r cos v) (outward normal).
      const double h = 0.5 * (-1 / r - std::cos(v) / (big_r + r * std::cos(v)));
      worst = std::max(worst, std::abs(0.5 * (c.k1_per_m + c.k2_per_m) - h) * r);
    }
    std::printf("torus grid of %d segments: worst |H error| %.4f of 1/r\n", segments, worst);
    EXPECT_LT(worst, tolerance) << segments;
  }
}

// A normal 1 deg off the exact one: on a symmetric ring its error cancels, and the curvature stays
// within 1 % on a 15 deg torus grid; on a cylinder grid (28 deg chords, 4 mm along the axis) the
// curvatures are within 1 % with the exact normal, the principal directions along the grid.
TEST(ChordCurvature, NormalErrorCancelsAndCylindersAreExact) {
  const double big_r = 0.05, r = 0.015, step = 15 * M_PI / 180, u = 0.2, v = 0.7;
  const Eigen::Vector3d exact = TorusNormal(u, v);
  const Eigen::Vector3d off = (Eigen::AngleAxisd(M_PI / 180, exact.unitOrthogonal()) * exact).normalized();
  const ChordCurvature c = FitChordCurvature(TorusPoint(big_r, r, u, v), off, TorusRing(big_r, r, u, v, step, step));
  ASSERT_TRUE(c.determined);
  const double h = 0.5 * (-1 / r - std::cos(v) / (big_r + r * std::cos(v)));
  EXPECT_NEAR(0.5 * (c.k1_per_m + c.k2_per_m), h, 0.01 * std::abs(h));
  std::vector<Eigen::Vector3d> ring;
  const double chord = 28 * M_PI / 180;
  for (int i = -1; i <= 1; ++i)
    for (int j = -1; j <= 1; ++j)
      if (i || j) ring.emplace_back(r * std::sin(i * chord), 0.004 * j, r * std::cos(i * chord) - r);
  const ChordCurvature cyl = FitChordCurvature(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), ring);
  ASSERT_TRUE(cyl.determined);
  EXPECT_NEAR(cyl.k2_per_m, -1 / r, 0.01 / r);
  EXPECT_NEAR(cyl.k1_per_m, 0, 0.01 / r);
  EXPECT_NEAR(std::abs(cyl.d2.x()), 1, 1e-6);
}

// Too few chords, or chords in fewer than three directions (a strip's two lines of vertices seen from
// one of them), determine nothing.
TEST(ChordCurvature, UndeterminedRings) {
  const Eigen::Vector3d o = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::UnitZ();
  std::vector<Eigen::Vector3d> five;
  for (int k = 0; k < 5; ++k) five.emplace_back(std::cos(k * 1.2), std::sin(k * 1.2), -0.1);
  EXPECT_FALSE(FitChordCurvature(o, n, five).determined);
  std::vector<Eigen::Vector3d> two_lines;
  for (int k = 1; k <= 4; ++k) {
    two_lines.emplace_back(0.001 * k, 0, -1e-6 * k * k);
    two_lines.emplace_back(-0.001 * k, 0, -1e-6 * k * k);
    two_lines.emplace_back(0, 0.001 * k, 0);
  }
  EXPECT_FALSE(FitChordCurvature(o, n, two_lines).determined);
}

}  // namespace
}  // namespace surfcap
