// The only translation unit that includes CGAL's jet fitting (about 30 s and 1 GB to compile).
#include "geometry/jet_fit.h"

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace surfcap {
namespace {

using Kernel = CGAL::Simple_cartesian<double>;
using MongeFitter = CGAL::Monge_via_jet_fitting<Kernel>;

Eigen::Vector3d ToEigen(const Kernel::Vector_3& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d ToEigen(const Kernel::Point_3& p) { return {p.x(), p.y(), p.z()}; }

bool AllFinite(const JetFitResult& r) {
  return r.origin_m.allFinite() && r.d1.allFinite() && r.d2.allFinite() && r.normal.allFinite() &&
         std::isfinite(r.k1_per_m) && std::isfinite(r.k2_per_m) && std::isfinite(r.condition);
}

}  // namespace

int JetCoefficientCount(int jet_degree) { return (jet_degree + 1) * (jet_degree + 2) / 2; }

void JetFitOptions::Check() const {
  if (jet_degree < 2 || jet_degree > 4) {
    throw std::invalid_argument("jet degree must be 2, 3 or 4 (got " + std::to_string(jet_degree) + ")");
  }
  if (!(max_condition > 1)) throw std::invalid_argument("the condition-number limit must exceed 1");
}

JetFitResult FitJet(const std::vector<Eigen::Vector3d>& points_m, const Eigen::Vector3d& orient_towards,
                    const JetFitOptions& options) {
  JetFitResult result;
  // CGAL_precondition is compiled out in Release: check the count ourselves.
  if (static_cast<int>(points_m.size()) < JetCoefficientCount(options.jet_degree)) {
    result.status = JetFitStatus::kTooFewNeighbours;
    return result;
  }
  // One NaN crashes Eigen's SVD inside CGAL: refuse before calling it.
  for (const Eigen::Vector3d& p : points_m) {
    if (!p.allFinite()) {
      result.status = JetFitStatus::kNonFinite;
      return result;
    }
  }
  // Coincident or collinear points make CGAL's preconditioning divide by zero and its SVD crash:
  // check the spread of the neighbourhood (PCA) first.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points_m) centroid += p;
  centroid /= static_cast<double>(points_m.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points_m) covariance += (p - centroid) * (p - centroid).transpose();
  const Eigen::Vector3d eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvalues();
  if (!(eigenvalues[2] > 0) || !(eigenvalues[1] > 1e-12 * eigenvalues[2])) {
    result.status = JetFitStatus::kIllConditioned;
    result.condition = std::numeric_limits<double>::infinity();
    return result;
  }
  std::vector<Kernel::Point_3> points;
  points.reserve(points_m.size());
  for (const Eigen::Vector3d& p : points_m) points.emplace_back(p.x(), p.y(), p.z());

  MongeFitter fitter;
  MongeFitter::Monge_form form = fitter(points.begin(), points.end(), options.jet_degree, 2);
  form.comply_wrt_given_normal(Kernel::Vector_3(orient_towards.x(), orient_towards.y(), orient_towards.z()));

  result.origin_m = ToEigen(form.origin());
  result.d1 = ToEigen(form.maximal_principal_direction());
  result.d2 = ToEigen(form.minimal_principal_direction());
  result.normal = ToEigen(form.normal_direction());
  result.k1_per_m = form.principal_curvatures(0);
  result.k2_per_m = form.principal_curvatures(1);
  result.condition = fitter.condition_number();
  const double l2 = fitter.pca_basis(1).first, l3 = fitter.pca_basis(2).first;
  result.pca_ratio = l2 > 0 ? l3 / l2 : 1.0;

  if (!AllFinite(result) || !std::isfinite(result.pca_ratio)) {
    result.status = JetFitStatus::kNonFinite;
  } else if (result.condition > options.max_condition) {
    result.status = JetFitStatus::kIllConditioned;
  } else {
    result.status = JetFitStatus::kOk;
  }
  return result;
}

}  // namespace surfcap
