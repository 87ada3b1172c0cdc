// surfcap's own binary STL reader. A binary STL is a fixed-size record per triangle (normal, three
// corners as float32, an attribute word) that input_validation.cc has already checked in full (size,
// finite coordinates); reading it directly is 20-40x faster than assimp's STL path with
// JoinIdenticalVertices on a million-vertex part, and cannot crash. ASCII STL still goes to assimp.
#pragma once

#include <string>

#include "geometry/surface/surface_samples.h"
#include "geometry/mesh/weld_vertices.h"

namespace surfcap {

/// The mesh of a validated binary STL `data`, in metres (the file's coordinates times
/// `metres_per_unit`), welded as it is read: the result
/// is WeldIdenticalVertices (geometry/mesh/weld_vertices.h) of the file's triangle soup (same vertices in
/// the same order, same faces, degenerate ones dropped), without the soup ever being held (at 10^6
/// vertices it would be 144 MB). The facet normals are ignored (the mesh's orientation comes from
/// the corner order). `weld`, if given, receives the weld's counts. Throws InputError naming `path`
/// if `data` is not a complete binary STL.
SurfaceSamples ReadBinaryStl(const std::string& path, const std::string& data, double metres_per_unit,
                             WeldResult* weld = nullptr);

}  // namespace surfcap
