// OnTwoLines tells a strip of a faceted cylinder or cone (corners on two rulings) from a plane
// tessellated by its boundary (corners spread around it). Tolerance: 1e-9 m, a thousandth of the
// smallest offset any of these sets has from a second line.
#include "geometry/fit/two_lines.h"

#include <gtest/gtest.h>

#include <cmath>

namespace surfcap {
namespace {

constexpr double kTolerance = 1e-9;

// A cylinder's facet seen from a vertex on one ruling: its ruling (x = 0) and the next (x = 2.6 mm,
// the chord of 15 deg on r 10 mm), vertices at uneven heights along both.
TEST(OnTwoLines, ACylindersFacetIsTwoParallelLines) {
  const Eigen::Vector3d p(0, 0.01, 0);
  const std::vector<Eigen::Vector3d> points = {{0, 0.025, 0},      {0, 0.0, 0},        {0.0026, 0.004, 0},
                                               {0.0026, 0.017, 0}, {0.0026, 0.031, 0}, {0.0026, -0.01, 0}};
  EXPECT_TRUE(OnTwoLines(p, points, kTolerance));
}

// A cone's facet: two rulings meeting at the apex (the origin); the vertex on one of them.
TEST(OnTwoLines, AConesFacetIsTwoMeetingLines) {
  const Eigen::Vector3d a(1, 0.2, 0), b(1, -0.2, 0);
  const Eigen::Vector3d p = 0.03 * a;
  const std::vector<Eigen::Vector3d> points = {0.05 * a,  0.01 * a, 0.02 * b,
                                               0.035 * b, 0.06 * b, Eigen::Vector3d::Zero()};
  EXPECT_TRUE(OnTwoLines(p, points, kTolerance));
}

// A flat face's fan: the vertex on a straight crease row, its neighbours along the row, and corners
// of the face's far boundary that lie on no common line.
TEST(OnTwoLines, APlanesBoundaryFanIsNot) {
  const Eigen::Vector3d p(0.03, -0.015, 0);
  const std::vector<Eigen::Vector3d> points = {
      {0.02, -0.015, 0}, {0.04, -0.015, 0}, {0.07, 0.015, 0}, {0.0, 0.015, 0}, {0.09, 0.004, 0}};
  EXPECT_FALSE(OnTwoLines(p, points, kTolerance));
  // Within the tolerance of two lines it is: the far corners moved onto y = 15 mm.
  std::vector<Eigen::Vector3d> moved = points;
  moved.back() = {0.09, 0.015 + 0.5 * kTolerance, 0};
  EXPECT_TRUE(OnTwoLines(p, moved, kTolerance));
}

// Too few points to say anything else: two points always lie on a line.
TEST(OnTwoLines, FewPointsAlwaysDo) {
  EXPECT_TRUE(OnTwoLines(Eigen::Vector3d::Zero(), {{1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, kTolerance));
  EXPECT_TRUE(OnTwoLines(Eigen::Vector3d::Zero(), {}, kTolerance));
}

}  // namespace
}  // namespace surfcap
