#include "kinematics/method/ellipse_verification.h"

#include <gtest/gtest.h>

#include "tests/kinematics/random_poses.h"

namespace surfcap {
namespace {

std::vector<test::RandomCase> RandomCases(int count) {
  return test::RandomCases(BuiltInRobot("ur10"), count, 11);
}

// Eq. 68 against the ellipse of eqs. 60-67: every vector ends on the ellipse, is a unit tangent
// direction, and its length is 1/||J_C# u|| computed here independently. The misfit is rounding
// amplified by the ellipse's aspect ratio r = sigma1/sigma2 (the axes carry errors of ~eps r, the
// squares twice that): bound 100 eps r^2. Random frames reach r ~ 1e2.
TEST(EllipseVerification, VectorsEndOnTheEllipse) {
  for (const test::RandomCase& c : RandomCases(200)) {
    for (const VerificationVector& v : VerifyEllipse(c.JC, c.ellipse)) {
      const double r = c.ellipse.sigma1 / c.ellipse.sigma2;
      EXPECT_LT(v.relative_misfit, 100 * 2.2e-16 * r * r) << "aspect ratio " << r;
      EXPECT_NEAR(v.direction_in_base.norm(), 1, 1e-14);
      EXPECT_NEAR(v.direction_in_base.dot(c.surface.normal), 0, 1e-12);
      EXPECT_NEAR(v.speed_m_s, 1 / (c.JC * v.direction_in_base).norm(), 1e-12 * v.speed_m_s);
    }
  }
}

// The check can fail: an ellipse whose major semi-axis is 10 % too long misses the vectors off its
// minor axis by (1/1.1)^2 - 1 = -17 %, and the vectors along its axes reach it exactly.
TEST(EllipseVerification, AWrongEllipseMisfits) {
  for (const test::RandomCase& c : RandomCases(20)) {
    VelocityEllipse wrong = c.ellipse;
    wrong.sigma2 /= 1.1;  // major_m_s = 1 / sigma2, 10 % longer
    const auto vectors = VerifyEllipse(c.JC, wrong);
    EXPECT_NEAR(vectors[0].relative_misfit, 1 - 1 / 1.21, 1e-9);  // along the major axis
    EXPECT_LT(vectors[2].relative_misfit, 1e-12);                 // along the minor axis
  }
}

}  // namespace
}  // namespace surfcap
