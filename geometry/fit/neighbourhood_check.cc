#include "geometry/fit/neighbourhood_check.h"

#include <cmath>
#include <limits>

namespace surfcap {

std::optional<JetFitResult> CheckNeighbourhood(const std::vector<Eigen::Vector3d>& points_m, int jet_degree,
                                               Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>& pca) {
  JetFitResult failure;
  // CGAL_precondition is compiled out in Release: check the count ourselves.
  if (static_cast<int>(points_m.size()) < JetCoefficientCount(jet_degree)) {
    failure.status = JetFitStatus::kTooFewNeighbours;
    return failure;
  }
  for (const Eigen::Vector3d& p : points_m) {
    if (!p.allFinite()) {
      failure.status = JetFitStatus::kNonFinite;
      return failure;
    }
  }
  const double n = static_cast<double>(points_m.size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points_m) mean += p;
  mean /= n;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points_m) covariance += (p - mean) * (p - mean).transpose();
  pca.compute(covariance / n);
  const Eigen::Vector3d& eigenvalues = pca.eigenvalues();  // ascending
  if (!(eigenvalues[2] > 0) || !(eigenvalues[1] > 1e-12 * eigenvalues[2])) {
    failure.status = JetFitStatus::kIllConditioned;
    failure.condition = std::numeric_limits<double>::infinity();
    return failure;
  }
  return std::nullopt;
}

JetFitResult ClassifyFit(JetFitResult result, const JetFitOptions& options) {
  const bool finite = result.origin_m.allFinite() && result.d1.allFinite() && result.d2.allFinite() &&
                      result.normal.allFinite() && std::isfinite(result.k1_per_m) &&
                      std::isfinite(result.k2_per_m) && std::isfinite(result.condition) &&
                      std::isfinite(result.pca_ratio);
  if (!finite) {
    result.status = JetFitStatus::kNonFinite;
  } else if (result.condition > options.max_condition) {
    result.status = JetFitStatus::kIllConditioned;
  } else {
    result.status = JetFitStatus::kOk;
  }
  return result;
}

}  // namespace surfcap
