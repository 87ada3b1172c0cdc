// Local surface fit of one neighbourhood with CGAL's Monge_via_jet_fitting (paper Phase A,
// steps 2-7: the derivatives, normal and curvatures at a point of a sampled surface).
//
// Cazals & Pouget, "Estimating differential quantities using polynomial fitting of osculating
// jets", CAGD 2005. CGAL's Monge form of degree 2 gives the principal frame (d1, d2, n) and
// k1 >= k2; the sign of n is arbitrary and is made to agree with a given outward normal.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace surfcap {

enum class JetFitStatus {
  kOk,
  kTooFewNeighbours,  ///< Fewer points than the jet has coefficients, (d + 1)(d + 2) / 2.
  kIllConditioned,    ///< The least-squares system's condition number exceeds the limit.
  kNonFinite,         ///< A point, or the fit's result, is NaN or infinite.
};

/// The linear algebra under CGAL's Monge_via_jet_fitting (its SvdTraits parameter).
enum class JetFitter {
  kFixedQr,      ///< Fixed-maximum-size matrices and column-pivoting QR (default; up to 128 points,
                 ///< larger neighbourhoods fall back to kCgalDefault). Same results to ~1e-14.
  kCgalDefault,  ///< CGAL's default Eigen_svd traits (Jacobi SVD, dynamic matrices): the baseline.
  kNative,       ///< surfcap's fixed-size re-implementation of the same fit (geometry/fit/native_jet_fit.h).
};

/// "cgal" (kFixedQr), "cgal-default", "native": the names of --fitter and of the configuration.
const char* JetFitterName(JetFitter fitter);
/// Throws std::invalid_argument saying what is expected.
JetFitter ParseJetFitter(const std::string& name);

struct JetFitOptions {
  JetFitter fitter = JetFitter::kFixedQr;
  int jet_degree = 4;           ///< Degree d of the fitted polynomial, 1..4 (CGAL supports more; 4 is ample).
  double max_condition = 1e12;  ///< Fits whose condition number (CGAL's, SVD-based) exceeds this fail.
  void Check() const;           ///< Throws std::invalid_argument on a degree outside 2..4 or a limit <= 1.
};

/// Minimum number of points a jet of degree d needs.
int JetCoefficientCount(int jet_degree);

struct JetFitResult {
  JetFitStatus status = JetFitStatus::kNonFinite;
  Eigen::Vector3d origin_m = Eigen::Vector3d::Zero();  ///< The fitted surface point above points[0], m.
  Eigen::Vector3d d1 = Eigen::Vector3d::UnitX();       ///< Principal direction of k1.
  Eigen::Vector3d d2 = Eigen::Vector3d::UnitY();       ///< Principal direction of k2 (d1 x d2 = normal).
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();   ///< Unit normal, on the side of the given normal.
  double k1_per_m = 0, k2_per_m = 0;                   ///< k1 >= k2, with respect to normal, 1/m.
  double condition = 0;  ///< Condition number of the fit's linear system (kFixedQr: QR's |R00/Rnn| estimate).
  double pca_ratio = 0;  ///< Smallest over middle PCA eigenvalue of the neighbourhood: ~0 on smooth patches.
  /// RMS distance of the points from the fitted jet, m (along the fitting frame's normal); -1 where the
  /// fitter does not report it (kCgalDefault). Large against the point spacing: a noisy scan.
  double residual_rms_m = -1;
  /// Standard deviation of the fitted H per unit standard deviation of independent errors in the
  /// points' heights over the fitting plane, 1/m^2 (sqrt of w^T (A^T A)^-1 w, w picking H from the
  /// jet's second-order coefficients); 0 where the fitter does not report it (only FitJetNative does).
  double mean_curvature_noise_gain = 0;
};

/// Fits the neighbourhood `points_m` (the query point first: CGAL evaluates at it) and orients the
/// result so that normal . orient_towards >= 0. Never throws on bad geometry: it returns a status.
JetFitResult FitJet(const std::vector<Eigen::Vector3d>& points_m, const Eigen::Vector3d& orient_towards,
                    const JetFitOptions& options);

}  // namespace surfcap
