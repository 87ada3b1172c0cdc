// A fixed-size re-implementation of CGAL's Monge_via_jet_fitting for Monge degree 2: the same PCA
// fitting frame (origin at the first point), the same monomials x^(k-i) y^i / (i! (k-i)!), the same
// preconditioning (mean of (|x| + |y|) / 2) and the same Monge extraction (Cazals & Pouget 2005), with
// no heap allocation and no std::pow. It reproduces CGAL's Monge form to ~1e-13 (tests/geometry/
// native_jet_fit_test.cc); CGAL stays the default fitter and the reference.
#pragma once

#include "geometry/jet_fit.h"

namespace surfcap {

/// Largest neighbourhood the native fitter takes; FitJet falls back to CGAL above it.
constexpr int kNativeJetMaxPoints = 128;

/// The fit of `points_m` (query point first), oriented like FitJet; same statuses and checks.
/// Requires 2 <= jet degree <= 4 and at most kNativeJetMaxPoints points (else kIllConditioned).
JetFitResult FitJetNative(const std::vector<Eigen::Vector3d>& points_m, const Eigen::Vector3d& orient_towards,
                          const JetFitOptions& options);

}  // namespace surfcap
