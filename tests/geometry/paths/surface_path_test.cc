// Paths on the analysed surface: the spatial hash finds the same nearest point as brute force, a
// user's point is snapped onto the nearest tangent plane or refused with its line, and a raster over a
// flat plate is the zig-zag it should be.
#include "geometry/paths/surface_path.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace surfcap {
namespace {

// A tilted plate z = 0.1 x, 101 x 61 points 1 mm apart (m).
PathSurface Plate() {
  PathSurface s;
  const Eigen::Vector3d n = Eigen::Vector3d(-0.1, 0, 1).normalized();
  for (int j = 0; j <= 60; ++j) {
    for (int i = 0; i <= 100; ++i) {
      const double x = -0.05 + 1e-3 * i, y = -0.03 + 1e-3 * j;
      s.positions_m.emplace_back(x, y, 0.1 * x);
      s.normals.push_back(n);
      s.sample.push_back(static_cast<int>(s.sample.size()));
    }
  }
  s.spacing_m = 1e-3;
  return s;
}

TEST(NearestSurfacePoint, SameAsBruteForce) {
  const PathSurface s = Plate();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.06, 0.06);
  for (bool planar : {false, true}) {
    const NearestSurfacePoint nearest(s.positions_m, 2e-3, planar);
    for (int trial = 0; trial < 500; ++trial) {
      const Eigen::Vector3d q(u(rng), u(rng), 0.3 * u(rng));
      const auto d2 = [&](int i) {
        Eigen::Vector3d d = s.positions_m[i] - q;
        if (planar) d.z() = 0;
        return d.squaredNorm();
      };
      int brute = 0;
      for (int i = 1; i < static_cast<int>(s.positions_m.size()); ++i) {
        if (d2(i) < d2(brute)) brute = i;
      }
      const std::optional<int> found = nearest.Find(q, 0.01);
      if (std::sqrt(d2(brute)) <= 0.01) {
        ASSERT_TRUE(found) << trial;
        EXPECT_DOUBLE_EQ(d2(*found), d2(brute)) << trial;
      } else {
        EXPECT_FALSE(found) << trial;
      }
    }
  }
}

TEST(SnapPathToSurface, OntoTheTangentPlaneOrRefusedWithItsLine) {
  const PathSurface s = Plate();
  const Eigen::Vector3d n = s.normals[0];
  const std::vector<PathPoint> p =
      SnapPathToSurface(s, {Eigen::Vector3d(0.0102, 0.0, 0.00102) + 2e-4 * n}, SnapOptions{}, {7});
  ASSERT_EQ(p.size(), 1u);
  EXPECT_NEAR((p[0].position_m - Eigen::Vector3d(0.0102, 0.0, 0.00102)).norm(), 0, 1e-12);
  try {
    SnapPathToSurface(s, {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0.002)}, SnapOptions{}, {4, 9});
    ADD_FAILURE() << "a point 2 mm off the plate was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("line 9: the point is"), std::string::npos) << e.what();
  }
  EXPECT_THROW(SnapPathToSurface(s, {Eigen::Vector3d(0.2, 0, 0)}, SnapOptions{}), std::invalid_argument);
  EXPECT_THROW(SnapPathToSurface(s, {Eigen::Vector3d(NAN, 0, 0)}, SnapOptions{}), std::invalid_argument);
}

TEST(RasterPath, ZigZagOverThePlate) {
  const PathSurface s = Plate();
  RasterOptions o;
  o.step_m = 0.01;  // lines along x at y = -0.03 .. 0.03: 7 of them
  const std::vector<PathPoint> p = RasterPath(s, o);
  ASSERT_FALSE(p.empty());
  int lines = 1;
  for (size_t i = 1; i < p.size(); ++i) lines += p[i].gap_before;
  EXPECT_EQ(lines, 7);
  EXPECT_FALSE(p.front().gap_before);
  double previous_y = p.front().position_m.y();
  int direction = 0;
  for (size_t i = 1; i < p.size(); ++i) {
    const Eigen::Vector3d& a = p[i - 1].position_m;
    const Eigen::Vector3d& b = p[i].position_m;
    EXPECT_NEAR(b.z(), 0.1 * b.x(), 1e-12);  // on the plate
    if (p[i].gap_before) {
      EXPECT_NEAR(b.y() - previous_y, 0.01, 1e-9);  // the next line, one step over
      previous_y = b.y();
      direction = 0;
      continue;
    }
    EXPECT_NEAR(b.y(), a.y(), 1e-12);
    EXPECT_NEAR(std::abs(b.x() - a.x()), 1e-3, 1e-9);
    const int d = b.x() > a.x() ? 1 : -1;
    if (direction != 0) {
      EXPECT_EQ(d, direction);
    }
    direction = d;
  }
  // At 90 deg the lines run along y, 11 of them across x.
  o.angle_rad = M_PI / 2;
  const std::vector<PathPoint> q = RasterPath(s, o);
  lines = 1;
  for (size_t i = 1; i < q.size(); ++i) lines += q[i].gap_before;
  EXPECT_EQ(lines, 11);
}

// A plate standing upright (normals along -y) rastered from its side: the same zig-zag, on the plate.
TEST(RasterPath, UprightPlateFromTheApproachSide) {
  PathSurface flat = Plate();
  PathSurface upright;
  for (size_t i = 0; i < flat.positions_m.size(); ++i) {
    const Eigen::Vector3d& p = flat.positions_m[i];
    upright.positions_m.emplace_back(p.x(), -p.z(), p.y());  // turned +90 deg about x: z up, facing -y
    upright.normals.emplace_back(flat.normals[i].x(), -flat.normals[i].z(), flat.normals[i].y());
    upright.sample.push_back(static_cast<int>(i));
  }
  upright.spacing_m = 1e-3;
  RasterOptions o;
  o.step_m = 0.01;
  o.approach = Eigen::Vector3d(0, -1, 0);
  const std::vector<PathPoint> p = RasterPath(upright, o);
  ASSERT_FALSE(p.empty());
  int lines = 1;
  for (size_t i = 1; i < p.size(); ++i) lines += p[i].gap_before;
  EXPECT_EQ(lines, 7);  // the plate's 60 mm, now along z, at 10 mm
  for (const PathPoint& q : p) EXPECT_NEAR(-q.position_m.y(), 0.1 * q.position_m.x(), 1e-12);  // on the plate
  o.approach = Eigen::Vector3d::UnitZ();  // from above it is a line of points: nothing sensible
  EXPECT_LT(RasterPath(upright, o).size(), p.size() / 5);
}

}  // namespace
}  // namespace surfcap
