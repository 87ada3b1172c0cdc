#include "geometry/fit/primitive_detection.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "geometry/fit/primitive_surface.h"
#include "tests/geometry/fit/primitive_grids.h"

namespace surfcap {
namespace {

using test::Float32;
using test::Grid;
using test::TorusGrid;

// CGAL's RANSAC on a 16-segment torus grid (chords of 22.5 deg) and a 12-segment cylinder beside it,
// float32 coordinates, the grid's own normals: both found, their radii within 1e-6 of the truth, every
// point held by the right one; the same call twice gives the same shapes.
TEST(PrimitiveDetection, FindsCoarseGridsPrimitives) {
  Grid g = TorusGrid(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d::UnitZ(), 0.02, 0.01, 16);
  const size_t torus_points = g.points.size();
  for (int i = 0; i < 12; ++i) {
    for (int j = 0; j <= 6; ++j) {
      const double u = 2 * M_PI * i / 12;
      const Eigen::Vector3d n(std::cos(u), 0, std::sin(u));
      g.points.push_back(Float32(Eigen::Vector3d(0.1, 0.01 * j, 0) + 0.015 * n));
      g.normals.push_back(n);
    }
  }
  PrimitiveDetectionOptions options;
  options.tolerance_m = 1e-7;
  options.cluster_m = 0.02;
  const std::vector<DetectedPrimitive> found = DetectPrimitives(g.points, g.normals, options);
  ASSERT_EQ(found.size(), 2u);
  int tori = 0, cylinders = 0;
  for (const DetectedPrimitive& d : found) {
    if (d.primitive.kind == PrimitiveKind::kTorus) {
      ++tori;
      EXPECT_NEAR(d.primitive.radius_m, 0.02, 2e-8);
      EXPECT_NEAR(d.primitive.minor_radius_m, 0.01, 2e-8);
      EXPECT_EQ(d.points.size(), torus_points);
    } else if (d.primitive.kind == PrimitiveKind::kCylinder) {
      ++cylinders;
      EXPECT_NEAR(d.primitive.radius_m, 0.015, 2e-8);
      EXPECT_EQ(d.points.size(), g.points.size() - torus_points);
    }
    EXPECT_LT(d.rms_distance_m, 1e-8);
  }
  EXPECT_EQ(tori, 1);
  EXPECT_EQ(cylinders, 1);
  const std::vector<DetectedPrimitive> again = DetectPrimitives(g.points, g.normals, options);
  ASSERT_EQ(again.size(), found.size());
  for (size_t i = 0; i < found.size(); ++i) {
    EXPECT_EQ(again[i].points, found[i].points);
    EXPECT_EQ(again[i].primitive.radius_m, found[i].primitive.radius_m);
  }
}

}  // namespace
}  // namespace surfcap
