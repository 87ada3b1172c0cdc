// A finished jet fit checked against the samples it came from before it is called ok (issue 15):
// a fit can be well conditioned and still describe another surface than the mesh's, where its
// neighbourhood mixes faces of different curvature (a fillet beside a plane tessellated with a few
// large triangles).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "geometry/fit/jet_fit.h"

namespace surfcap {

struct FitPlausibilityOptions {
  /// The fitted normal may leave the cone of the vertex's incident face normals (about the vertex
  /// normal) by at most this angle.
  double normal_margin_deg = 10;
  /// The neighbourhood may reach at most this far along each principal direction, times that
  /// direction's curvature radius (1: the patch spans one radian of the fitted circle).
  double max_reach_in_radii = 1.2;
  /// Each mesh neighbour's height above the tangent plane and the fitted quadric's there may differ by
  /// this share of the larger of the two ...
  double height_mismatch = 0.5;
  /// ... plus this share of the height the largest fitted curvature would give at that distance ...
  double height_floor = 0.01;
  /// ... plus this slope times the distance (the cubic terms a quadric leaves out, on fine meshes) ...
  double height_floor_slope = 5e-3;
  /// ... plus this many times the heights' noise (FitContext::noise_m): a scan's mesh neighbours
  /// scatter about the surface by its noise, which no quadric predicts.
  double noise_sigmas = 3;
};

enum class FitDoubt {
  kNone,
  kNormalOffMesh,      ///< The fitted normal lies outside the incident faces' normals (plus the margin).
  kPatchBeyondRadius,  ///< The neighbourhood reaches farther than the fitted curvature allows a height
                       ///< function.
  kShapeOffMesh,       ///< The fitted quadric misses the vertex's mesh neighbours.
};

/// What the check looks at, around one vertex.
struct FitContext {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();     ///< The vertex.
  Eigen::Vector3d vertex_normal = Eigen::Vector3d::Zero();  ///< Zero for a cloud without normals.
  std::vector<Eigen::Vector3d> face_normals;  ///< The incident faces on the vertex's sheet (empty: cloud).
  std::vector<Eigen::Vector3d> mesh_neighbours_m;                 ///< Their other corners (empty: cloud).
  const std::vector<Eigen::Vector3d>* neighbourhood_m = nullptr;  ///< The fit's points.
  /// The heights' noise over the part, m (0: none). Not the fit's own residual, which a fit across a
  /// crease inflates: AnalyzeSurface gives the median residual of fits spread over the part.
  double noise_m = 0;
};

/// Why `fit` (ok) is not to be believed, or kNone.
FitDoubt CheckFitPlausibility(const JetFitResult& fit, const FitContext& context,
                              const FitPlausibilityOptions& options);

}  // namespace surfcap
