// surfcap's own binary STL reader. A binary STL is a fixed-size record per triangle (normal, three
// corners as float32, an attribute word) that input_validation.cc has already checked in full (size,
// finite coordinates); reading it directly is 20-40x faster than assimp's STL path with
// JoinIdenticalVertices on a million-vertex part, and cannot crash. ASCII STL still goes to assimp.
#pragma once

#include <string>

#include "geometry/surface_samples.h"

namespace surfcap {

/// The triangle soup of a validated binary STL `data`: three vertices per triangle, in file order,
/// in the file's unit; the facet normals are ignored (the mesh's orientation comes from the corner
/// order). Weld it with WeldIdenticalVertices (geometry/weld_vertices.h). Throws InputError naming
/// `path` if `data` is not a complete binary STL.
SurfaceSamples ReadBinaryStl(const std::string& path, const std::string& data);

}  // namespace surfcap
