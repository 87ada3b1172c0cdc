#include "kinematics/method/capability.h"

#include <gtest/gtest.h>

#include "tests/kinematics/random_poses.h"

namespace surfcap {
namespace {

// The feed figures against brute force: 100,000 tangent directions sampled evenly. feed_min is the
// smooth extremum of a single |b_i . u| (sampling error O((2 pi / n)^2)); feed_max sits at a kink of
// max_i |b_i . u|, so its sampling error is first order (bound below). No sample may beat either.
TEST(Capability, FeedMatchesBruteForce) {
  const RobotModel robot = BuiltInRobot("ur10");  // unequal speed limits
  for (const test::RandomCase& rc : test::RandomCases(robot, 90, 5)) {
    const SurfaceFrame& s = rc.surface;
    const Matrix63d& JC = rc.JC;
    const VelocityEllipse& e = rc.ellipse;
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
