// Binary little-endian PLY in the layout MeshLab 2020.09 reads (it shows per-vertex colour
// and one scalar, quality, and drops every other custom property on load; clouds without normals render
// dark): float x y z, float nx ny nz,
// uchar red green blue alpha, float quality, then extra float properties; faces as
// list uchar int vertex_indices.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace surfcap {

using Rgba = std::array<std::uint8_t, 4>;  ///< A vertex colour: red, green, blue, alpha.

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

/// The same bytes a piece at a time, so that a large mesh is written through a small buffer (at
/// 10^6 vertices the file is ~58 MB): the header, then runs of whole vertex records, then runs of
/// whole face records, each at most about `piece_bytes` long. The mesh must not change while it is
/// encoded. The constructor checks the mesh (std::invalid_argument, as EncodePly).
class PlyPieces {
 public:
  explicit PlyPieces(const PlyMesh& mesh, size_t piece_bytes = size_t{4} << 20);
  /// Replaces `out`'s content (its memory is reused) by the next piece; false when there is none.
  bool Next(std::string& out);
  size_t FileBytes() const {
    return header_.size() + vertex_count_ * vertex_bytes_ + face_count_ * kFaceBytes;
  }

 private:
  static constexpr size_t kFaceBytes = 13;  // uchar 3, int i j k
  const PlyMesh& mesh_;
  std::string header_;
  size_t vertex_count_, face_count_, vertex_bytes_;
  size_t vertices_per_piece_, faces_per_piece_;
  size_t next_vertex_ = 0, next_face_ = 0;
  bool header_done_ = false;
};

}  // namespace surfcap
