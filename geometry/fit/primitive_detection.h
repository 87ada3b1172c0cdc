// Planes, spheres, cylinders, cones and tori found in a point set with normals: CGAL's efficient
// RANSAC (Schnabel et al. 2007), each shape then refined by least squares on the points it holds
// (geometry/fit/primitive_surface.h). A CAD export's vertices lie on its faces' surfaces to the
// coordinates' rounding, so a primitive that holds enough of them within a few roundings is the face:
// its curvature is exact however coarse the tessellation. Deterministic: the sampling's generator is
// seeded for every call.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/fit/primitive_surface.h"

namespace surfcap {

struct PrimitiveDetectionOptions {
  double tolerance_m = 1e-6;  ///< A point is on a shape within this distance (epsilon).
  double normal_cos = 0.9;    ///< ... and with its normal within acos(0.9) = 26 deg of the shape's.
  int min_points = 12;        ///< The fewest points a shape must hold.
  double cluster_m = 0;       ///< > 0: a shape's points are connected within this (CGAL's cluster
                              ///< epsilon); 0: 1 % of the bounding box' diagonal.
  double probability = 0.01;  ///< Of missing the largest remaining shape (CGAL's).
  unsigned seed = 1;          ///< The sampling's seed.
};

struct DetectedPrimitive {
  Primitive primitive;
  std::vector<int> points;    ///< Indices of the points it holds (each point is held by one shape).
  double rms_distance_m = 0;  ///< Of those points, after refinement.
};

/// The shapes found in `points_m` with unit `normals` (one per point, same order).
std::vector<DetectedPrimitive> DetectPrimitives(const std::vector<Eigen::Vector3d>& points_m,
                                                const std::vector<Eigen::Vector3d>& normals,
                                                const PrimitiveDetectionOptions& options);

}  // namespace surfcap
