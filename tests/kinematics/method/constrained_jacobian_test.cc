#include "kinematics/method/constrained_jacobian.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>

#include "geometry/surface/surface_frame.h"
#include "geometry/surface/workpiece.h"
#include "kinematics/method/capability.h"

namespace surfcap {
namespace {

// Random non-singular configurations (smallest singular value of J above 0.05) and random surface
// records in a general (non-orthogonal) parametrisation. The identities hold to rounding; 1e-9
// relative covers condition numbers of J up to ~1e4 at double precision.
struct Fixture {
  std::mt19937 rng{2024};
  std::uniform_real_distribution<double> angle{-M_PI, M_PI};
  std::normal_distribution<double> gauss{0, 1};
  RobotModel robot = BuiltInRobot("ur5");

  Matrix6d RandomRegularJacobian() {
    for (;;) {
      Joints q;
      for (int i = 0; i < 6; ++i) q[i] = angle(rng);
      const Matrix6d J = GeometricJacobian(robot, q);
      if (Eigen::JacobiSVD<Matrix6d>(J).singularValues()[5] > 0.05) return J;
    }
  }
  Eigen::Vector3d RandomVector(double scale) {
    return scale * Eigen::Vector3d(gauss(rng), gauss(rng), gauss(rng));
  }
  SurfaceFrame RandomSurface() {
    return SurfaceFrameFromDerivatives(RandomVector(0.3), RandomVector(1), RandomVector(1), RandomVector(30),
                                       RandomVector(30), RandomVector(30));
  }
};

TEST(ConstrainedJacobian, Eq50BlockInverseEqualsInverse) {
  Fixture fx;
  for (int t = 0; t < 200; ++t) {
    const Matrix6d J = fx.RandomRegularJacobian();
    const Matrix6d inv = J.inverse();
    EXPECT_LT((BlockInverseFromStrongJacobians(J) - inv).norm(), 1e-9 * inv.norm());
  }
}

TEST(ConstrainedJacobian, Eq52StrongJacobiansDecouple) {
  Fixture fx;
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  for (int t = 0; t < 200; ++t) {
    const Matrix6d J = fx.RandomRegularJacobian();
    const Matrix6d block = BlockInverseFromStrongJacobians(J);
    const Eigen::Matrix<double, 6, 3> JTp = block.leftCols<3>(), JRp = block.rightCols<3>();
    // J_T J~_T^+ = I, J_R J~_T^+ = 0, J_T J~_R^+ = 0, J_R J~_R^+ = I.
    EXPECT_LT((J.topRows<3>() * JTp - I).norm(), 1e-9);
    EXPECT_LT((J.bottomRows<3>() * JTp).norm(), 1e-9);
    EXPECT_LT((J.topRows<3>() * JRp).norm(), 1e-9);
    EXPECT_LT((J.bottomRows<3>() * JRp - I).norm(), 1e-9);
  }
}

TEST(ConstrainedJacobian, Eqs55To59AndRank) {
  Fixture fx;
  for (int t = 0; t < 500; ++t) {
    const Matrix6d J = fx.RandomRegularJacobian();
    const SurfaceFrame s = fx.RandomSurface();
    const Matrix63d JC = AugmentedInverseJacobian(J, s.S_v, s.S_w);
    // Eq. 55 literally, from the pseudo-inverses of the strong Jacobians.
    const Matrix6d block = BlockInverseFromStrongJacobians(J);
    const Matrix63d literal =
        block.leftCols<3>() * s.S_v * s.S_v_pinv + block.rightCols<3>() * s.S_w * s.S_v_pinv;
    EXPECT_LT((JC - literal).norm(), 1e-9 * JC.norm());
    // Eq. 58: the normal component of v is mapped to zero.
    EXPECT_LT((JC * s.normal).norm(), 1e-9 * JC.norm());
    // Eq. 59: J J_C# v_C = [v_C; S_C v_C] for a tangent v_C.
    const Eigen::Vector3d v = fx.RandomVector(1);
    const Eigen::Vector3d vC = v - v.dot(s.normal) * s.normal;
    Eigen::Matrix<double, 6, 1> twist;
    twist << vC, s.S_C * vC;
    EXPECT_LT((J * (JC * vC) - twist).norm(), 1e-9 * twist.norm());
    // Rank 2: the third singular value vanishes to rounding.
    const Eigen::Vector3d sv = Eigen::JacobiSVD<Matrix63d>(JC).singularValues();
    EXPECT_LT(sv[2], 1e-10 * sv[0]);
    EXPECT_GT(sv[1], 1e-6 * sv[0]);
  }
}

// Eq. 68 (the paper's verification): the largest speed along u equals the ellipse's radius along u,
// r(u) = 1 / sqrt((u.e1)^2 sigma1^2 + (u.e2)^2 sigma2^2).
TEST(ConstrainedJacobian, Eq68EqualsEllipseRadius) {
  Fixture fx;
  for (int t = 0; t < 200; ++t) {
    const Matrix6d J = fx.RandomRegularJacobian();
    const SurfaceFrame s = fx.RandomSurface();
    const Matrix63d JC = AugmentedInverseJacobian(J, s.S_v, s.S_w);
    const VelocityEllipse e = ComputeVelocityEllipse(JC, s.normal);
    EXPECT_NEAR(e.minor_axis.dot(s.normal), 0, 1e-9);
    EXPECT_NEAR(e.major_axis.dot(s.normal), 0, 1e-9);
    EXPECT_NEAR(e.minor_axis.cross(e.major_axis).dot(s.normal), 1, 1e-9);
    for (int k = 0; k < 8; ++k) {
      const double phi = k * M_PI / 4;
      const Eigen::Vector3d u = std::cos(phi) * e.minor_axis + std::sin(phi) * e.major_axis;
      const double radius = 1 / std::hypot(std::cos(phi) * e.sigma1, std::sin(phi) * e.sigma2);
      EXPECT_NEAR(SpeedAlongDirection(JC, u), radius, 1e-9 * radius);
    }
  }
}

// A reference computed independently of this code (~9 digits): J_C# of the UR5 at WP2 (30, -40) mm with the paper's placement, from
// the exact surface. 9 significant digits in the reference: tolerance 1e-7 relative.
TEST(ConstrainedJacobian, ReferenceValueWp2) {
  const RobotModel ur5 = BuiltInRobot("ur5");
  Joints q;
  q << 1.316423215592, -0.663598431189, 0.892092775746, -1.047996034452, -1.400784043508, 2.945301714679;
  Matrix63d expected;
  expected << -5.90358898e+00, 2.16220046e+00, -9.02966823e-01,  //
      -4.64038210e+00, -6.86269467e+00, -7.94357657e+00,         //
      9.27109016e+00, 8.49906100e+00, 1.14672112e+01,            //
      -4.95915191e+00, -7.51178166e+00, -8.63935132e+00,         //
      1.13277110e+01, -4.20624391e+00, 1.68406259e+00,           //
      -4.19660436e+00, 2.55145480e+00, 2.15171411e-01;
  // The part frame is only translated (origin at (0, -525, -97) mm), so the part's S_v and S_w are
  // already in base axes.
  const SurfaceFrame s = WorkpieceSurfaceFrame(Workpiece::kWp2, 0.030, -0.040);
  const Eigen::Isometry3d T = TcpPose(ur5, q);
  EXPECT_LT((T.translation() - Eigen::Vector3d(0.030000000, -0.565000000, -0.066710484)).norm(), 2e-9);
  EXPECT_LT((T.linear().col(2) + Eigen::Vector3d(-0.333038544, -0.608520449, 0.720269527)).norm(), 2e-9);
  EXPECT_LT((s.normal - Eigen::Vector3d(-0.333038544, -0.608520449, 0.720269527)).norm(), 2e-9);
  const Matrix63d JC = AugmentedInverseJacobian(GeometricJacobian(ur5, q), s.S_v, s.S_w);
  EXPECT_LT((JC - expected).cwiseAbs().maxCoeff(), 1e-7 * expected.cwiseAbs().maxCoeff()) << JC;
  const VelocityEllipse e = ComputeVelocityEllipse(JC, s.normal);
  EXPECT_NEAR(e.major_m_s(), 0.07350194, 1e-8);
  EXPECT_NEAR(e.minor_m_s(), 0.04064468, 1e-8);
  EXPECT_NEAR(0.5 * (e.major_m_s() + e.minor_m_s()), 0.05707331, 1e-8);
  const Eigen::Vector3d sc = Eigen::JacobiSVD<Eigen::Matrix3d>(s.S_C).singularValues();
  EXPECT_NEAR(sc[0], 16.53725336, 1e-7);
  EXPECT_NEAR(sc[1], 7.62399954, 1e-7);
}

}  // namespace
}  // namespace surfcap
