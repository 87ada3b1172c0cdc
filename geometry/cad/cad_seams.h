// One vertex where CAD faces meet smoothly (issue 14): a tessellated CAD model gives every face its
// own nodes, so a cylinder's seam, a fillet's tangent edges and a sphere's meridian are cracks in the
// mesh, the jet's rings stop at them and MeshLab shows them. Nodes at the same position whose exact
// normals agree are welded into one vertex; across a crease each face keeps its own.
#pragma once

#include "geometry/surface/surface_samples.h"

namespace surfcap {

struct SeamWeld {
  int merged_vertices = 0;  ///< Vertices removed (welded into an earlier one).
  int dropped_faces = 0;    ///< Triangles that the weld left with a repeated corner.
};

/// Welds the vertices of `samples` (CAD input: exact values per vertex) that have bit-equal positions
/// and exact normals within `max_angle_deg` of each other (a node whose face has no normal there, a
/// sphere's pole, joins any); the first of each keeps its exact values and its CAD face. Vertex order
/// is kept (the survivors in their order); faces are re-indexed. Without exact values nothing is done.
SeamWeld WeldSmoothSeams(SurfaceSamples& samples, double max_angle_deg);

}  // namespace surfcap
