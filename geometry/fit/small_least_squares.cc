#include "geometry/fit/small_least_squares.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace surfcap {
namespace {

// Sums in four independent running sums: one chain would wait on every addition (the compiler may
// not reorder floating-point sums), which made the solve 1.4x slower.
double Dot(const double* x, const double* y, int n) {
  double s0 = 0, s1 = 0, s2 = 0, s3 = 0;
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    s0 += x[i] * y[i];
    s1 += x[i + 1] * y[i + 1];
    s2 += x[i + 2] * y[i + 2];
    s3 += x[i + 3] * y[i + 3];
  }
  for (; i < n; ++i) s0 += x[i] * y[i];
  return (s0 + s1) + (s2 + s3);
}

double SquaredNorm(const double* x, int n) { return Dot(x, x, n); }

// y -= tau * (y[0] + v . y[1..n)) * [1; v]: the reflector I - tau [1; v] [1; v]^T applied to y.
void ApplyReflector(const double* v, double tau, double* y, int n) {
  const double s = tau * (y[0] + Dot(v + 1, y + 1, n - 1));
  y[0] -= s;
  for (int i = 1; i < n; ++i) y[i] -= s * v[i];
}

}  // namespace

LeastSquaresSolution SolveLeastSquares(SmallLeastSquares& system) {
  const int rows = system.rows, cols = system.columns;
  if (cols < 1 || cols > kLeastSquaresMaxColumns || rows < cols || rows > kLeastSquaresMaxRows) {
    throw std::invalid_argument(
        "SolveLeastSquares: a system of 1..15 unknowns and up to 128 equations, not fewer");
  }
  auto& a = system.a;
  const int size = cols;  // min(rows, cols)
  double norms_updated[kLeastSquaresMaxColumns], norms_direct[kLeastSquaresMaxColumns];
  int permutation[kLeastSquaresMaxColumns];
  for (int j = 0; j < cols; ++j) {
    norms_direct[j] = norms_updated[j] = std::sqrt(SquaredNorm(a[j], rows));
    permutation[j] = j;
  }
  constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
  const double largest_norm = *std::max_element(norms_updated, norms_updated + cols);
  const double threshold_helper = (largest_norm * kEpsilon) * (largest_norm * kEpsilon) / rows;
  const double norm_downdate_threshold = std::sqrt(kEpsilon);
  LeastSquaresSolution out;
  out.rank = size;
  double diagonal[kLeastSquaresMaxColumns];
  for (int k = 0; k < size; ++k) {
    // The column of largest remaining norm (the first of equals) becomes column k.
    int biggest = k;
    for (int j = k + 1; j < cols; ++j) {
      if (norms_updated[j] > norms_updated[biggest]) biggest = j;
    }
    if (out.rank == size && norms_updated[biggest] * norms_updated[biggest] < threshold_helper * (rows - k)) {
      out.rank = k;
    }
    if (biggest != k) {
      std::swap_ranges(a[k], a[k] + rows, a[biggest]);
      std::swap(norms_updated[k], norms_updated[biggest]);
      std::swap(norms_direct[k], norms_direct[biggest]);
      std::swap(permutation[k], permutation[biggest]);
    }
    // The reflector that maps a[k][k..rows) onto beta e_0; its essential part replaces the column's
    // tail.
    double* column = a[k] + k;
    const int length = rows - k;
    const double tail = SquaredNorm(column + 1, length - 1), c0 = column[0];
    double tau = 0, beta = c0;
    if (tail > std::numeric_limits<double>::min()) {
      beta = std::sqrt(c0 * c0 + tail);
      if (c0 >= 0) beta = -beta;
      const double inverse = 1 / (c0 - beta);
      for (int i = 1; i < length; ++i) column[i] *= inverse;
      tau = (beta - c0) / beta;
    } else {
      for (int i = 1; i < length; ++i) column[i] = 0;
    }
    column[0] = beta;
    diagonal[k] = std::abs(beta);
    if (tau != 0) {
      for (int j = k + 1; j < cols; ++j) ApplyReflector(column, tau, a[j] + k, length);
      ApplyReflector(column, tau, system.b + k, length);
    }
    // The remaining columns' norms below row k, downdated (LAPACK's xGEQP3, as Eigen does).
    for (int j = k + 1; j < cols; ++j) {
      if (norms_updated[j] == 0) continue;
      double t = std::abs(a[j][k]) / norms_updated[j];
      t = std::max((1 + t) * (1 - t), 0.0);
      const double ratio = norms_updated[j] / norms_direct[j];
      if (t * ratio * ratio <= norm_downdate_threshold) {
        norms_direct[j] = norms_updated[j] = std::sqrt(SquaredNorm(a[j] + k + 1, rows - k - 1));
      } else {
        norms_updated[j] *= std::sqrt(t);
      }
    }
  }
  const double smallest = *std::min_element(diagonal, diagonal + size);
  out.condition = smallest > 0 ? *std::max_element(diagonal, diagonal + size) / smallest
                               : std::numeric_limits<double>::infinity();
  // R x' = (Q^T b) on the non-zero pivots, back to front; x = x' in the original column order.
  double c[kLeastSquaresMaxColumns];
  for (int i = out.rank - 1; i >= 0; --i) {
    double s = system.b[i];
    for (int j = i + 1; j < out.rank; ++j) s -= a[j][i] * c[j];
    c[i] = s / a[i][i];
  }
  for (int i = 0; i < out.rank; ++i) out.x[permutation[i]] = c[i];
  std::copy(permutation, permutation + cols, out.permutation);
  // Q^T b below the pivots is what no combination of the columns reaches: the residual.
  out.residual_norm = std::sqrt(SquaredNorm(system.b + out.rank, rows - out.rank));
  return out;
}

double InverseGramQuadraticForm(const SmallLeastSquares& solved, const LeastSquaresSolution& solution,
                                const double* w) {
  const int cols = solved.columns;
  if (solution.rank < cols) return std::numeric_limits<double>::infinity();
  // A P = Q R, so w^T (A^T A)^-1 w = |z|^2 with R^T z = P^T w (forward substitution; R_ji = a[i][j]).
  double z[kLeastSquaresMaxColumns];
  double sum = 0;
  for (int i = 0; i < cols; ++i) {
    double s = w[solution.permutation[i]];
    for (int j = 0; j < i; ++j) s -= solved.a[i][j] * z[j];
    z[i] = s / solved.a[i][i];
    sum += z[i] * z[i];
  }
  return sum;
}

}  // namespace surfcap
