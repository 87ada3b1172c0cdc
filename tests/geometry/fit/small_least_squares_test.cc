#include "geometry/fit/small_least_squares.h"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <Eigen/QR>
#include <cmath>
#include <random>
#include <stdexcept>

namespace surfcap {
namespace {

using Matrix = Eigen::MatrixXd;

// Copies A and b into a system for SolveLeastSquares.
SmallLeastSquares SystemOf(const Matrix& A, const Eigen::VectorXd& b) {
  SmallLeastSquares s;
  s.rows = static_cast<int>(A.rows());
  s.columns = static_cast<int>(A.cols());
  for (int j = 0; j < s.columns; ++j) {
    for (int i = 0; i < s.rows; ++i) s.a[j][i] = A(i, j);
  }
  for (int i = 0; i < s.rows; ++i) s.b[i] = b(i);
  return s;
}

struct Reference {
  Eigen::VectorXd x;
  double condition = 0;
  int rank = 0;
};

// Eigen's ColPivHouseholderQR, the algorithm SolveLeastSquares reproduces.
Reference EigenSolution(const Matrix& A, const Eigen::VectorXd& b) {
  const Eigen::ColPivHouseholderQR<Matrix> qr(A);
  const Eigen::VectorXd d = qr.matrixQR().diagonal().cwiseAbs();
  return {qr.solve(b), d.minCoeff() > 0 ? d.maxCoeff() / d.minCoeff() : INFINITY,
          static_cast<int>(qr.nonzeroPivots())};
}

// The scaled jet monomials x^(k-i) y^i / (i! (k-i)!) of degree <= d at scattered points in
// [-1, 1]^2, as the jet fits build them.
Matrix Vandermonde(int rows, int degree, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  const double inverse_factorial[5] = {1, 1, 0.5, 1.0 / 6, 1.0 / 24};
  Matrix M(rows, (degree + 1) * (degree + 2) / 2);
  for (int r = 0; r < rows; ++r) {
    const double x = u(rng), y = u(rng);
    for (int k = 0; k <= degree; ++k) {
      for (int i = 0; i <= k; ++i) {
        M(r, k * (k + 1) / 2 + i) =
            std::pow(x, k - i) * std::pow(y, i) * inverse_factorial[i] * inverse_factorial[k - i];
      }
    }
  }
  return M;
}

// Backward-stable solvers of one system differ in x by about condition * epsilon * |x|; 100
// epsilons cover the different summation orders (Eigen vectorises its dot products and blocks its
// triangular solve).
double Tolerance(double condition) { return 100 * condition * std::numeric_limits<double>::epsilon(); }

// Random dense systems of every shape, 1..15 unknowns and up to 128 equations: the solution, the
// condition estimate and the rank agree with Eigen's.
TEST(SmallLeastSquares, AgreesWithEigenOnRandomSystems) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g;
  double worst = 0;
  int systems = 0;
  for (int cols = 1; cols <= kLeastSquaresMaxColumns; ++cols) {
    for (int rows : {cols, cols + 1, 2 * cols, 32, 77, kLeastSquaresMaxRows}) {
      if (rows < cols || rows > kLeastSquaresMaxRows) continue;
      Matrix A(rows, cols);
      Eigen::VectorXd b(rows);
      for (int i = 0; i < rows; ++i) {
        b(i) = g(rng);
        for (int j = 0; j < cols; ++j) A(i, j) = g(rng) * std::pow(10.0, j % 4);  // unequal column scales
      }
      const Reference ref = EigenSolution(A, b);
      SmallLeastSquares s = SystemOf(A, b);
      const LeastSquaresSolution got = SolveLeastSquares(s);
      ASSERT_EQ(got.rank, ref.rank) << rows << " x " << cols;
      const double error = (got.x.head(cols) - ref.x).norm() / ref.x.norm();
      EXPECT_LT(error, Tolerance(ref.condition)) << rows << " x " << cols;
      EXPECT_NEAR(got.condition / ref.condition, 1, 1e-12) << rows << " x " << cols;
      EXPECT_TRUE((got.x.tail(kLeastSquaresMaxColumns - cols).array() == 0).all());
      worst = std::max(worst, error / Tolerance(ref.condition));
      ++systems;
    }
  }
  EXPECT_GT(systems, 80);
  std::printf("%d systems: worst difference from Eigen %.3g of the tolerance\n", systems, worst);
}

// The jet fits' own systems, degrees 2..4, 6..128 points: the same solution and condition as Eigen,
// and an exact polynomial is recovered to rounding.
TEST(SmallLeastSquares, AgreesWithEigenOnJetSystems) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  for (int degree = 2; degree <= 4; ++degree) {
    const int cols = (degree + 1) * (degree + 2) / 2;
    for (int rows : {cols, cols + 3, 32, 64, kLeastSquaresMaxRows}) {
      const Matrix M = Vandermonde(rows, degree, rng);
      Eigen::VectorXd coefficients(cols);
      for (int j = 0; j < cols; ++j) coefficients(j) = g(rng);
      Eigen::VectorXd z = M * coefficients;
      const Reference exact = EigenSolution(M, z);
      SmallLeastSquares s = SystemOf(M, z);
      const LeastSquaresSolution got = SolveLeastSquares(s);
      ASSERT_EQ(got.rank, cols);
      EXPECT_LT((got.x.head(cols) - coefficients).norm() / coefficients.norm(), Tolerance(exact.condition))
          << "degree " << degree << ", " << rows << " points";
      // With noise the least-squares solution is not the polynomial; it still agrees with Eigen's.
      for (int i = 0; i < rows; ++i) z(i) += 1e-3 * g(rng);
      const Reference noisy = EigenSolution(M, z);
      SmallLeastSquares t = SystemOf(M, z);
      const LeastSquaresSolution got_noisy = SolveLeastSquares(t);
      EXPECT_LT((got_noisy.x.head(cols) - noisy.x).norm() / noisy.x.norm(), Tolerance(noisy.condition));
      EXPECT_NEAR(got_noisy.condition / noisy.condition, 1, 1e-12);
    }
  }
}

// A zero column: Eigen's rank rule, its zero for the dropped unknown and an infinite condition
// estimate. A repeated column: whether its residual pivot (~1e-16 of the others) falls under the
// rank threshold is rounding, so only the condition estimate is checked: past the fits' 1e12 limit
// for both.
TEST(SmallLeastSquares, RankDeficientSystemsAsEigen) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  Matrix A(20, 5);
  Eigen::VectorXd b(20);
  for (int i = 0; i < 20; ++i) {
    for (int j = 0; j < 5; ++j) A(i, j) = g(rng);
    b(i) = g(rng);
  }
  A.col(2).setZero();
  const Reference ref = EigenSolution(A, b);
  SmallLeastSquares s = SystemOf(A, b);
  const LeastSquaresSolution got = SolveLeastSquares(s);
  EXPECT_EQ(ref.rank, 4);
  EXPECT_EQ(got.rank, 4);
  EXPECT_TRUE(std::isinf(got.condition));
  EXPECT_EQ(got.x(2), 0);
  EXPECT_LT((got.x.head(5) - ref.x).norm() / ref.x.norm(), 1e-13);

  A.col(2) = A.col(1);
  SmallLeastSquares repeated = SystemOf(A, b);
  EXPECT_GT(SolveLeastSquares(repeated).condition, 1e12);
  EXPECT_GT(EigenSolution(A, b).condition, 1e12);
}

TEST(SmallLeastSquares, RefusesBadShapes) {
  SmallLeastSquares s;
  s.rows = 3;
  s.columns = 4;  // fewer equations than unknowns
  EXPECT_THROW(SolveLeastSquares(s), std::invalid_argument);
  s.rows = kLeastSquaresMaxRows + 1;
  s.columns = 3;
  EXPECT_THROW(SolveLeastSquares(s), std::invalid_argument);
  s.rows = 20;
  s.columns = 0;
  EXPECT_THROW(SolveLeastSquares(s), std::invalid_argument);
}

// The variance factor w^T (A^T A)^-1 w against the explicit inverse of the Gram matrix, on random
// tall systems with columns of very different scales (as the jet's monomials): agreement to 1e-9
// relative, where the Gram matrix's own inverse carries the squared condition number's rounding.
TEST(InverseGramQuadraticForm, MatchesTheExplicitInverse) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> uniform(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    const int rows = 20 + trial % 40, cols = 3 + trial % 13;
    Matrix A(rows, cols);
    for (int j = 0; j < cols; ++j) {
      for (int i = 0; i < rows; ++i) A(i, j) = uniform(random) * std::pow(2.0, j % 5);
    }
    const Eigen::VectorXd b = Eigen::VectorXd::Random(rows);
    Eigen::VectorXd w(cols);
    for (int j = 0; j < cols; ++j) w(j) = uniform(random);
    SmallLeastSquares system = SystemOf(A, b);
    const LeastSquaresSolution solution = SolveLeastSquares(system);
    const Matrix gram = A.transpose() * A;
    const double expected = w.dot(gram.inverse() * w);
    EXPECT_NEAR(InverseGramQuadraticForm(system, solution, w.data()), expected, 1e-9 * std::abs(expected))
        << "trial " << trial;
  }
}

TEST(InverseGramQuadraticForm, IsInfiniteOnARankDeficientSystem) {
  Matrix A(10, 3);
  for (int i = 0; i < 10; ++i) A.row(i) << 1, i, 2 * i;  // third column = 2 x second
  SmallLeastSquares system = SystemOf(A, Eigen::VectorXd::Ones(10));
  const LeastSquaresSolution solution = SolveLeastSquares(system);
  const double w[3] = {1, 0, 0};
  EXPECT_TRUE(std::isinf(InverseGramQuadraticForm(system, solution, w)));
}

}  // namespace
}  // namespace surfcap
