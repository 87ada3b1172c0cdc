#include "geometry/fit/determined_jet_fit.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "tests/geometry/test_surfaces.h"

namespace surfcap {
namespace {

// A strip of a CAD tessellation: the vertices of a cylinder (radius r, axis along `axis` in the
// x-y plane... here along y rotated by `turn` about z) on its two boundary circles only, rounded to
// float32 as an STL stores them. The query vertex first.
std::vector<Eigen::Vector3d> StripVertices(double r, double length, double step_rad, int per_side,
                                           double turn, const Eigen::Vector3d& offset) {
  const Eigen::Matrix3d R = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<Eigen::Vector3d> points;
  for (double y : {0.0, length}) {
    for (int i = 0; i <= 2 * per_side; ++i) {
      const int k = i % 2 ? (i + 1) / 2 : -i / 2;  // 0, 1, -1, 2, -2, ...
      const double t = k * step_rad;
      const Eigen::Vector3d p = offset + R * Eigen::Vector3d(r * std::sin(t), y, r * std::cos(t) - r);
      points.emplace_back(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
    }
  }
  return points;
}

double Precision(const std::vector<Eigen::Vector3d>& points) {
  double largest = 0;
  for (const auto& p : points) largest = std::max(largest, p.cwiseAbs().maxCoeff());
  return largest * 0x1p-24;
}

// On a strip the points leave the jet undetermined along the rulings; the least-norm resolution is
// the ruled surface: k2 = -1/r across the strip, k1 = 0 along it, the normal radial, in any
// orientation of the strip in the tangent plane. Tolerance 1.5 %: a degree-4 polynomial fitted to a
// circular arc of +-0.5 rad at 11 nodes has k 0.5 % low.
TEST(DeterminedJetFit, StripOfACylinderIsStraightAlongItsRulings) {
  for (double r : {0.005, 0.02, 0.5}) {
    for (double turn : {0.0, 0.3, 1.2}) {
      const auto points = StripVertices(r, 2 * r + 0.01, 0.1, 5, turn, Eigen::Vector3d(0.03, -0.02, 0.05));
      DeterminedFitOptions options;
      options.coordinate_precision_m = Precision(points);
      const DeterminedFit f = FitJetDetermined(points, Eigen::Vector3d::UnitZ(), options);
      ASSERT_EQ(f.fit.status, JetFitStatus::kOk) << r << " " << turn;
      EXPECT_GT(f.dropped_directions, 0);
      EXPECT_NEAR(f.fit.normal.z(), 1, 1e-6) << r << " " << turn;
      EXPECT_NEAR(f.fit.k2_per_m, -1 / r, 0.015 / r) << r << " " << turn;
      EXPECT_NEAR(f.fit.k1_per_m, 0, 0.015 / r) << r << " " << turn;
    }
  }
}

}  // namespace
}  // namespace surfcap
