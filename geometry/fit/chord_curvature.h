// Curvature from a vertex's one-ring by osculating chords: for a neighbour at d from the vertex, the
// circle through both that touches the tangent plane at the vertex has curvature 2 (n . d) / |d|^2,
// the surface's normal curvature along d's direction to first order, and exactly so on a sphere or
// on a circle's plane however long the chord (a polynomial jet on the same points is 6 % off at
// 28 deg chords, and a degree-4 jet on the rings of >= 32 points of a coarse tessellation spans
// +-40 deg and more, often across the next face). By Meusnier's theorem the estimate is exact for a
// neighbour on any circle of the surface through the vertex (a sphere's great circles, a cylinder's
// sections, a torus's tube circles and parallels); diagonal chords of a grid are not: a torus grid of
// 26 segments per turn (13.8 deg chords) is within 1.1 % of 1/r, of 13 segments within 3.6 %
// (tests/geometry/fit/chord_curvature_test.cc). Euler's formula k(phi) = a cos^2 + 2 b cos sin +
// c sin^2 is fitted to the chords by least squares: Taubin's estimate (1995). The normal is the
// caller's: terms odd in the chord (the normal's error, the curvature's change along the chord)
// cancel on a symmetric ring (fitting a tilt of the normal as well mistook the one for the other, and
// a z^2 term to make cylinders' diagonal chords exact is confounded with a + c on rings of equal
// chords). What coarse CAD exports need (geometry/analysis/surface_analysis_coarse.cc): their
// vertices lie on the exact surface.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace surfcap {

struct ChordCurvature {
  bool determined = false;  ///< >= 6 chords whose directions determine the Euler form (condition <= 1e3).
  Eigen::Vector3d d1 = Eigen::Vector3d::UnitX(), d2 = Eigen::Vector3d::UnitY();  ///< d1 x d2 = normal.
  double k1_per_m = 0, k2_per_m = 0;  ///< k1 >= k2; negative where the surface bends away from the normal.
  double residual_per_m = 0;          ///< RMS of the chords' curvatures (2 z / w) about the fit, 1/m.
  double min_chord_k_per_m = 0, max_chord_k_per_m = 0;  ///< The range of the chords' 2 (n . d) / |d|^2.
  double condition = 0;               ///< Of the column-scaled least-squares system.
};

/// The estimate at `centre_m` from its neighbours `ring_m` (the vertices sharing a face with it on its
/// side of any crease), about the unit `normal` (d1 x d2 = normal). Undetermined when the chords are
/// too few (< 6) or their directions do not determine the three coefficients (condition > 1e3).
ChordCurvature FitChordCurvature(const Eigen::Vector3d& centre_m, const Eigen::Vector3d& normal,
                                 const std::vector<Eigen::Vector3d>& ring_m);

}  // namespace surfcap
