#include "geometry/fit/primitive_surface.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "tests/geometry/fit/primitive_grids.h"

namespace surfcap {
namespace {

using test::Grid;
using test::TorusGrid;

// The closed forms: a sphere's outward normal bends away, k = -1/R; a cylinder's k2 = -1/R along its
// sections, 0 along the axis; a torus' tube -1/r, its parallel -cos(v) / (R + r cos v); a cone's
// section -cos(a) / (distance from the axis), seen from outside; each flips sign seen from inside.
TEST(PrimitiveSurface, FramesAreTheClosedForms) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 3).normalized(), c(0.1, -0.05, 0.02);
  const Eigen::Vector3d across = axis.unitOrthogonal();
  Primitive sphere{PrimitiveKind::kSphere, c, axis, 0.04};
  PrimitiveFrame f = PrimitiveFrameAt(sphere, c + 0.05 * across, across);
  ASSERT_TRUE(f.defined);
  EXPECT_NEAR(f.distance_m, 0.01, 1e-15);
  EXPECT_NEAR(f.k1_per_m, -25, 1e-12);
  EXPECT_NEAR(f.k2_per_m, -25, 1e-12);
  f = PrimitiveFrameAt(sphere, c + 0.04 * across, -across);
  EXPECT_NEAR(f.k1_per_m, 25, 1e-12);
  EXPECT_NEAR((f.normal + across).norm(), 0, 1e-15);

  Primitive cylinder{PrimitiveKind::kCylinder, c, axis, 0.02};
  f = PrimitiveFrameAt(cylinder, c + 0.3 * axis + 0.02 * across, across);
  EXPECT_NEAR(f.k1_per_m, 0, 1e-12);
  EXPECT_NEAR(f.k2_per_m, -50, 1e-9);
  EXPECT_NEAR(std::abs(f.d1.dot(axis)), 1, 1e-12);
  EXPECT_NEAR(f.d1.cross(f.d2).dot(f.normal), 1, 1e-12);

  Primitive torus{PrimitiveKind::kTorus, c, axis, 0.02, 0.01};
  const double v = 0.7;
  const Eigen::Vector3d on_torus = c + (0.02 + 0.01 * std::cos(v)) * across + 0.01 * std::sin(v) * axis;
  f = PrimitiveFrameAt(torus, on_torus, across);
  EXPECT_NEAR(f.distance_m, 0, 1e-15);
  EXPECT_NEAR(f.k2_per_m, -100, 1e-9);
  EXPECT_NEAR(f.k1_per_m, -std::cos(v) / (0.02 + 0.01 * std::cos(v)), 1e-9);
  EXPECT_NEAR(f.d1.cross(f.d2).dot(f.normal), 1, 1e-12);

  const double half_angle = 0.4, t = 0.05;
  Primitive cone{PrimitiveKind::kCone, c, axis, 0, 0, half_angle};
  const Eigen::Vector3d on_cone = c + t * (std::cos(half_angle) * axis + std::sin(half_angle) * across);
  f = PrimitiveFrameAt(cone, on_cone, across);
  EXPECT_NEAR(f.distance_m, 0, 1e-15);
  EXPECT_NEAR(f.k1_per_m, 0, 1e-12);
  EXPECT_NEAR(f.k2_per_m, -std::cos(half_angle) / (t * std::sin(half_angle)), 1e-9);
  EXPECT_NEAR(f.normal.dot(on_cone - c), 0, 1e-15);

  Primitive plane{PrimitiveKind::kPlane, c, axis};
  f = PrimitiveFrameAt(plane, c + 0.01 * axis + across, -axis);
  EXPECT_NEAR(f.distance_m, 0.01, 1e-15);
  EXPECT_NEAR((f.normal + axis).norm(), 0, 1e-15);
}

// A torus' parameters perturbed by 1 % of its radii come back to 1e-8 m from its grid (float32 points,
// ~1e-9 m of rounding): the least squares is what makes a primitive found from a handful of samples
// exact.
TEST(PrimitiveSurface, RefinementRecoversATorus) {
  const Eigen::Vector3d axis = Eigen::Vector3d(0, 1, 1).normalized(), c(0.01, 0.02, 0.03);
  Grid g = TorusGrid(c, axis, 0.02, 0.005, 24);
  Primitive start{PrimitiveKind::kTorus, c + Eigen::Vector3d(2e-4, -1e-4, 1e-4),
                  (axis + Eigen::Vector3d(0.01, 0, -0.01)).normalized(), 0.0202, 0.00495};
  const Primitive refined = RefinePrimitive(start, g.points);
  EXPECT_NEAR(refined.radius_m, 0.02, 1e-8);
  EXPECT_NEAR(refined.minor_radius_m, 0.005, 1e-8);
  EXPECT_NEAR(std::abs(refined.axis.dot(axis)), 1, 1e-12);
  EXPECT_LT(RmsDistance(refined, g.points), 5e-9);
}

}  // namespace
}  // namespace surfcap
