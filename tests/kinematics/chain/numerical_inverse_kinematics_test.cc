// Numerical IK on a chain without a closed form of its own here (the UR5's DH table written as a joint
// chain, so the UR closed form is an independent reference), and on an OPW arm with its wrist tilted
// (not OPW any more).
#include "kinematics/chain/numerical_inverse_kinematics.h"

#include <gtest/gtest.h>

#include <random>

#include "kinematics/arms/forward_kinematics.h"
#include "kinematics/arms/inverse_kinematics.h"
#include "tests/kinematics/test_chains.h"

namespace surfcap {
namespace {

double AngleDistance(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

bool SameJoints(const Joints& a, const Joints& b, double tol) {
  for (int i = 0; i < 6; ++i)
    if (AngleDistance(a[i], b[i]) > tol) return false;
  return true;
}

// The target: >= 99.9 % of 10^4 reachable poses solved, FK within 1e-9. Measured here on the UR5
// chain (poses from random joints in [-pi, pi]): every solution is one of the closed form's (to 1e-7
// rad), and the original configuration is found in most cases (reported, not asserted: a seed set finds
// what it finds).
TEST(NumericalInverseKinematics, Ur5ChainAgainstClosedForm) {
  const RobotModel ur5 = BuiltInRobot("ur5");
  RobotModel general = ChainRobot("ur5_chain", test::DhChain(ur5), ur5.lower_limit_rad, ur5.upper_limit_rad,
                                  ur5.max_speed_rad_s);
  ASSERT_EQ(general.structure, RobotStructure::kGeneral);
  general.flange_from_tcp = ur5.flange_from_tcp;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
#ifdef __SANITIZE_ADDRESS__
  const int kPoses = 2000;  // under ASan each pose costs ~12 ms: the CI run's longest test otherwise
#else
  const int kPoses = 10000;
#endif
  int solved = 0, original_found = 0;
  long solutions = 0;
  double worst = 0;
  for (int trial = 0; trial < kPoses; ++trial) {
    Joints q;
    for (int i = 0; i < 6; ++i) q[i] = angle(rng);
    const Eigen::Isometry3d T = TcpPose(ur5, q);
    const std::vector<IkSolution> numeric = InverseKinematics(general, T);
    if (!numeric.empty()) ++solved;
    const std::vector<IkSolution> closed = InverseKinematics(ur5, T);
    bool found = false;
    for (const IkSolution& s : numeric) {
      ++solutions;
      const Eigen::Isometry3d Ts = TcpPose(general, s.q);
      worst = std::max({worst, (Ts.translation() - T.translation()).norm(),
                        Eigen::AngleAxisd(Ts.linear().transpose() * T.linear()).angle()});
      bool in_closed = false;
      for (const IkSolution& c : closed) in_closed = in_closed || SameJoints(c.q, s.q, 1e-7);
      EXPECT_TRUE(in_closed) << "q = " << q.transpose() << " numeric " << s.q.transpose();
      found = found || SameJoints(s.q, q, 1e-7);
    }
    if (found) ++original_found;
  }
  EXPECT_GE(solved, kPoses * 999 / 1000);
  EXPECT_LT(worst, 1e-9);
  char b[96];
  std::snprintf(b, sizeof b, "solved %d / %d, original found %d, %.2f solutions per pose", solved, kPoses,
                original_found, static_cast<double>(solutions) / kPoses);
  RecordProperty("ur5_chain", b);
  std::printf("UR5 chain: %s\n", b);
}

// An IRB 2400 whose joint 5 misses joint 4 by 1 mm: no spherical wrist, so numerical; its solutions
// reproduce the poses and the branch search on one label finds that label.
TEST(NumericalInverseKinematics, OffsetWristArm) {
  JointChain chain = test::UrdfCases()[0].chain;
  chain.joints[4].parent_from_joint.translation().z() += 1e-3;
  const RobotModel irb = BuiltInRobot("irb2400_10");
  const RobotModel m =
      ChainRobot("tilted", chain, irb.lower_limit_rad, irb.upper_limit_rad, irb.max_speed_rad_s);
  ASSERT_EQ(m.structure, RobotStructure::kGeneral);
  EXPECT_NO_THROW(m.Check());
  std::mt19937 rng(4);
  int solved = 0;
  for (int trial = 0; trial < 500; ++trial) {
    Joints q;
    for (int i = 0; i < 6; ++i)
      q[i] = std::uniform_real_distribution<double>(m.lower_limit_rad[i], m.upper_limit_rad[i])(rng);
    const Eigen::Isometry3d T = TcpPose(m, q);
    const std::vector<IkSolution> sols = InverseKinematics(m, T);
    if (sols.empty()) continue;
    ++solved;
    for (const IkSolution& s : sols) {
      EXPECT_TRUE(PoseMatches(TcpPose(m, s.q), T, 1e-9));
      const std::optional<IkSolution> one = InverseKinematicsOnBranch(m, T, s.branch);
      ASSERT_TRUE(one.has_value());
      EXPECT_EQ(one->branch, s.branch);
    }
  }
  EXPECT_GE(solved, 499);
}

// Far out of reach: no solution, no exception, quickly.
TEST(NumericalInverseKinematics, OutOfReach) {
  const JointChain chain = test::DhChain(BuiltInRobot("ur5"));
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 3, 0, 0;
  std::array<double, 6> lo, hi;
  lo.fill(-2 * M_PI);
  hi.fill(2 * M_PI);
  EXPECT_TRUE(NumericalInverseKinematics(chain, far, lo, hi).empty());
}

}  // namespace
}  // namespace surfcap
