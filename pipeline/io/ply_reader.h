// surfcap's own PLY reader, for meshes and clouds, ASCII and binary (either byte order): 10x faster than
// assimp's PLY path and its JoinIdenticalVertices on a million-vertex mesh, in this process (no
// isolation needed: every read is bounds-checked), and it keeps the file's vertex order, so the
// outputs' vertex i is the input's vertex i.
//
// It reads the vertex element's x, y, z (any scalar type) and, for a cloud, its normals (nx, ny, nz or
// normal_x, normal_y, normal_z); the face element's vertex_indices (or vertex_index) lists, polygons
// split into a fan of triangles from their first corner. Every other element and property is skipped.
// A file it does not take (PlyReaderTakes) goes to assimp as before.
#pragma once

#include <string>
#include <vector>

#include "geometry/surface/surface_samples.h"
#include "pipeline/io/ply_header.h"

namespace surfcap {

/// False for a PLY whose face element has no integer vertex_indices / vertex_index list.
bool PlyReaderTakes(const PlyHeader& header);

/// The mesh (or cloud) of the PLY file `data`, in metres (coordinates times `metres_per_unit`); a mesh's
/// normals are dropped (its orientation comes from the corner order). Faces with fewer than 3 corners
/// are left out and counted in `dropped_faces`. Throws InputError naming `path`, the element and the
/// record for a truncated body, an unreadable number or a face naming a vertex the file does not have.
SurfaceSamples ReadPly(const std::string& path, const std::string& data, double metres_per_unit,
                       int* dropped_faces = nullptr);

/// One scalar property of the vertex element per vertex, e.g. `quality` (the H that surfcap's and
/// MeshLab's curvature files hold). Throws InputError naming `path` if the vertex element has no
/// scalar property `name`, or as ReadPly.
std::vector<double> ReadPlyVertexProperty(const std::string& path, const std::string& data,
                                          const std::string& name);

}  // namespace surfcap
