#include "kinematics/arms/inverse_kinematics.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <random>

namespace surfcap {
namespace {

double AngleDistance(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

// 10,000 random configurations per model: FK of every returned solution reproduces the pose to
// 1e-9 m and 1e-9 rad, and the original configuration is among them (mod 2 pi). Configurations
// within 1e-3 of a singularity (|sin q5|, |sin q3|, shoulder distance) are counted separately,
// since there the roots merge and the original may be matched only to the merged root's accuracy.
TEST(InverseKinematics, RoundTripTenThousandPerModel) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> angle(-2 * M_PI, 2 * M_PI);
  for (const std::string& name : BuiltInRobotNames()) {
    const RobotModel m = BuiltInRobot(name);
    if (m.structure != RobotStructure::kUr) continue;  // OPW arms (joint limits): opw_kinematics_test.cc
    int found = 0, regular = 0;
    double worst_p = 0, worst_r = 0;
    for (int trial = 0; trial < 10000; ++trial) {
      Joints q;
      for (int i = 0; i < 6; ++i) q[i] = angle(rng);
      const Eigen::Isometry3d T = TcpPose(m, q);
      const std::vector<IkSolution> sols = InverseKinematics(m, T);
      ASSERT_FALSE(sols.empty()) << name << " q = " << q.transpose();
      bool match = false;
      for (const IkSolution& s : sols) {
        ASSERT_TRUE(s.q.allFinite());
        const Eigen::Isometry3d Ts = TcpPose(m, s.q);
        const double ep = (Ts.translation() - T.translation()).norm();
        const double er = Eigen::AngleAxisd(Ts.linear().transpose() * T.linear()).angle();
        worst_p = std::max(worst_p, ep);
        worst_r = std::max(worst_r, er);
        EXPECT_LT(ep, 1e-9);
        EXPECT_LT(er, 1e-9);
        for (int i = 0; i < 6; ++i) {
          EXPECT_GE(s.q[i], m.lower_limit_rad[i]);
          EXPECT_LE(s.q[i], m.upper_limit_rad[i]);
        }
        double d = 0;
        for (int i = 0; i < 6; ++i) d = std::max(d, AngleDistance(s.q[i], q[i]));
        if (d < 1e-7) match = true;
      }
      const bool near_singular = std::abs(std::sin(q[4])) < 1e-3 || std::abs(std::sin(q[2])) < 1e-3;
      if (!near_singular) {
        ++regular;
        if (match) ++found;
        EXPECT_TRUE(match) << name << " q = " << q.transpose();
      }
    }
    EXPECT_EQ(found, regular) << name;
    {
      char b[32];
      std::snprintf(b, sizeof b, "%.3g", worst_p);
      RecordProperty(name + "_worst_position_m", b);
    }
    {
      char b[32];
      std::snprintf(b, sizeof b, "%.3g", worst_r);
      RecordProperty(name + "_worst_rotation_rad", b);
    }
  }
}

// A regular pose has all 8 branches, each a distinct configuration with the branch it claims.
TEST(InverseKinematics, EightDistinctBranchesAtARegularPose) {
  const RobotModel m = BuiltInRobot("ur5");
  Joints q;
  q << 0.1, -1.2, 1.3, -0.5, 1.1, 0.3;
  const std::vector<IkSolution> sols = InverseKinematics(m, TcpPose(m, q));
  ASSERT_EQ(sols.size(), 8u);
  for (size_t i = 0; i < sols.size(); ++i) {
    EXPECT_EQ(sols[i].branch, static_cast<int>(i));
    EXPECT_EQ(sols[i].status, IkStatus::kOk);
    EXPECT_EQ(std::sin(sols[i].q[4]) < 0, (sols[i].branch & 4) != 0);
    for (size_t j = 0; j < i; ++j) EXPECT_GT((sols[i].q - sols[j].q).norm(), 1e-3);
  }
}

TEST(InverseKinematics, BranchNamesRoundTrip) {
  for (Branch b = 0; b < kBranchCount; ++b) EXPECT_EQ(ParseBranch(BranchName(b)), b);
  EXPECT_EQ(BranchName(0), "left-up-noflip");
  EXPECT_EQ(ParseBranch("sideways"), -1);
}

TEST(InverseKinematics, WristSingularGivesStatusNotNaN) {
  const RobotModel m = BuiltInRobot("ur5");
  Joints q;
  q << 0.3, -1.0, 1.2, 0.4, 0.0, 0.7;  // q5 = 0: axes 4 and 6 aligned
  const Eigen::Isometry3d T = TcpPose(m, q);
  const std::vector<IkSolution> sols = InverseKinematics(m, T);
  ASSERT_FALSE(sols.empty());
  int wrist = 0;
  for (const IkSolution& s : sols) {
    ASSERT_TRUE(s.q.allFinite());
    if (s.status == IkStatus::kWristSingular) {
      ++wrist;
      // Only q4 + q6 is defined; FK still reproduces the pose.
      EXPECT_LT((TcpPose(m, s.q).translation() - T.translation()).norm(), 1e-9);
    }
  }
  EXPECT_GE(wrist, 1);
}

TEST(InverseKinematics, ElbowStretchedGivesStatus) {
  const RobotModel m = BuiltInRobot("ur5");
  Joints q;
  q << 0.3, -0.8, 0.0, 0.4, 1.0, 0.7;  // q3 = 0: arm stretched
  const std::vector<IkSolution> sols = InverseKinematics(m, TcpPose(m, q));
  ASSERT_FALSE(sols.empty());
  bool elbow = false;
  for (const IkSolution& s : sols) {
    ASSERT_TRUE(s.q.allFinite());
    elbow = elbow || s.status == IkStatus::kElbowSingular;
  }
  EXPECT_TRUE(elbow);
}

TEST(InverseKinematics, OutOfReachReturnsNothing) {
  const RobotModel m = BuiltInRobot("ur5");
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() << 2.0, 0.5, 0.3;  // 2 m away: beyond the UR5's 0.85 m reach
  EXPECT_TRUE(InverseKinematics(m, T).empty());
  T.translation() << 0.0, 0.0, 0.3;  // on the base axis: inside the shoulder cylinder
  T.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (const IkSolution& s : InverseKinematics(m, T)) EXPECT_TRUE(s.q.allFinite());
  Eigen::Isometry3d bad = Eigen::Isometry3d::Identity();
  bad.translation() << NAN, 0, 0;
  EXPECT_TRUE(InverseKinematics(m, bad).empty());
}

TEST(InverseKinematics, NarrowJointLimitsAreRespectedOrFlagged) {
  RobotModel m = BuiltInRobot("ur5");
  for (int i = 0; i < 6; ++i) {
    m.lower_limit_rad[i] = -0.5;
    m.upper_limit_rad[i] = 0.5;
  }
  Joints q;
  q << 0.1, -1.2, 1.3, -0.5, 1.1, 0.3;
  for (const IkSolution& s : InverseKinematics(m, TcpPose(m, q))) {
    bool inside = true;
    for (int i = 0; i < 6; ++i) inside = inside && s.q[i] >= -0.5 && s.q[i] <= 0.5;
    EXPECT_EQ(inside, s.status == IkStatus::kOk) << BranchName(s.branch);
    EXPECT_NE(s.status, IkStatus::kOk);  // q2 = -1.2 cannot be within +-0.5
  }
}

// BranchIkStatuses (status only, no joint values where limits span full turns) gives exactly the status
// InverseKinematics without verification gives every branch: on random poses of every model, on
// poses near the singularities and out of reach, with the default limits and with narrow ones (where
// it falls back to solving everything).
TEST(InverseKinematics, BranchStatusesEqualFullSolutions) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), offset(-0.4, 0.4);
  for (const std::string& name : BuiltInRobotNames()) {
    for (bool narrow : {false, true}) {
      RobotModel m = BuiltInRobot(name);
      if (narrow) {
        for (int i = 0; i < 6; ++i) {
          m.lower_limit_rad[i] = -2.5;
          m.upper_limit_rad[i] = 2.0;
        }
      }
      IkOptions unverified;
      unverified.verify = false;
      int compared = 0;
      for (int trial = 0; trial < 3000; ++trial) {
        Joints q;
        for (int i = 0; i < 6; ++i) q[i] = angle(rng);
        if (trial % 3 == 1) q[4] = 1e-10;  // wrist singular
        if (trial % 3 == 2) q[2] = 1e-10;  // elbow stretched
        Eigen::Isometry3d T = TcpPose(m, q);
        if (trial % 7 == 0) T.translation() += Eigen::Vector3d(offset(rng), offset(rng), offset(rng)) * 3;
        std::array<IkStatus, kBranchCount> expected;
        expected.fill(IkStatus::kUnreachable);
        for (const IkSolution& s : InverseKinematics(m, T, unverified)) expected[s.branch] = s.status;
        const std::array<IkStatus, kBranchCount> got = BranchIkStatuses(m, T);
        for (int b = 0; b < kBranchCount; ++b) {
          ASSERT_EQ(got[b], expected[b])
              << name << (narrow ? " narrow" : "") << " trial " << trial << " " << BranchName(b);
          ++compared;
        }
      }
      EXPECT_EQ(compared, 3000 * kBranchCount);
    }
  }
}

}  // namespace
}  // namespace surfcap
