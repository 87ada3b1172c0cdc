// Least squares for the jet fits' small, tall systems (at most 128 equations, 15 unknowns): the
// column-pivoting Householder QR of Eigen's ColPivHouseholderQR (the same pivots, reflectors,
// norm downdating and rank rule), written for fixed maximum sizes, with plain loops and no
// expression templates or run-time blocking. On the jet fits' 32 x 15 systems it takes 2.6 us where
// Eigen's takes 4.2 (tests/benchmarks/jet_fit_benchmark.cc); the results agree with Eigen's to
// rounding (tests/geometry/small_least_squares_test.cc).
#pragma once

#include <Eigen/Core>

namespace surfcap {

constexpr int kLeastSquaresMaxRows = 128;
constexpr int kLeastSquaresMaxColumns = 15;

/// A system A x ~ b, column-major: column j of A is a[j][0..rows). Filled by the caller, then
/// overwritten by the solver.
struct SmallLeastSquares {
  int rows = 0, columns = 0;
  alignas(64) double a[kLeastSquaresMaxColumns][kLeastSquaresMaxRows];
  alignas(64) double b[kLeastSquaresMaxRows];
};

struct LeastSquaresSolution {
  Eigen::Matrix<double, kLeastSquaresMaxColumns, 1> x =
      Eigen::Matrix<double, kLeastSquaresMaxColumns, 1>::Zero();
  /// max |R_ii| / min |R_ii| over R's diagonal (infinity when a pivot is 0): the fits' condition estimate.
  double condition = 0;
  /// Pivots Eigen's rule counts as non-zero; the unknowns beyond them are set to 0, as Eigen does.
  int rank = 0;
  double residual_norm = 0;  ///< ||A x - b||, from Q^T b (no second pass over A).
  /// Column k of R is column permutation[k] of A.
  int permutation[kLeastSquaresMaxColumns] = {};
};

/// Solves `system` in place (1 <= columns <= rows <= kLeastSquaresMaxRows, columns <=
/// kLeastSquaresMaxColumns; otherwise throws std::invalid_argument).
LeastSquaresSolution SolveLeastSquares(SmallLeastSquares& system);

/// w^T (A^T A)^-1 w for the system `solved` by SolveLeastSquares (R is left in its upper triangle):
/// the variance of w . x per unit variance of independent errors in b. Infinity when A is rank
/// deficient and w reaches the undetermined unknowns' directions (any w, for simplicity).
double InverseGramQuadraticForm(const SmallLeastSquares& solved, const LeastSquaresSolution& solution,
                                const double* w);

}  // namespace surfcap
