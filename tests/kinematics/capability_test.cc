#include "kinematics/capability.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>

#include "geometry/surface_frame.h"

namespace surfcap {
namespace {

// The feed figures against brute force: 100,000 tangent directions sampled evenly. feed_min is the
// smooth extremum of a single |b_i . u| (sampling error O((2 pi / n)^2)); feed_max sits at a kink of
// max_i |b_i . u|, so its sampling error is first order (bound below). No sample may beat either.
TEST(Capability, FeedMatchesBruteForce) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::normal_distribution<double> gauss(0, 1);
  const RobotModel robot = BuiltInRobot("ur10");  // unequal speed limits
  auto vec = [&](double s) { return Eigen::Vector3d(s * gauss(rng), s * gauss(rng), s * gauss(rng)); };
  for (int t = 0; t < 100; ++t) {
    Joints q;
    for (int i = 0; i < 6; ++i) q[i] = angle(rng);
    const Matrix6d J = GeometricJacobian(robot, q);
    if (Eigen::JacobiSVD<Matrix6d>(J).singularValues()[5] < 0.05) continue;
    const SurfaceFrame s = SurfaceFrameFromDerivatives(vec(0.3), vec(1), vec(1), vec(30), vec(30), vec(30));
    const Matrix63d JC = AugmentedInverseJacobian(J, s.S_v, s.S_w);
    const VelocityEllipse e = ComputeVelocityEllipse(JC, s.normal);
    const Capability c = ComputeCapability(JC, e, robot.max_speed_rad_s);
    double lo = 1e300, hi = 0;
    const int n = 100000;
    for (int k = 0; k < n; ++k) {
      const double phi = 2 * M_PI * k / n;
      const Eigen::Vector3d u = std::cos(phi) * e.minor_axis + std::sin(phi) * e.major_axis;
      const double f = FeedAlongDirection(JC, robot.max_speed_rad_s, u);
      lo = std::min(lo, f);
      hi = std::max(hi, f);
    }
    EXPECT_LE(c.feed_min_m_s, lo * (1 + 1e-12));
    EXPECT_NEAR(c.feed_min_m_s, lo, 1e-8 * lo);
    EXPECT_GE(c.feed_max_m_s, hi * (1 - 1e-12));
    // The worst joint rate w(u) = 1 / feed(u) is Lipschitz with constant max_i |b_i| = 1 / feed_min, so
    // the best of n even samples is within (pi / n) / feed_min of the true minimum of w.
    EXPECT_NEAR(1 / c.feed_max_m_s, 1 / hi, 1.01 * (M_PI / n) / c.feed_min_m_s);
    EXPECT_NEAR(FeedAlongDirection(JC, robot.max_speed_rad_s, c.feed_max_direction), c.feed_max_m_s,
                1e-9 * c.feed_max_m_s);
    EXPECT_NEAR(c.feed_max_direction.dot(s.normal), 0, 1e-9);
    // The 2-norm figures: capability is the mean of the semi-axes, major >= minor.
    EXPECT_NEAR(c.capability_m_s, 0.5 * (1 / e.sigma1 + 1 / e.sigma2), 1e-15);
    EXPECT_GE(c.major_m_s, c.minor_m_s);
  }
}

}  // namespace
}  // namespace surfcap
