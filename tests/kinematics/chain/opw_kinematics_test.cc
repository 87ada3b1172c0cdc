// OPW arms: forward kinematics against the manufacturers' ROS-Industrial URDF chains (written here from
// the URDFs' joint origins and axes, not from the OPW parameters), the closed-form IK by round trips, the
// branch names on poses whose configuration is known by construction, and the model checks.
#include "kinematics/chain/opw_kinematics.h"

#include <gtest/gtest.h>

#include <random>

#include "kinematics/arms/forward_kinematics.h"
#include "kinematics/arms/inverse_kinematics.h"
#include "tests/kinematics/test_chains.h"

namespace surfcap {
namespace {

using test::UrdfCase;
using test::UrdfCases;

RobotModel WithoutTool(RobotModel m) {
  m.flange_from_tcp = Eigen::Isometry3d::Identity();
  return m;
}

Joints RandomJoints(const RobotModel& m, std::mt19937& rng) {
  Joints q;
  for (int i = 0; i < 6; ++i)
    q[i] = std::uniform_real_distribution<double>(m.lower_limit_rad[i], m.upper_limit_rad[i])(rng);
  return q;
}

// The target: 1e-9 m / rad at 1,000 random joint vectors within the limits. Measured: ~1e-15.
TEST(OpwKinematics, ForwardKinematicsMatchesManufacturersUrdf) {
  std::mt19937 rng(3);
  for (const UrdfCase& c : UrdfCases()) {
    const RobotModel m = WithoutTool(BuiltInRobot(c.model));
    double worst = 0;
    for (int trial = 0; trial < 1000; ++trial) {
      const Joints q = RandomJoints(m, rng);
      const Eigen::Isometry3d urdf = EvaluateChain(c.chain, q).base_from_flange;
      worst = std::max(worst, (TcpPose(m, q).matrix() - urdf.matrix()).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst, 1e-9) << c.model;
  }
}

// g = sign q - offset: the geometric zero (arm straight up) is where every g vanishes, whatever the
// robot's own zero; there the flange is at (a1 + a2, b, c1 + c2 + c3 + c4), z up.
TEST(OpwKinematics, ArmStraightUpAtGeometricZero) {
  for (const char* name : {"irb2400_10", "irb6700_235_265", "kr6_r700_sixx", "kr120_r2500_pro"}) {
    const RobotModel m = WithoutTool(BuiltInRobot(name));
    Joints q;
    for (int i = 0; i < 6; ++i) q[i] = m.opw.sign[i] * m.opw.offset_rad[i];
    const Eigen::Isometry3d T = TcpPose(m, q);
    const OpwGeometry& g = m.opw;
    EXPECT_LT(
        (T.translation() - Eigen::Vector3d(g.a1_m + g.a2_m, g.b_m, g.c1_m + g.c2_m + g.c3_m + g.c4_m)).norm(),
        1e-12)
        << name;
    EXPECT_LT((T.linear().col(2) - Eigen::Vector3d::UnitZ()).norm(), 1e-12) << name;
  }
}

double AngleDistance(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

// The target: 10^4 random poses per model (joint vectors within the limits), every solution's FK
// within 1e-9, the original among the solutions (mod 2 pi: a joint with a range over one turn has two
// representatives, and the solver gives the one nearer 0). Configurations within 1e-3 of a singularity
// (|sin g5|, the elbow stretched or folded, the wrist centre near joint 1's axis) are skipped for the
// match: there the roots merge.
TEST(OpwKinematics, RoundTripTenThousandPerModel) {
  std::mt19937 rng(11);
  for (const UrdfCase& c : UrdfCases()) {
    const RobotModel m = BuiltInRobot(c.model);
    const OpwGeometry& g = m.opw;
    int regular = 0, found = 0;
    double worst = 0;
    for (int trial = 0; trial < 10000; ++trial) {
      const Joints q = RandomJoints(m, rng);
      const Eigen::Isometry3d T = TcpPose(m, q);
      const std::vector<IkSolution> sols = InverseKinematics(m, T);
      ASSERT_FALSE(sols.empty()) << c.model << " q = " << q.transpose();
      bool match = false;
      for (const IkSolution& s : sols) {
        const Eigen::Isometry3d Ts = TcpPose(m, s.q);
        worst = std::max({worst, (Ts.translation() - T.translation()).norm(),
                          Eigen::AngleAxisd(Ts.linear().transpose() * T.linear()).angle()});
        double d = 0;
        for (int i = 0; i < 6; ++i) d = std::max(d, AngleDistance(s.q[i], q[i]));
        if (d < 1e-7) match = true;
      }
      // Distance from the singularities in the arm's own angles.
      Joints arm;
      for (int i = 0; i < 6; ++i) arm[i] = g.sign[i] * q[i] - g.offset_rad[i];
      const double phi = arm[2] + std::atan2(g.a2_m, g.c3_m);
      const Eigen::Vector3d wrist =
          TcpPose(WithoutTool(m), q).translation() - g.c4_m * TcpPose(m, q).linear().col(2);
      const bool near_singular = std::abs(std::sin(arm[4])) < 1e-3 || std::abs(std::sin(phi)) < 1e-3 ||
                                 std::hypot(wrist.x(), wrist.y()) < 1e-3;
      if (near_singular) continue;
      ++regular;
      if (match) ++found;
      EXPECT_TRUE(match) << c.model << " q = " << q.transpose();
    }
    EXPECT_EQ(found, regular) << c.model;
    EXPECT_LT(worst, 1e-9) << c.model;
    EXPECT_GT(regular, 9500) << c.model;
  }
}

// Where no joint limit intervenes, a regular pose has 8 distinct solutions (the arm's own angles span
// every branch): checked on an arm whose limits are opened to +-360 deg.
TEST(OpwKinematics, EightSolutionsWithoutLimits) {
  RobotModel m = BuiltInRobot("irb2400_10");
  for (int i = 0; i < 6; ++i) {
    m.lower_limit_rad[i] = -2 * M_PI;
    m.upper_limit_rad[i] = 2 * M_PI;
  }
  Joints q;
  q << 0.3, 0.2, -0.4, 0.5, 0.7, -0.2;
  const std::vector<IkSolution> sols = InverseKinematics(m, TcpPose(m, q));
  ASSERT_EQ(sols.size(), 8u);
  for (int b = 0; b < 8; ++b) {
    EXPECT_EQ(sols[b].branch, b);
    EXPECT_EQ(sols[b].status, IkStatus::kOk) << BranchName(b, RobotStructure::kOpw);
  }
}

// Poses whose configuration is known by construction: the arm reaching forward with the upper arm up,
// the forearm level and the elbow above the shoulder-wrist line, g5 = +0.5 rad, is front-up-noflip;
// turned 180 deg about joint 1 and the arm bent over backwards to the same point it is back-*.
TEST(OpwKinematics, BranchNamesSayWhatTheyAre) {
  for (const char* name : {"irb2400_10", "kr6_r700_sixx"}) {
    const RobotModel m = BuiltInRobot(name);
    Joints arm;  // the arm's own angles
    arm << 0, 0, M_PI / 2, 0, 0.5, 0;
    Joints q;
    for (int i = 0; i < 6; ++i) q[i] = m.opw.sign[i] * (arm[i] + m.opw.offset_rad[i]);
    const auto s = InverseKinematicsOnBranch(m, TcpPose(m, q), ParseBranch("front-up-noflip"));
    ASSERT_TRUE(s.has_value()) << name;
    double d = 0;
    for (int i = 0; i < 6; ++i) d = std::max(d, AngleDistance(s->q[i], q[i]));
    EXPECT_LT(d, 1e-9) << name;
    EXPECT_EQ(BranchName(s->branch, m.structure), "front-up-noflip");
    // The flipped wrist reaches the same flange pose with g4 + pi, -g5, g6 + pi.
    const auto f = InverseKinematicsOnBranch(m, TcpPose(m, q), ParseBranch("front-up-flip"));
    ASSERT_TRUE(f.has_value());
    EXPECT_NEAR(m.opw.sign[4] * f->q[4] - m.opw.offset_rad[4], -0.5, 1e-9) << name;
  }
}

TEST(OpwKinematics, WristSingularPoseHasItsStatus) {
  const RobotModel m = BuiltInRobot("irb2400_10");
  Joints q;
  q << 0.2, 0.1, 0.3, 0.4, 0, 0.6;  // g5 = 0: joints 4 and 6 aligned
  // Only the arm configuration of q has its wrist singular: both wrist branches of it, none other.
  std::vector<Branch> singular;
  for (const IkSolution& s : InverseKinematics(m, TcpPose(m, q))) {
    if (s.status == IkStatus::kWristSingular) singular.push_back(s.branch);
  }
  ASSERT_EQ(singular.size(), 2u);
  EXPECT_EQ(singular[0] & 3, singular[1] & 3);
}

TEST(OpwKinematics, OutOfReachHasNoSolution) {
  const RobotModel m = BuiltInRobot("kr6_r700_sixx");
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() << 2.0, 0, 0.4;
  EXPECT_TRUE(InverseKinematics(m, far).empty());
}

TEST(OpwKinematics, CheckRefusesImpossibleTables) {
  const RobotModel good = BuiltInRobot("irb2400_10");
  EXPECT_NO_THROW(good.Check());
  auto with = [&](auto change) {
    OpwGeometry g = good.opw;
    change(g);
    return OpwRobot("bad", g, {-180, -180, -180, -180, -180, -180}, {180, 180, 180, 180, 180, 180},
                    {100, 100, 100, 100, 100, 100});
  };
  EXPECT_THROW(with([](OpwGeometry& g) { g.c2_m = 0; }).Check(), std::invalid_argument);
  EXPECT_THROW(with([](OpwGeometry& g) { g.a2_m = g.c3_m = 0; }).Check(), std::invalid_argument);
  EXPECT_THROW(with([](OpwGeometry& g) { g.sign[3] = 2; }).Check(), std::invalid_argument);
  EXPECT_THROW(with([](OpwGeometry& g) { g.c1_m = NAN; }).Check(), std::invalid_argument);
  RobotModel stale = good;
  stale.opw.c3_m += 0.01;  // the chain no longer follows the geometry
  EXPECT_THROW(stale.Check(), std::invalid_argument);
}

}  // namespace
}  // namespace surfcap
