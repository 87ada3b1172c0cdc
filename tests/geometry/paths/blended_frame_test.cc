// Frames between the samples of WP2's 2 mm grid (exact frames at the samples, from the closed form)
// against the exact surface there, and their smoothness along a line, beside the nearest sample's frame.
#include "geometry/paths/blended_frame.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "geometry/paths/surface_path.h"
#include "geometry/surface/workpiece.h"

namespace surfcap {
namespace {

struct Grid {
  std::vector<SurfaceFrame> frames;
  std::vector<Eigen::Vector3d> positions;
};

// WP2's top over [-40, 40] mm at 2 mm, exact frames.
Grid Wp2Grid() {
  Grid g;
  for (int i = -20; i <= 20; ++i) {
    for (int j = -20; j <= 20; ++j) {
      g.frames.push_back(WorkpieceSurfaceFrame(Workpiece::kWp2, 0.002 * i, 0.002 * j));
      g.positions.push_back(g.frames.back().position_m);
    }
  }
  return g;
}

double Percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * v.size()))];
}

TEST(BlendedFrame, OnTheSurfaceAndSmoothBetweenSamples) {
  const Grid g = Wp2Grid();
  const NearestSurfacePoint index(g.positions, 0.003, false);
  const NearestSurfacePoint above(g.positions, 0.004, true);
  BlendOptions options;
  options.radius_m = 0.003;
  std::vector<Eigen::Vector3d> normals;
  for (const SurfaceFrame& f : g.frames) normals.push_back(f.normal);
  std::vector<JetPolynomial> jets;
  for (size_t i = 0; i < g.frames.size(); ++i) jets.push_back(SampleJet(g.positions, normals, index, static_cast<int>(i), 0.0075));
  std::vector<const JetPolynomial*> jet_of;
  for (const JetPolynomial& j : jets) jet_of.push_back(&j);
  std::vector<double> height_um, normal_deg, nearest_normal_deg, jet_height_um, jet_normal_deg;
  std::vector<Eigen::Vector3d> blended_normals, nearest_normals, jet_normals;
  for (int k = 0; k <= 1200; ++k) {
    // A line across the grid, seen from above; the query on the nearest sample's tangent plane (as a
    // raster point is).
    const double x = -0.03 + 0.00005 * k, y = -0.011 + 0.00002 * k;
    const int nearest = *above.Find({x, y, 0}, 0.01);
    const SurfaceFrame& n = g.frames[nearest];
    Eigen::Vector3d p(x, y, n.position_m.z());
    p.z() -= (p - n.position_m).dot(n.normal) / n.normal.z();
    const std::optional<SurfaceFrame> b = BlendedFrame(p, g.frames, index.AllWithin(p, 0.003), nearest, options);
    ASSERT_TRUE(b);
    const SurfaceFrame exact = WorkpieceSurfaceFrame(Workpiece::kWp2, b->position_m.x(), b->position_m.y());
    height_um.push_back(std::abs(b->position_m.z() - exact.position_m.z()) * 1e6);
    normal_deg.push_back(std::acos(std::min(1.0, b->normal.dot(exact.normal))) * 180 / M_PI);
    const SurfaceFrame at_query = WorkpieceSurfaceFrame(Workpiece::kWp2, x, y);
    nearest_normal_deg.push_back(std::acos(std::min(1.0, n.normal.dot(at_query.normal))) * 180 / M_PI);
    blended_normals.push_back(b->normal);
    const std::optional<SurfaceFrame> j =
        BlendedJetFrame(p, g.frames, jet_of, index.AllWithin(p, 0.003), nearest, options);
    ASSERT_TRUE(j);
    const SurfaceFrame exact_j = WorkpieceSurfaceFrame(Workpiece::kWp2, j->position_m.x(), j->position_m.y());
    jet_height_um.push_back(std::abs(j->position_m.z() - exact_j.position_m.z()) * 1e6);
    jet_normal_deg.push_back(std::acos(std::min(1.0, j->normal.dot(exact_j.normal))) * 180 / M_PI);
    jet_normals.push_back(j->normal);
    nearest_normals.push_back(n.normal);
  }
  // Smoothness: the largest second difference of the normal along the line (0.05 mm steps).
  auto roughness = [](const std::vector<Eigen::Vector3d>& n) {
    double worst = 0;
    for (size_t i = 1; i + 1 < n.size(); ++i) worst = std::max(worst, (n[i + 1] - 2 * n[i] + n[i - 1]).norm());
    return worst;
  };
  std::printf("blended: height off the exact surface p95 %.2f um, max %.2f um; normal p95 %.4f deg, max %.4f deg\n",
              Percentile(height_um, 0.95), Percentile(height_um, 1.0), Percentile(normal_deg, 0.95),
              Percentile(normal_deg, 1.0));
  std::printf("nearest sample's normal: p95 %.4f deg, max %.4f deg; second differences %.2e (blended %.2e)\n",
              Percentile(nearest_normal_deg, 0.95), Percentile(nearest_normal_deg, 1.0), roughness(nearest_normals),
              roughness(blended_normals));
  std::printf("jets: height p95 %.4f um, max %.4f um; normal p95 %.5f deg, max %.5f deg; second differences %.2e\n",
              Percentile(jet_height_um, 0.95), Percentile(jet_height_um, 1.0), Percentile(jet_normal_deg, 0.95),
              Percentile(jet_normal_deg, 1.0), roughness(jet_normals));
  EXPECT_LT(Percentile(jet_height_um, 1.0), 0.2);
  EXPECT_LT(Percentile(jet_normal_deg, 0.95), 0.01);
  EXPECT_LT(roughness(jet_normals), 2 * roughness(blended_normals));
  EXPECT_LT(Percentile(height_um, 0.95), 2.0);
  EXPECT_LT(Percentile(normal_deg, 0.95), 0.1 * Percentile(nearest_normal_deg, 0.95));
  EXPECT_LT(roughness(blended_normals), 0.01 * roughness(nearest_normals));
}

TEST(BlendedFrame, ASampleAcrossACreaseIsLeftOut) {
  // Two planes meeting at 90 deg: the one whose normal is far from the nearest's does not bend it.
  std::vector<SurfaceFrame> frames(2);
  frames[0] = SurfaceFrameFromMonge({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, 0, 0);
  frames[1] = SurfaceFrameFromMonge({0.001, 0, -0.001}, {0, 1, 0}, {0, 0, 1}, {1, 0, 0}, 0, 0);
  BlendOptions options;
  options.radius_m = 0.004;
  const std::optional<SurfaceFrame> b = BlendedFrame({0.0002, 0, 0}, frames, {0, 1}, 0, options);
  ASSERT_TRUE(b);
  EXPECT_LT((b->normal - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_FALSE(BlendedFrame({0.01, 0, 0}, frames, {0, 1}, 0, options));
}

}  // namespace
}  // namespace surfcap
