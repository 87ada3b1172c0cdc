#include "geometry/paths/approach_direction.h"

#include <gtest/gtest.h>

#include "geometry/surface/workpiece.h"

namespace surfcap {
namespace {

// WP1's closed block turned on its side (its top facing -y) and standing upright (+x): the
// approach found is the top's outward direction, to within the top's curvature (its mean normal).
TEST(ApproachDirection, FindsTheTopOfATurnedPart) {
  WorkpieceMeshOptions options;
  options.spacing_m = 0.005;
  const SurfaceSamples block = MakeWorkpieceMesh(Workpiece::kWp1, options);
  const std::optional<Eigen::Vector3d> upright = DominantApproach(block, 30);
  ASSERT_TRUE(upright);
  EXPECT_GT(upright->z(), 0.95);
  for (const Eigen::Matrix3d& turn :
       {Eigen::Matrix3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX())),
        Eigen::Matrix3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()))}) {
    SurfaceSamples turned = block;
    for (Eigen::Vector3d& p : turned.positions_m) p = turn * p;
    const std::optional<Eigen::Vector3d> found = DominantApproach(turned, 30);
    ASSERT_TRUE(found);
    EXPECT_GT(found->dot(turn * *upright), 0.9999);
  }
}

// A closed smooth part (a sphere) has normals that cancel: the axis direction seeing most area; a
// cloud without normals has no answer.
TEST(ApproachDirection, ClosedSphereAndBareCloud) {
  SurfaceSamples sphere;
  const int n = 24;
  for (int i = 0; i <= n; ++i) {
    for (int j = 0; j < 2 * n; ++j) {
      const double t = M_PI * i / n, p = M_PI * j / n;
      sphere.positions_m.emplace_back(std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t));
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 2 * n; ++j) {
      const int a = i * 2 * n + j, b = i * 2 * n + (j + 1) % (2 * n), c = a + 2 * n, d = b + 2 * n;
      sphere.faces.push_back({a, c, d});
      sphere.faces.push_back({a, d, b});
    }
  }
  const std::optional<Eigen::Vector3d> found = DominantApproach(sphere, 30);
  ASSERT_TRUE(found);
  EXPECT_NEAR(found->norm(), 1, 1e-12);
  EXPECT_NEAR(std::abs(found->maxCoeff()) + std::abs(found->minCoeff()), 1, 1e-12);  // an axis
  SurfaceSamples cloud;
  cloud.positions_m = sphere.positions_m;
  EXPECT_FALSE(DominantApproach(cloud, 30));
}

}  // namespace
}  // namespace surfcap
