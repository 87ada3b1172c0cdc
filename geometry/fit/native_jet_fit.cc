#include "geometry/fit/native_jet_fit.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "geometry/fit/neighbourhood_check.h"
#include "geometry/fit/small_least_squares.h"

namespace surfcap {

MongeForm MongeFromCoefficients(const Eigen::Matrix<double, 15, 1>& A) {
  // Monge basis: normal (-A1, -A2, 1), Weingarten map in the orthonormal basis of the tangent plane.
  const Eigen::Vector3d Xu(1, 0, A[1]), Xv(0, 1, A[2]);
  MongeForm out;
  Eigen::Vector3d& normal = out.normal;
  normal = Eigen::Vector3d(-A[1], -A[2], 1);
  const double norm2 = normal.squaredNorm();
  normal /= std::sqrt(norm2);
  const double e = 1 + A[1] * A[1], f = A[1] * A[2], g = 1 + A[2] * A[2], l = A[3], m = A[4], nn = A[5];
  const double denominator = std::sqrt(norm2) * norm2;
  Eigen::Matrix2d W;
  W << (g * l - f * m) / denominator, (g * m - f * nn) / denominator, (e * m - f * l) / denominator,
      (e * nn - f * m) / denominator;
  const Eigen::Vector3d Y = Xu.normalized();
  const Eigen::Vector3d Zt = (Xv - Xu.dot(Xv) * Xu / Xu.squaredNorm()).normalized();
  // Change of basis (Xu, Xv) -> (Y, Zt): columns of C are Y and Zt in (Xu, Xv) coordinates.
  Eigen::Matrix2d C;
  C << 1 / Xu.norm(), -Xu.dot(Xv) / (Xu.squaredNorm() * (Xv - Xu.dot(Xv) * Xu / Xu.squaredNorm()).norm()), 0,
      1 / (Xv - Xu.dot(Xv) * Xu / Xu.squaredNorm()).norm();
  Eigen::Matrix2d S = C.inverse() * W * C;
  const double s01 = 0.5 * (S(0, 1) + S(1, 0));  // symmetric in an orthonormal basis, to rounding
  const double mid = 0.5 * (S(0, 0) + S(1, 1)), rad = std::hypot(0.5 * (S(0, 0) - S(1, 1)), s01);
  const double k_max = mid + rad, k_min = mid - rad;
  out.k_max = k_max;
  out.k_min = k_min;
  Eigen::Vector2d e_max(s01, k_max - S(0, 0));
  const Eigen::Vector2d alt(k_max - S(1, 1), s01);
  if (alt.squaredNorm() > e_max.squaredNorm()) e_max = alt;
  if (!(e_max.squaredNorm() > 0)) e_max = Eigen::Vector2d(1, 0);  // umbilic: any direction
  e_max.normalize();
  Eigen::Vector3d& d_max = out.d_max;
  Eigen::Vector3d& d_min = out.d_min;
  d_max = e_max.x() * Y + e_max.y() * Zt;
  d_min = -e_max.y() * Y + e_max.x() * Zt;
  if (d_max.cross(d_min).dot(normal) < 0) d_max = -d_max;  // direct frame (CGAL flips d_max)
  return out;
}

Eigen::Matrix3d WorldToFitting(const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>& pca) {
  Eigen::Matrix3d world_to_fitting;
  Eigen::Vector3d u = pca.eigenvectors().col(2), v = pca.eigenvectors().col(1), w = pca.eigenvectors().col(0);
  if (u.cross(v).dot(w) < 0) u = -u;
  world_to_fitting.row(0) = u;
  world_to_fitting.row(1) = v;
  world_to_fitting.row(2) = w;
  return world_to_fitting;
}

JetFitResult ResultInWorld(const MongeForm& monge, const Eigen::Matrix3d& world_to_fitting,
                           const Eigen::Vector3d& origin_m, const Eigen::Vector3d& orient_towards) {
  JetFitResult result;
  const Eigen::Matrix3d fitting_to_world = world_to_fitting.transpose();
  result.origin_m = origin_m;
  result.d1 = fitting_to_world * monge.d_max;
  result.d2 = fitting_to_world * monge.d_min;
  result.normal = fitting_to_world * monge.normal;
  result.k1_per_m = monge.k_max;
  result.k2_per_m = monge.k_min;
  // comply_wrt_given_normal: flip the normal, swap the directions, negate and swap the curvatures.
  if (orient_towards.dot(result.normal) < 0) {
    result.normal = -result.normal;
    std::swap(result.d1, result.d2);
    const double k1 = result.k1_per_m;
    result.k1_per_m = -result.k2_per_m;
    result.k2_per_m = -k1;
  }
  return result;
}

JetPolynomial FitJetPolynomial(const std::vector<Eigen::Vector3d>& points_m,
                               const Eigen::Vector3d& orient_towards, const JetFitOptions& options) {
  JetPolynomial jet;
  const int n = static_cast<int>(points_m.size());
  const int d = options.jet_degree;
  const int coefficients = JetCoefficientCount(d);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca;
  if (auto failure = CheckNeighbourhood(points_m, d, pca)) {
    jet.at_origin = *failure;
    return jet;
  }
  JetFitResult& result = jet.at_origin;
  if (n > kNativeJetMaxPoints || d < 2 || d > 4) {
    result.status = JetFitStatus::kIllConditioned;
    return jet;
  }
  const Eigen::Vector3d eigenvalues = pca.eigenvalues();  // ascending
  result.pca_ratio = eigenvalues[0] / eigenvalues[1];
  const Eigen::Matrix3d world_to_fitting = WorldToFitting(pca);

  // Points in the fitting frame, origin at the first point; preconditioning.
  Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::ColMajor, kNativeJetMaxPoints, 3> local(n, 3);
  double precond = 0;
  for (int i = 0; i < n; ++i) {
    local.row(i) = (world_to_fitting * (points_m[i] - points_m[0])).transpose();
    precond += std::abs(local(i, 0)) + std::abs(local(i, 1));
  }
  precond /= 2 * n;
  if (!(precond > 0)) {
    result.status = JetFitStatus::kIllConditioned;
    return jet;
  }
  // Vandermonde matrix of the scaled monomials, without std::pow, solved by the same column-pivoting
  // Householder QR as the default fitter's (geometry/fit/small_least_squares.h).
  static constexpr double kInverseFactorial[5] = {1, 1, 0.5, 1.0 / 6, 1.0 / 24};
  static_assert(kNativeJetMaxPoints <= kLeastSquaresMaxRows, "a neighbourhood is one system");
  SmallLeastSquares system;
  system.rows = n;
  system.columns = coefficients;
  for (int r = 0; r < n; ++r) {
    const double x = local(r, 0) / precond, y = local(r, 1) / precond;
    double xp[5] = {1, x, x * x, x * x * x, x * x * x * x}, yp[5] = {1, y, y * y, y * y * y, y * y * y * y};
    system.b[r] = local(r, 2);
    for (int k = 0; k <= d; ++k) {
      for (int i = 0; i <= k; ++i) {
        system.a[k * (k + 1) / 2 + i][r] =
            xp[k - i] * yp[i] * kInverseFactorial[i] * kInverseFactorial[k - i];
      }
    }
  }
  const LeastSquaresSolution solution = SolveLeastSquares(system);
  result.condition = solution.condition;
  // H = (f_xx + f_yy) / 2 at a level origin; the unknowns are the derivatives times precond^order.
  double w[kLeastSquaresMaxColumns] = {};
  w[3] = w[5] = 0.5 / (precond * precond);
  const double noise_gain = std::sqrt(InverseGramQuadraticForm(system, solution, w));
  jet.world_to_fitting = world_to_fitting;
  jet.origin_m = points_m[0];
  jet.precond = precond;
  jet.coefficients = solution.x;
  Eigen::Matrix<double, 15, 1> A = solution.x;
  double scale = 1;
  for (int k = 0; k <= 2; ++k) {  // only orders 0..2 enter a Monge form of degree 2
    for (int i = 0; i <= k; ++i) A[k * (k + 1) / 2 + i] /= scale;
    scale *= precond;
  }
  const MongeForm monge = MongeFromCoefficients(A);
  const double condition = result.condition, pca_ratio = result.pca_ratio;
  const double residual_rms_m = solution.residual_norm / std::sqrt(static_cast<double>(n));
  result =
      ResultInWorld(monge, world_to_fitting,
                    points_m[0] + world_to_fitting.transpose() * Eigen::Vector3d(0, 0, A[0]), orient_towards);
  result.condition = condition;
  result.pca_ratio = pca_ratio;
  result.residual_rms_m = residual_rms_m;
  result.mean_curvature_noise_gain = noise_gain;
  result = ClassifyFit(result, options);
  return jet;
}

JetFitResult FitJetNative(const std::vector<Eigen::Vector3d>& points_m, const Eigen::Vector3d& orient_towards,
                          const JetFitOptions& options) {
  return FitJetPolynomial(points_m, orient_towards, options).at_origin;
}

JetFitResult EvaluateJet(const JetPolynomial& jet, const Eigen::Vector3d& point_m,
                         const Eigen::Vector3d& orient_towards) {
  const Eigen::Vector3d local = jet.world_to_fitting * (point_m - jet.origin_m);
  const double p = jet.precond, x = local.x() / p, y = local.y() / p;
  // The scaled monomials' derivatives are scaled monomials of lower degree: d/dx [x^a y^b / (a! b!)]
  // = x^(a-1) y^b / ((a-1)! b!). m[a][b] = x^a y^b / (a! b!) for a + b <= 4.
  double m[5][5] = {};
  double xa = 1;
  for (int a = 0; a <= 4; ++a) {
    double term = xa;
    for (int b = 0; a + b <= 4; ++b) {
      m[a][b] = term;
      term *= y / (b + 1);
    }
    xa *= x / (a + 1);
  }
  double f = 0, fx = 0, fy = 0, fxx = 0, fxy = 0, fyy = 0;
  for (int k = 0; k <= 4; ++k) {
    for (int b = 0; b <= k; ++b) {
      const int a = k - b;
      const double c = jet.coefficients[k * (k + 1) / 2 + b];
      if (c == 0) continue;
      f += c * m[a][b];
      if (a >= 1) fx += c * m[a - 1][b];
      if (b >= 1) fy += c * m[a][b - 1];
      if (a >= 2) fxx += c * m[a - 2][b];
      if (a >= 1 && b >= 1) fxy += c * m[a - 1][b - 1];
      if (b >= 2) fyy += c * m[a][b - 2];
    }
  }
  Eigen::Matrix<double, 15, 1> A = Eigen::Matrix<double, 15, 1>::Zero();
  A << f, fx / p, fy / p, fxx / (p * p), fxy / (p * p), fyy / (p * p), 0, 0, 0, 0, 0, 0, 0, 0, 0;
  const MongeForm monge = MongeFromCoefficients(A);
  const Eigen::Vector3d on_jet =
      jet.origin_m + jet.world_to_fitting.transpose() * Eigen::Vector3d(local.x(), local.y(), f);
  JetFitResult result = ResultInWorld(monge, jet.world_to_fitting, on_jet, orient_towards);
  const JetFitResult& fit = jet.at_origin;
  result.status = fit.status;
  result.condition = fit.condition;
  result.pca_ratio = fit.pca_ratio;
  result.residual_rms_m = fit.residual_rms_m;
  result.mean_curvature_noise_gain = fit.mean_curvature_noise_gain;
  return result;
}

}  // namespace surfcap
