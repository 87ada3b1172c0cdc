// The checks every jet fit makes before it solves anything: enough points for the jet's
// coefficients, finite coordinates, and a neighbourhood that is neither coincident nor collinear
// (CGAL's preconditioning divides by zero on those and Eigen's SVD then crashes, SIGSEGV, with
// CGAL 5.5.1: its CGAL_precondition checks are compiled out in Release builds).
#pragma once

#include <Eigen/Eigenvalues>
#include <optional>
#include <vector>

#include "geometry/fit/jet_fit.h"

namespace surfcap {

/// The failure as a result with its status, or nothing when the fit may go on. `pca` receives the
/// neighbourhood's covariance (normalised by the count) decomposed, eigenvalues ascending.
std::optional<JetFitResult> CheckNeighbourhood(const std::vector<Eigen::Vector3d>& points_m, int jet_degree,
                                               Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>& pca);

/// The status of a finished fit: kNonFinite if any result is NaN or infinite, kIllConditioned above
/// the condition limit, else kOk. Shared by both fitters.
JetFitResult ClassifyFit(JetFitResult result, const JetFitOptions& options);

}  // namespace surfcap
