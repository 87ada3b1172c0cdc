// The input surface as the geometry library sees it: points, optional triangles, optional normals.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace surfcap {

/// The exact differential geometry of a CAD surface at a sample (OpenCASCADE's, from the face's own
/// surface at the node's (u, v)), part frame, SI.
struct ExactCurvature {
  bool defined = false;  ///< False where the surface has no normal or curvature (a pole, a degenerate edge).
  Eigen::Vector3d normal;             ///< Outward unit normal.
  Eigen::Vector3d d1, d2;             ///< Principal directions of k1 and k2, d1 x d2 = normal.
  double k1_per_m = 0, k2_per_m = 0;  ///< k1 >= k2; > 0 where the surface curves towards the normal.
};

/// A triangle mesh (faces non-empty) or a point cloud (faces empty), in the part frame, metres.
struct SurfaceSamples {
  std::vector<Eigen::Vector3d> positions_m;  ///< #V points, m.
  std::vector<std::array<int, 3>> faces;     ///< #F triangles, counter-clockwise seen from outside.
  std::vector<Eigen::Vector3d> normals;      ///< Empty, or #V outward unit normals from the file.
  std::vector<ExactCurvature> exact;         ///< CAD input: #V exact values; else empty.
  std::vector<int> cad_face;                 ///< CAD input: #V indices of the CAD face (0-based); else empty.

  bool IsMesh() const { return !faces.empty(); }
  int VertexCount() const { return static_cast<int>(positions_m.size()); }
};

}  // namespace surfcap
