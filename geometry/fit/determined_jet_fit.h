// The jet fit that knows what its neighbourhood determines (issue 15: CAD exports).
//
// A CAD tessellator puts a cylinder's, cone's or fillet's vertices only on its boundary curves: long
// strips of thin triangles, whose vertices lie on a few lines across the patch. Along those strips
// the vertices do not determine the jet: the least-squares system is rank deficient, and solved as
// if it were not, the coordinates' rounding becomes curvature. This fit
//  - solves the same system as the native fit (CGAL's frame and monomials) by SVD, with the monomials
//    weighted so that the norm of a coefficient vector is the same in every rotated tangent frame
//    (x^(k-i) y^i sqrt(C(k, i)): Bombieri's norm on each degree);
//  - drops the singular directions that the coordinates' precision cannot tell from zero (sigma_i
//    below kNullFactor x precision x sigma_max), and takes the least-norm solution of the rest: on
//    vertices lying on parallel lines the polynomials that vanish there all carry the lines'
//    direction, so the least-norm surface is straight along the strips, which is what the
//    tessellator means (its strip edges lie on the surface);
//  - predicts the error that the coordinates' precision leaves in the normal and the curvatures,
//    and falls back to a lower degree while it is too large.
// It is slower than the QR fit (an SVD), so AnalyzeSurface calls it only where the QR fit's
// condition number says the system may be rank deficient.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/fit/jet_fit.h"

namespace surfcap {

struct DeterminedFitOptions {
  int max_degree = 4;                 ///< First degree tried (2..4); lower ones follow while undetermined.
  double coordinate_precision_m = 0;  ///< Absolute uncertainty of a coordinate (float32: 2^-24 x |largest|).
  double max_curvature_error = 0.02;  ///< Accepted predicted curvature error, relative to max |k| ...
  double curvature_error_floor_per_m = 0.1;  ///< ... plus this, 1/m (a radius of 10 m).
  double max_normal_error_rad = 0.01;        ///< Accepted predicted normal error.
};

struct DeterminedFit {
  JetFitResult fit;            ///< kOk, or the last failure (kIllConditioned when no degree was determined).
  int degree = 0;              ///< The degree that was accepted (0: none).
  int dropped_directions = 0;  ///< Singular directions not determined by the points.
  double predicted_curvature_error_per_m = 0;  ///< From the coordinates' precision, at the accepted degree.
  double predicted_normal_error_rad = 0;
};

/// The fit of `points_m` (query point first) at the highest degree <= max_degree that the points
/// determine, oriented so that normal . orient_towards >= 0.
DeterminedFit FitJetDetermined(const std::vector<Eigen::Vector3d>& points_m,
                               const Eigen::Vector3d& orient_towards, const DeterminedFitOptions& options);

/// A singular value below this many times the relative precision times sigma_max is taken as zero
/// (on exact strips the null ones are ~1e-16 sigma_max, the smallest determined ones ~5e-5 of it on a
/// strip four times as long as wide, against a relative precision of ~5e-7 there).
constexpr double kNullFactor = 10;
/// A fit needs this many more points than the coefficients it determines.
constexpr int kSpareEquations = 2;

}  // namespace surfcap
