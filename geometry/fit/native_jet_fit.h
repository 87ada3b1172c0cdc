// A fixed-size re-implementation of CGAL's Monge_via_jet_fitting for Monge degree 2: the same PCA
// fitting frame (origin at the first point), the same monomials x^(k-i) y^i / (i! (k-i)!), the same
// preconditioning (mean of (|x| + |y|) / 2) and the same Monge extraction (Cazals & Pouget 2005), with
// no heap allocation and no std::pow. It reproduces CGAL's Monge form to ~1e-13 (tests/geometry/
// native_jet_fit_test.cc); CGAL stays the default fitter and the reference.
#pragma once

#include <Eigen/Eigenvalues>

#include "geometry/fit/jet_fit.h"

namespace surfcap {

/// Largest neighbourhood the native fitter takes; FitJet falls back to CGAL above it.
constexpr int kNativeJetMaxPoints = 128;

/// The fit of `points_m` (query point first), oriented like FitJet; same statuses and checks.
/// Requires 2 <= jet degree <= 4 and at most kNativeJetMaxPoints points (else kIllConditioned).
JetFitResult FitJetNative(const std::vector<Eigen::Vector3d>& points_m, const Eigen::Vector3d& orient_towards,
                          const JetFitOptions& options);

/// The native fit's jet itself, to be evaluated anywhere on its patch (EvaluateJet): scale selection
/// fits one patch and reads the surface off it at every vertex near the patch's centre.
struct JetPolynomial {
  JetFitResult at_origin;  ///< FitJetNative's result (status, condition, residual, noise gain, ...).
  Eigen::Matrix3d world_to_fitting = Eigen::Matrix3d::Identity();  ///< Rows: the fitting frame's axes.
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();  ///< The first point: the fitting frame's origin.
  double precond = 1;  ///< The monomials' variables are u / precond, v / precond.
  /// Column k (k + 1) / 2 + i: x^(k-i) y^i / ((k-i)! i!), x = u / precond, heights w in m; unused ones 0.
  Eigen::Matrix<double, 15, 1> coefficients = Eigen::Matrix<double, 15, 1>::Zero();
};

/// FitJetNative, keeping the jet (at_origin is exactly FitJetNative's result).
JetPolynomial FitJetPolynomial(const std::vector<Eigen::Vector3d>& points_m,
                               const Eigen::Vector3d& orient_towards, const JetFitOptions& options);

/// The jet's surface above `point_m` (projected along the fitting frame's normal w): origin_m there,
/// the normal (towards orient_towards), the principal frame and curvatures; status, condition, pca
/// ratio, residual and noise gain are the fit's. Meaningful only where at_origin is ok.
JetFitResult EvaluateJet(const JetPolynomial& jet, const Eigen::Vector3d& point_m,
                         const Eigen::Vector3d& orient_towards);

// The steps the native fitter shares with the determined fit (geometry/fit/determined_jet_fit.h).

/// The Monge form of degree 2 in the fitting frame.
struct MongeForm {
  Eigen::Vector3d normal, d_max, d_min;
  double k_max = 0, k_min = 0;
};
/// From the jet's coefficients A: column k (k + 1) / 2 + i of x^(k-i) y^i / ((k-i)! i!), lengths in m
/// (orders 0..2 are used).
MongeForm MongeFromCoefficients(const Eigen::Matrix<double, 15, 1>& A);
/// CGAL's fitting frame from the neighbourhood's PCA: rows u (largest axis), v (middle), w (smallest),
/// made direct by flipping u.
Eigen::Matrix3d WorldToFitting(const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>& pca);
/// The result in the world frame, oriented so that normal . orient_towards >= 0 (CGAL's
/// comply_wrt_given_normal); condition and pca_ratio are left 0.
JetFitResult ResultInWorld(const MongeForm& monge, const Eigen::Matrix3d& world_to_fitting,
                           const Eigen::Vector3d& origin_m, const Eigen::Vector3d& orient_towards);

}  // namespace surfcap
