#include "geometry/analysis/curvature_agreement.h"

#include <gtest/gtest.h>

#include <cmath>

namespace surfcap {
namespace {

SurfacePoint Ok(double H, const Eigen::Vector3d& normal) {
  SurfacePoint p;
  p.status = SurfaceStatus::kOk;
  p.frame.mean_curvature_per_m = H;
  p.frame.normal = normal.normalized();
  return p;
}

// Errors relative to the reference's largest |H|, ranks by nth_element (median = element 50 of 101),
// normal angles in degrees; points not ok in the reference are left out, points the analysis failed
// are counted.
TEST(CurvatureAgreement, ErrorsRankedAndScaled) {
  SurfaceAnalysis reference, analysis;
  for (int i = 0; i <= 100; ++i) {
    reference.points.push_back(Ok(i == 0 ? -20.0 : 10.0, Eigen::Vector3d::UnitZ()));
    const double angle = i * 0.01 * M_PI / 180;  // 0 .. 1 degree
    analysis.points.push_back(
        Ok((i == 0 ? -20.0 : 10.0) + 0.02 * i, Eigen::Vector3d(std::sin(angle), 0, std::cos(angle))));
  }
  reference.points.push_back(SurfacePoint());  // not selected: ignored
  analysis.points.push_back(Ok(0, Eigen::Vector3d::UnitZ()));
  reference.points.push_back(Ok(10, Eigen::Vector3d::UnitZ()));
  analysis.points.push_back(SurfacePoint());  // the fit failed here
  const CurvatureAgreement a = CompareCurvature(analysis, reference);
  EXPECT_EQ(a.points, 101);
  EXPECT_EQ(a.failed, 1);
  EXPECT_DOUBLE_EQ(a.max_abs_H_per_m, 20);
  EXPECT_NEAR(a.H_median, 0.02 * 50 / 20, 1e-12);
  EXPECT_NEAR(a.H_p95, 0.02 * 95 / 20, 1e-12);
  EXPECT_NEAR(a.normal_median_deg, 0.5, 1e-9);
  EXPECT_NEAR(a.normal_p95_deg, 0.95, 1e-9);
}

}  // namespace
}  // namespace surfcap

namespace surfcap {
namespace {

// Against WP2's exact H: exact values agree to 0; an error of 1 % of max|H| at every vertex reads as
// 1e-2; the sides, the bottom, the border margin and non-finite values are left out.
TEST(CompareWithWorkpiece, MeasuresOnTheTopsInteriorOnly) {
  WorkpieceMeshOptions options;
  options.spacing_m = 0.005;
  const SurfaceSamples mesh = MakeWorkpieceMesh(Workpiece::kWp2, options);  // closed block
  std::vector<double> exact;
  int top_interior = 0;
  for (const Eigen::Vector3d& p : mesh.positions_m) {
    const bool top = std::abs(p.z() - WorkpieceHeight(Workpiece::kWp2, p.x(), p.y()).z_m) < 1e-9;
    exact.push_back(top ? WorkpieceSurfaceFrame(Workpiece::kWp2, p.x(), p.y()).mean_curvature_per_m : 1e6);
    top_interior += top && std::abs(p.x()) <= 0.115 + 1e-12 && std::abs(p.y()) <= 0.115 + 1e-12;
  }
  const WorkpieceCurvatureError same = CompareWithWorkpiece(Workpiece::kWp2, mesh.positions_m, exact, 0.01);
  EXPECT_EQ(same.points, top_interior);  // the sides' and bottom's 1e6 never enter
  EXPECT_EQ(same.missing, 0);
  EXPECT_GT(same.max_abs_H_per_m, 10);
  EXPECT_EQ(same.H_median, 0);
  EXPECT_EQ(same.H_p95, 0);
  std::vector<double> off = exact;
  for (double& h : off) h += 0.01 * same.max_abs_H_per_m;
  off[mesh.positions_m.size() / 2] = NAN;  // somewhere on the top, most likely; counted if so
  const WorkpieceCurvatureError shifted = CompareWithWorkpiece(Workpiece::kWp2, mesh.positions_m, off, 0.01);
  EXPECT_EQ(shifted.points + shifted.missing, top_interior);
  EXPECT_NEAR(shifted.H_median, 0.01, 1e-12);
  EXPECT_NEAR(shifted.H_p95, 0.01, 1e-12);
}

}  // namespace
}  // namespace surfcap
