// Welds a triangle soup (or a mesh with repeated vertices) into a shared-vertex mesh: vertices with
// exactly equal coordinates become one. STL stores every triangle's corners separately; the fit needs
// the mesh's connectivity (ring neighbourhoods, sheets).
#pragma once

#include "geometry/surface_samples.h"

namespace surfcap {

struct WeldResult {
  int merged_vertices = 0;  ///< Vertices removed because an earlier one had the same coordinates.
  int dropped_faces = 0;    ///< Faces removed because two corners became the same vertex.
};

/// Merges vertices with bit-equal coordinates (+0 and -0 are equal) keeping the first occurrence, so
/// that the order of the vertices is the order of their first appearance; re-indexes the faces and
/// drops faces that repeat a corner. Normals are kept for the vertices that survive. Expected O(#V):
/// an open-addressing hash table of vertex indices.
WeldResult WeldIdenticalVertices(SurfaceSamples& samples);

}  // namespace surfcap
