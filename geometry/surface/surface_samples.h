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

/// The kind of a CAD face's surface (OpenCASCADE's GeomAbs_SurfaceType, in its order).
enum class CadSurfaceType {
  kPlane,
  kCylinder,
  kCone,
  kSphere,
  kTorus,
  kBezier,
  kBSpline,
  kRevolution,
  kExtrusion,
  kOffset,
  kOther
};
/// "plane", "cylinder", ..., "b-spline", "other".
const char* CadSurfaceTypeName(CadSurfaceType type);

/// A triangle mesh (faces non-empty) or a point cloud (faces empty), in the part frame, metres.
struct SurfaceSamples {
  std::vector<Eigen::Vector3d> positions_m;  ///< #V points, m.
  std::vector<std::array<int, 3>> faces;     ///< #F triangles, counter-clockwise seen from outside.
  std::vector<Eigen::Vector3d> normals;      ///< Empty, or #V outward unit normals from the file.
  std::vector<ExactCurvature> exact;         ///< CAD input: #V exact values; else empty.
  std::vector<int> cad_face;                 ///< CAD input: #V indices of the CAD face (0-based); else empty.
  std::vector<int> cad_face_types;           ///< CAD input: per CAD face, its CadSurfaceType.
  double cad_deflection_mm = 0;              ///< CAD input: the tessellation's chord tolerance (0: a grid).
  /// The coordinates' rounding, m, where the file says (an ASCII export's digits: half a unit of the
  /// last digit of the largest coordinate); 0: float32's is assumed.
  double coordinate_precision_m = 0;

  bool IsMesh() const { return !faces.empty(); }
  int VertexCount() const { return static_cast<int>(positions_m.size()); }
};

}  // namespace surfcap
