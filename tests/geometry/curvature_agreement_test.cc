#include "geometry/curvature_agreement.h"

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
