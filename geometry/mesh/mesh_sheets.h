// Smooth sheets of a triangle mesh and ring neighbourhoods that never cross a sharp edge.
//
// A closed CAD block has a free-form top and flat side walls meeting it at a sharp edge. Faces
// joined across edges whose dihedral angle is below a threshold form a sheet; each vertex is
// analysed on one sector of its fan (its faces joined across the smooth edges at it: the sector that
// faces the approach direction most) and that sector's sheet, and its neighbourhood is grown through
// that sheet's faces only, so the walls never bend the fit of the top.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/surface/surface_samples.h"

namespace surfcap {

struct MeshSheetsOptions {
  double sharp_edge_angle_deg = 30;  ///< Edges whose face normals differ by more are sharp.
  Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();  ///< Part-frame direction the tool comes from.
  void Check() const;  ///< Throws std::invalid_argument: angle outside (0, 180], approach zero.
};

struct MeshSheets {
  std::vector<int> face_sheet;    ///< #F sheet id per face; -1 for a degenerate (zero-area) face.
  std::vector<int> vertex_sheet;  ///< #V sheet each vertex is analysed on; -1 if it has no usable face.
  std::vector<Eigen::Vector3d> vertex_normals;  ///< #V angle-weighted outward normal over its sector.
  std::vector<int> vertex_face_offsets;         ///< #V + 1 CSR offsets into vertex_faces.
  std::vector<int> vertex_faces;                ///< Faces incident to each vertex.
  /// Per slot of vertex_faces: 1 where the face is in the vertex's sector, the faces around it joined
  /// across smooth edges at the vertex that its normal and sheet come from. The others lie across a
  /// sharp edge at the vertex, on another sheet or (where a crease fades out) on the same one.
  std::vector<char> vertex_face_in_sector;
  /// #V 1 where an edge at the vertex has two or more faces and joins none: a sharp edge through the
  /// vertex, or ending at it (its fan may still be one sector), or a non-manifold edge.
  std::vector<char> vertex_on_crease;
  int sheet_count = 0;
  int sharp_edge_count = 0;
  int smooth_edge_count = 0;        ///< Edges of two faces within the sharp-edge angle ...
  int near_sharp_edge_count = 0;    ///< ... of which turn by more than kNearSharpShare of it (a coarse mesh).
  int non_manifold_edge_count = 0;  ///< Edges shared by more than two faces (treated as sharp).
  /// Near-sharp edges that separate sheets all the same because they continue a sharp edge (a
  /// crease's facets turning by a little less than the sharp-edge angle here and there); counted in
  /// smooth_edge_count and near_sharp_edge_count, which go by the angle alone.
  int crease_continuation_count = 0;
  int inconsistent_edge_count = 0;  ///< Edges whose two faces run them the same way (opposite orientation).
};

/// A smooth edge turning by more than this share of the sharp-edge angle (20 of 30 deg) is near sharp:
/// on a mesh with many of them the facets stand in for the surface, and faces meeting at about the
/// sharp-edge angle are joined or split by chance.
constexpr double kNearSharpShare = 2.0 / 3.0;

MeshSheets ComputeMeshSheets(const SurfaceSamples& mesh, const MeshSheetsOptions& options);

/// Per-thread scratch for MeshRingNeighbourhood (a visit stamp per vertex).
struct RingScratch {
  std::vector<unsigned> stamp;
  unsigned current = 0;
  std::vector<int> ring, next;
};

/// Vertices around `vertex` on its sheet, grown ring by ring until there are at least
/// `min_count` (all of the last ring is kept, so the neighbourhood stays isotropic), then cut
/// by distance to `max_count`. The vertex itself comes first. The rings only cross faces whose normal
/// is within acos(min_normal_cos) of the vertex's normal, so that the patch stays a height function
/// over the tangent plane (a coarse small cylinder's rings would otherwise wrap around it). Fewer
/// than min_count come back when the sheet, or its part that faces the same way, is too small.
std::vector<int> MeshRingNeighbourhood(const SurfaceSamples& mesh, const MeshSheets& sheets, int vertex,
                                       int min_count, int max_count, double min_normal_cos,
                                       RingScratch& scratch);

}  // namespace surfcap
