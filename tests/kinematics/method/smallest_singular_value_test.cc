#include "kinematics/method/smallest_singular_value.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <Eigen/SVD>
#include <random>

namespace surfcap {
namespace {

Matrix6d RandomOrthogonal(std::mt19937& rng) {
  std::normal_distribution<double> n;
  Matrix6d m;
  for (int i = 0; i < 36; ++i) m(i) = n(rng);
  return Eigen::HouseholderQR<Matrix6d>(m).householderQ();
}

// J = U diag(sigma) V^T with chosen singular values.
Matrix6d WithSingularValues(std::mt19937& rng, const Eigen::Matrix<double, 6, 1>& sigma) {
  return RandomOrthogonal(rng) * sigma.asDiagonal() * RandomOrthogonal(rng).transpose();
}

// Forming J^T J costs accuracy near singularity: error ~ eps sigma_max^2 / sigma_min. Bound: 50x that
// plus 1e-13 sigma_max (measured worst: see the printed figures).
double Bound(double sigma_max, double sigma_min) {
  return 1e-13 * sigma_max + 50 * 2.2e-16 * sigma_max * sigma_max / std::max(sigma_min, 1e-300);
}

TEST(SmallestSingularValue, MatchesJacobiSvdOnRandomMatrices) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n;
  double worst = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    Matrix6d J;
    for (int i = 0; i < 36; ++i) J(i) = n(rng);
    const Eigen::Matrix<double, 6, 1> s = Eigen::JacobiSVD<Matrix6d>(J).singularValues();
    const double got = SmallestSingularValue(J);
    worst = std::max(worst, std::abs(got - s[5]) / Bound(s[0], s[5]));
    ASSERT_NEAR(got, s[5], Bound(s[0], s[5])) << "trial " << trial;
  }
  RecordProperty("worst_error_over_bound", std::to_string(worst));
}

TEST(SmallestSingularValue, NearSingularClusteredAndRankDeficient) {
  std::mt19937 rng(11);
  Eigen::Matrix<double, 6, 1> sigma;
  // Approaching a singularity.
  for (double smallest : {1e-2, 1e-3, 1e-4, 1e-5, 1e-6}) {
    sigma << 1.3, 0.9, 0.5, 0.3, 0.1, smallest;
    for (int t = 0; t < 50; ++t) {
      const Matrix6d J = WithSingularValues(rng, sigma);
      EXPECT_NEAR(SmallestSingularValue(J), smallest, Bound(1.3, smallest)) << smallest;
    }
  }
  // Equal and nearly equal singular values (Newton's slowest case: a near-multiple root).
  for (const auto& s : {Eigen::Matrix<double, 6, 1>::Constant(0.7).eval(),
                        (Eigen::Matrix<double, 6, 1>() << 1, 1, 1, 0.2, 0.2 + 1e-9, 0.2).finished(),
                        (Eigen::Matrix<double, 6, 1>() << 2, 0.5, 0.5, 0.5, 0.5, 0.5).finished()}) {
    for (int t = 0; t < 50; ++t) {
      const Matrix6d J = WithSingularValues(rng, s);
      EXPECT_NEAR(SmallestSingularValue(J), s.minCoeff(), Bound(s.maxCoeff(), s.minCoeff()));
    }
  }
  // Exactly singular: the result is the square root of rounding noise, ~1e-8 sigma_max.
  sigma << 1.3, 0.9, 0.5, 0.3, 0.1, 0;
  for (int t = 0; t < 50; ++t) EXPECT_LT(SmallestSingularValue(WithSingularValues(rng, sigma)), 1e-7);
  EXPECT_EQ(SmallestSingularValue(Matrix6d::Zero()), 0);
  EXPECT_NEAR(SmallestSingularValue(Matrix6d::Identity() * 3), 3, 1e-14);
  EXPECT_NEAR(
      SmallestSingularValue(Eigen::Matrix<double, 6, 1>(4, 3, 5, 2, 9, 6).asDiagonal().toDenseMatrix()), 2,
      1e-14);
}

TEST(SmallestSingularValue, MatchesJacobiSvdOnRobotJacobians) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (const char* name : {"ur3", "ur5", "ur10", "ur10e"}) {
    const RobotModel robot = BuiltInRobot(name);
    for (int t = 0; t < 1000; ++t) {
      Joints q;
      for (int i = 0; i < 6; ++i) q[i] = angle(rng);
      const Matrix6d J = GeometricJacobian(robot, q);
      const Eigen::Matrix<double, 6, 1> s = Eigen::JacobiSVD<Matrix6d>(J).singularValues();
      ASSERT_NEAR(SmallestSingularValue(J), s[5], Bound(s[0], s[5])) << name << " q " << q.transpose();
    }
  }
}

TEST(SmallestSingularValue, NonFiniteInputGivesNaN) {
  Matrix6d J = Matrix6d::Identity();
  J(2, 3) = NAN;
  EXPECT_TRUE(std::isnan(SmallestSingularValue(J)));
}

}  // namespace
}  // namespace surfcap
