#include "kinematics/arms/forward_kinematics.h"

#include <gtest/gtest.h>

#include <random>

namespace surfcap {
namespace {

// Reference values computed independently of this code (from Universal Robots' DH table), 9 digits:
// tolerance 1e-9 m.
TEST(ForwardKinematics, Ur5ReferencePoses) {
  const RobotModel ur5 = BuiltInRobot("ur5");
  struct Case {
    Joints q;
    Eigen::Vector3d p, z;
  };
  std::vector<Case> cases(3);
  cases[0].q << 0, 0, 0, 0, 0, 0;
  cases[0].p << -0.817250000, -0.475950000, -0.005491000;
  cases[0].z << 0, -1, 0;
  cases[1].q << 0.1, -1.2, 1.3, -0.5, 1.1, 0.3;
  cases[1].p << -0.850326443, -0.362229691, 0.486236385;
  cases[1].z << -0.771471424, -0.533278923, 0.347052493;
  cases[2].q << -1.570796327, -1.570796327, 1.570796327, -1.570796327, -1.570796327, 0;
  cases[2].p << -0.109150000, 0.486900000, 0.147359000;
  cases[2].z << 0, 0, -1;
  for (const Case& c : cases) {
    const Eigen::Isometry3d T = TcpPose(ur5, c.q);
    EXPECT_LT((T.translation() - c.p).norm(), 2e-9) << c.q.transpose();
    EXPECT_LT((T.linear().col(2) - c.z).norm(), 2e-9) << c.q.transpose();
  }
}

// Zero pose by hand from the DH table: with all q = 0 the arm lies along base -x (a2, a3 < 0),
// the wrist offsets d4 and d6 along -y and... : flange at (a2 + a3, -(d4 + d6), d1 - d5).
TEST(ForwardKinematics, ZeroPoseByHandForEveryModel) {
  for (const std::string& name : BuiltInRobotNames()) {
    RobotModel m = BuiltInRobot(name);
    if (m.structure != RobotStructure::kUr) continue;  // OPW arms: opw_kinematics_test.cc
    m.flange_from_tcp = Eigen::Isometry3d::Identity();
    const LinkFrames f = ForwardKinematics(m, Joints::Zero());
    const Eigen::Vector3d expected(m.a_m[1] + m.a_m[2], -(m.d_m[3] + m.d_m[5]), m.d_m[0] - m.d_m[4]);
    EXPECT_LT((f.base_from_tcp.translation() - expected).norm(), 1e-12) << name;
    // Frame 1 sits at height d1 on the base axis; the elbow at (a2, 0, d1).
    EXPECT_LT((f.point_in_base[1] - Eigen::Vector3d(0, 0, m.d_m[0])).norm(), 1e-15);
    EXPECT_LT((f.point_in_base[2] - Eigen::Vector3d(m.a_m[1], 0, m.d_m[0])).norm(), 1e-15);
    EXPECT_LT((f.base_from_tcp.linear().col(2) - Eigen::Vector3d(0, -1, 0)).norm(), 1e-12);
  }
}

// A hand-checked pose: q2 = -pi/2 raises the upper arm straight up (a2 < 0 along -x rotated by -90 deg
// about z1 = -y... ): elbow at (0, 0, d1 - a2).
TEST(ForwardKinematics, UpperArmUp) {
  const RobotModel m = BuiltInRobot("ur5");
  Joints q = Joints::Zero();
  q[1] = -M_PI / 2;
  const LinkFrames f = ForwardKinematics(m, q);
  EXPECT_LT((f.point_in_base[2] - Eigen::Vector3d(0, 0, m.d_m[0] - m.a_m[1])).norm(), 1e-12);
  EXPECT_LT((f.point_in_base[3] - Eigen::Vector3d(0, 0, m.d_m[0] - m.a_m[1] - m.a_m[2])).norm(), 1e-12);
}

Eigen::Vector3d RotationVector(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.angle() * aa.axis();
}

// J against central differences of FK, h = 1e-6: truncation O(h^2) ~ 1e-12, rounding ~ 1e-16 / h
// = 1e-10; the tolerance 1e-8 (well under sqrt(h) = 1e-3) leaves margin.
TEST(GeometricJacobian, MatchesCentralDifferences) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  const double h = 1e-6;
  for (const std::string& name : BuiltInRobotNames()) {
    const RobotModel m = BuiltInRobot(name);
    for (int trial = 0; trial < 50; ++trial) {
      Joints q;
      for (int i = 0; i < 6; ++i) q[i] = angle(rng);
      const Matrix6d J = GeometricJacobian(m, q);
      const Eigen::Isometry3d T0 = TcpPose(m, q);
      for (int i = 0; i < 6; ++i) {
        Joints qp = q, qm = q;
        qp[i] += h;
        qm[i] -= h;
        const Eigen::Isometry3d Tp = TcpPose(m, qp), Tm = TcpPose(m, qm);
        const Eigen::Vector3d v = (Tp.translation() - Tm.translation()) / (2 * h);
        // Angular velocity in base axes: log(R(q+h) R(q-h)^T) / 2h.
        const Eigen::Vector3d w = RotationVector(Tp.linear() * Tm.linear().transpose()) / (2 * h);
        EXPECT_LT((J.block<3, 1>(0, i) - v).norm(), 1e-8) << name << " joint " << i;
        EXPECT_LT((J.block<3, 1>(3, i) - w).norm(), 1e-8) << name << " joint " << i;
      }
      (void)T0;
    }
  }
}

}  // namespace
}  // namespace surfcap
