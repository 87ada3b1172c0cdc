// Binary STL (the reference workpieces are committed in this format).
#pragma once

#include <string>

#include "geometry/surface/surface_samples.h"

namespace surfcap {

/// The bytes of a binary STL of `mesh` with positions divided by `metres_per_unit` (1e-3 for mm).
/// Facet normals are computed from the (outward, counter-clockwise) triangles.
std::string EncodeBinaryStl(const SurfaceSamples& mesh, double metres_per_unit, const std::string& header);

}  // namespace surfcap
