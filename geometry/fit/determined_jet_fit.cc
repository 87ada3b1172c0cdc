#include "geometry/fit/determined_jet_fit.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <cmath>

#include "geometry/fit/native_jet_fit.h"
#include "geometry/fit/neighbourhood_check.h"

namespace surfcap {
namespace {

constexpr int kMaxPoints = 4096;
using Vandermonde = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>;

constexpr double kFactorial[5] = {1, 1, 2, 6, 24};

// (k - i)! i! sqrt(C(k, i)) = sqrt(k! (k - i)! i!): the factor from the weighted column's coefficient
// to the coefficient of x^(k-i) y^i / ((k-i)! i!).
double WeightToJet(int k, int i) { return std::sqrt(kFactorial[k] * kFactorial[k - i] * kFactorial[i]); }

struct DegreeFit {
  JetFitResult fit;
  int dropped = 0;
  double curvature_error_per_m = 0, normal_error_rad = 0;
};

// One degree: the weighted system in the fitting frame (lengths divided by the preconditioning p),
// solved by SVD with the undetermined directions dropped.
DegreeFit FitDegree(const std::vector<Eigen::Vector3d>& points_m, const Eigen::Vector3d& orient_towards,
                    int degree, double precision_m) {
  DegreeFit out;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> pca;
  if (auto failure = CheckNeighbourhood(points_m, 2, pca)) {  // fewer points than a degree-4 jet's
    out.fit = *failure;                                       // 15 may still determine it: the rank says
    return out;
  }
  const int n = static_cast<int>(points_m.size()), columns = JetCoefficientCount(degree);
  if (n > kMaxPoints) {
    out.fit.status = JetFitStatus::kIllConditioned;
    return out;
  }
  const Eigen::Matrix3d world_to_fitting = WorldToFitting(pca);
  std::vector<Eigen::Vector3d> local(n);
  double p = 0;
  for (int r = 0; r < n; ++r) {
    local[r] = world_to_fitting * (points_m[r] - points_m[0]);
    p += std::abs(local[r].x()) + std::abs(local[r].y());
  }
  p /= 2 * n;
  Vandermonde V(n, columns);
  Eigen::VectorXd b(n);
  for (int r = 0; r < n; ++r) {
    const double x = local[r].x() / p, y = local[r].y() / p;
    b[r] = local[r].z() / p;
    for (int k = 0; k <= degree; ++k) {
      for (int i = 0; i <= k; ++i) {
        V(r, k * (k + 1) / 2 + i) = std::pow(x, k - i) * std::pow(y, i) * WeightToJet(k, i) /
                                    (kFactorial[k - i] * kFactorial[i]);  // sqrt(C(k, i)) x^(k-i) y^i
      }
    }
  }
  const Eigen::JacobiSVD<Vandermonde> svd(V, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  const double epsilon = precision_m / p;  // the data's relative noise
  const double cutoff = kNullFactor * epsilon * sigma[0];
  Eigen::VectorXd coefficients = Eigen::VectorXd::Zero(columns);
  Eigen::VectorXd noise2 =
      Eigen::VectorXd::Zero(columns);  // predicted variance of each coefficient / epsilon^2
  const int singular_values = static_cast<int>(sigma.size());  // min(n, columns)
  out.dropped = columns - singular_values;
  for (int i = 0; i < singular_values; ++i) {
    if (!(sigma[i] > cutoff)) {
      ++out.dropped;
      continue;
    }
    coefficients += (svd.matrixU().col(i).dot(b) / sigma[i]) * svd.matrixV().col(i);
    noise2 += svd.matrixV().col(i).cwiseAbs2() / (sigma[i] * sigma[i]);
  }
  // Back to the jet's coefficients (lengths in m): z = sum A_ki x^(k-i) y^i / ((k-i)! i!).
  Eigen::Matrix<double, 15, 1> A = Eigen::Matrix<double, 15, 1>::Zero();
  for (int k = 0; k <= degree; ++k) {
    for (int i = 0; i <= k; ++i) {
      const int c = k * (k + 1) / 2 + i;
      A[c] = coefficients[c] * WeightToJet(k, i) * std::pow(p, 1 - k);
    }
  }
  const MongeForm monge = MongeFromCoefficients(A);
  out.fit =
      ResultInWorld(monge, world_to_fitting,
                    points_m[0] + world_to_fitting.transpose() * Eigen::Vector3d(0, 0, A[0]), orient_towards);
  // At least kSpareEquations more points than determined coefficients, so that a neighbourhood that is
  // merely too small (its rank equal to its point count) is not mistaken for a strip.
  const int kept = columns - out.dropped;
  if (kept < 3) {  // not even the tangent plane
    out.fit.status = JetFitStatus::kIllConditioned;
    return out;
  }
  if (n < kept + kSpareEquations) {
    out.fit.status = JetFitStatus::kTooFewNeighbours;
    return out;
  }
  out.fit.condition = sigma[0] / sigma[kept - 1];  // of the determined part
  out.fit.residual_rms_m = (V * coefficients - b).norm() * p / std::sqrt(static_cast<double>(n));
  out.fit.pca_ratio = pca.eigenvalues()[0] / pca.eigenvalues()[1];
  out.normal_error_rad = epsilon * std::sqrt(noise2[1] + noise2[2]);
  // The second derivatives are A_3..A_5 = W b / p with W = 2, sqrt 2, 2.
  out.curvature_error_per_m = epsilon * std::sqrt(4 * noise2[3] + 2 * noise2[4] + 4 * noise2[5]) / p;
  out.fit.status = JetFitStatus::kOk;
  out.fit = ClassifyFit(out.fit, JetFitOptions{});  // kNonFinite if anything is NaN or infinite
  if (out.fit.status == JetFitStatus::kIllConditioned) out.fit.status = JetFitStatus::kOk;  // decided here
  return out;
}

}  // namespace

DeterminedFit FitJetDetermined(const std::vector<Eigen::Vector3d>& points_m,
                               const Eigen::Vector3d& orient_towards, const DeterminedFitOptions& options) {
  DeterminedFit result;
  for (int degree = options.max_degree; degree >= 2; --degree) {
    DegreeFit f = FitDegree(points_m, orient_towards, degree, options.coordinate_precision_m);
    result.fit = f.fit;
    if (f.fit.status == JetFitStatus::kTooFewNeighbours) continue;
    if (f.fit.status != JetFitStatus::kOk) return result;
    const double scale = std::max(std::abs(f.fit.k1_per_m), std::abs(f.fit.k2_per_m));
    const bool determined = f.curvature_error_per_m <=
                                options.max_curvature_error * scale + options.curvature_error_floor_per_m &&
                            f.normal_error_rad <= options.max_normal_error_rad;
    result.dropped_directions = f.dropped;
    result.predicted_curvature_error_per_m = f.curvature_error_per_m;
    result.predicted_normal_error_rad = f.normal_error_rad;
    if (determined) {
      result.degree = degree;
      return result;
    }
  }
  if (result.fit.status == JetFitStatus::kOk) result.fit.status = JetFitStatus::kIllConditioned;
  return result;
}

}  // namespace surfcap
