// Welds a triangle soup (or a mesh with repeated vertices) into a shared-vertex mesh: vertices with
// exactly equal coordinates become one. STL stores every triangle's corners separately; the fit needs
// the mesh's connectivity (ring neighbourhoods, sheets).
#pragma once

#include <cstdint>
#include <vector>

#include "geometry/surface/surface_samples.h"

namespace surfcap {

struct WeldResult {
  int merged_vertices = 0;  ///< Vertices removed because an earlier one had the same coordinates.
  int dropped_faces = 0;    ///< Faces removed because two corners became the same vertex.
};

/// Merges vertices with bit-equal coordinates (+0 and -0 are equal) keeping the first occurrence, so
/// that the order of the vertices is the order of their first appearance; re-indexes the faces and
/// drops faces that repeat a corner. Normals are kept for the vertices that survive. Expected O(#V):
/// an open-addressing hash table of vertex indices (VertexWelder).
WeldResult WeldIdenticalVertices(SurfaceSamples& samples);

/// The weld one corner at a time, for a reader that welds while it parses and so never holds the
/// soup (a binary STL's soup is 6x its welded vertices). `Add` returns the index of the corner's
/// vertex, appending it to `positions` the first time those exact coordinates (+0 = -0) come.
/// `Prefetch` a corner some 16 corners before adding it: the table is far larger than the caches
/// on big meshes, and overlapping its misses is most of the weld's speed.
class VertexWelder {
 public:
  /// `expected_vertices`: the welded count expected (the table starts at 2x that and doubles when
  /// half full; a wrong guess only costs rehashing).
  explicit VertexWelder(size_t expected_vertices);

  void Prefetch(const Eigen::Vector3d& p) const { __builtin_prefetch(&slot_[Hash(p) & mask_]); }
  int Add(const Eigen::Vector3d& p);

  /// The distinct vertices so far, in order of first appearance.
  std::vector<Eigen::Vector3d>& positions() { return positions_; }

 private:
  static std::uint64_t Hash(const Eigen::Vector3d& p);
  void Grow();

  std::vector<int> slot_;  // index into positions_, or -1
  size_t mask_ = 0;
  std::vector<Eigen::Vector3d> positions_;
};

}  // namespace surfcap
