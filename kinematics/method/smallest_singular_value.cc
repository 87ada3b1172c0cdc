#include "kinematics/method/smallest_singular_value.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace surfcap {
namespace {

constexpr int kN = 6;

// Householder tridiagonalization of the symmetric a (overwritten): diagonal d, sub-diagonal e[0..4].
void Tridiagonalize(Matrix6d& a, double d[kN], double e[kN]) {
  for (int k = 0; k < kN - 2; ++k) {
    // Reflect x = a(k+1.., k) onto alpha e1.
    double norm2 = 0;
    for (int i = k + 1; i < kN; ++i) norm2 += a(i, k) * a(i, k);
    double alpha = std::sqrt(norm2);
    if (a(k + 1, k) > 0) alpha = -alpha;
    d[k] = a(k, k);
    double v[kN] = {0};
    double vv = 0;
    for (int i = k + 1; i < kN; ++i) v[i] = a(i, k);
    v[k + 1] -= alpha;
    for (int i = k + 1; i < kN; ++i) vv += v[i] * v[i];
    if (vv == 0) {  // already reduced in this column
      e[k] = a(k + 1, k);
      continue;
    }
    e[k] = alpha;
    // H S H with H = I - 2 v v^T / vv on the trailing block S: S - v q^T - q v^T.
    double p[kN] = {0}, vp = 0;
    for (int i = k + 1; i < kN; ++i) {
      for (int j = k + 1; j < kN; ++j) p[i] += a(i, j) * v[j];
      p[i] *= 2 / vv;
      vp += v[i] * p[i];
    }
    const double K = vp / vv;
    double q[kN] = {0};
    for (int i = k + 1; i < kN; ++i) q[i] = p[i] - K * v[i];
    for (int i = k + 1; i < kN; ++i) {
      for (int j = k + 1; j < kN; ++j) a(i, j) -= v[i] * q[j] + q[i] * v[j];
    }
  }
  d[kN - 2] = a(kN - 2, kN - 2);
  d[kN - 1] = a(kN - 1, kN - 1);
  e[kN - 2] = a(kN - 1, kN - 2);
  e[kN - 1] = 0;
}

// Smallest eigenvalue of the tridiagonal (d, e) by Newton's method on det(T - x I) from x0 below it.
double SmallestTridiagonalEigenvalue(const double d[kN], const double e[kN], double x) {
  for (int iteration = 0; iteration < 300; ++iteration) {
    // p_i = det of the leading i x i block of T - x I, and its derivative, by the three-term recurrence.
    double p_prev = 1, p = d[0] - x, dp_prev = 0, dp = -1;
    for (int i = 1; i < kN; ++i) {
      const double e2 = e[i - 1] * e[i - 1];
      const double p_next = (d[i] - x) * p - e2 * p_prev;
      const double dp_next = (d[i] - x) * dp - p - e2 * dp_prev;
      p_prev = p;
      p = p_next;
      dp_prev = dp;
      dp = dp_next;
    }
    if (p == 0 || dp == 0) return x;
    const double step = -p / dp;
    if (!(step > 1e-16 * std::abs(x))) return step > 0 ? x + step : x;  // converged (or rounding noise)
    x += step;
  }
  return x;
}

}  // namespace

double SmallestSingularValue(const Matrix6d& J) {
  if (!J.allFinite()) return NAN;
  Matrix6d A = J.transpose() * J;
  const double scale = A.diagonal().maxCoeff();  // = max column norm^2: keeps det(T - x I) near 1
  if (!(scale > 0)) return 0;
  A /= scale;
  double d[kN], e[kN];
  Tridiagonalize(A, d, e);
  double lower = d[0];
  for (int i = 0; i < kN; ++i) {
    const double radius = (i > 0 ? std::abs(e[i - 1]) : 0.0) + std::abs(e[i]);
    lower = std::min(lower, d[i] - radius);
  }
  const double lambda = SmallestTridiagonalEigenvalue(d, e, lower);
  return std::sqrt(std::max(0.0, lambda * scale));
}

bool SmallestSingularValueAtLeast(const Matrix6d& J, double threshold) {
  if (!(threshold > 0) || !J.allFinite()) return true;
  const Matrix6d A = J.transpose() * J - threshold * threshold * Matrix6d::Identity();
  return Eigen::LLT<Matrix6d>(A).info() == Eigen::Success;
}

}  // namespace surfcap
