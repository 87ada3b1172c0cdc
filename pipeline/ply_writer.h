// Binary little-endian PLY in the layout MeshLab reads (DESIGN.md): float x y z, float nx ny nz,
// uchar red green blue alpha, float quality, then extra float properties; faces as
// list uchar int vertex_indices.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "pipeline/colormap.h"

namespace surfcap {

struct PlyMesh {
  std::vector<Eigen::Vector3f> positions;                         ///< In the output unit.
  std::vector<Eigen::Vector3f> normals;                           ///< Unit; same count as positions.
  std::vector<Rgba> colours;                                      ///< Same count.
  std::vector<float> quality;                                     ///< Same count.
  std::vector<std::array<int, 3>> faces;                          ///< May be empty (a point cloud).
  std::vector<std::pair<std::string, std::vector<float>>> extra;  ///< Extra per-vertex floats.
  std::vector<std::string> comments;                              ///< One "comment" line each (no newlines).
};

/// The file's bytes. Throws std::invalid_argument on inconsistent sizes.
std::string EncodePly(const PlyMesh& mesh);
/// The same into `out` (replacing its content; its memory is reused).
void EncodePly(const PlyMesh& mesh, std::string& out);

}  // namespace surfcap
