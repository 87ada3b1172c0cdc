#include "pipeline/io/ply_writer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace surfcap {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the PLY writer assumes a little-endian host");

// Copies `bytes` bytes to p and advances it.
void Put(char*& p, const void* data, size_t bytes) {
  std::memcpy(p, data, bytes);
  p += bytes;
}

// The next run of at most `per_piece` records of `record_bytes` each, from `next` up to `count`, into
// `out` (its memory reused), filled in place and in parallel by write(record index, destination).
template <typename Write>
void FillRecords(std::string& out, size_t& next, size_t count, size_t per_piece, size_t record_bytes,
                 const Write& write) {
  const size_t begin = next, end = std::min(count, begin + per_piece);
  next = end;
  out.resize((end - begin) * record_bytes);
  char* body = &out[0];
  tbb::parallel_for(tbb::blocked_range<size_t>(begin, end, 1 << 14),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i != r.end(); ++i)
                        write(i, body + (i - begin) * record_bytes);
                    });
}

}  // namespace

std::string EncodePly(const PlyMesh& m) {
  std::string out, piece;
  PlyPieces pieces(m);
  out.reserve(pieces.FileBytes());
  while (pieces.Next(piece)) out += piece;
  return out;
}

PlyPieces::PlyPieces(const PlyMesh& m, size_t piece_bytes)
    : mesh_(m), vertex_count_(m.positions.size()), face_count_(m.faces.size()) {
  const size_t n = vertex_count_;
  if (m.normals.size() != n || m.colours.size() != n || m.quality.size() != n) {
    throw std::invalid_argument("EncodePly: per-vertex arrays differ in size");
  }
  for (const auto& e : m.extra) {
    if (e.second.size() != n)
      throw std::invalid_argument("EncodePly: extra property '" + e.first + "' has the wrong size");
  }
  for (const auto& f : m.faces) {
    for (int k = 0; k < 3; ++k) {
      if (f[k] < 0 || static_cast<size_t>(f[k]) >= n)
        throw std::invalid_argument("EncodePly: face index out of range");
    }
  }
  header_ = "ply\nformat binary_little_endian 1.0\n";
  for (const std::string& c : m.comments) header_ += "comment " + c + "\n";
  header_ += "element vertex " + std::to_string(n) + "\n";
  header_ += "property float x\nproperty float y\nproperty float z\n";
  header_ += "property float nx\nproperty float ny\nproperty float nz\n";
  header_ += "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  header_ += "property float quality\n";
  for (const auto& e : m.extra) header_ += "property float " + e.first + "\n";
  header_ += "element face " + std::to_string(m.faces.size()) + "\n";
  header_ += "property list uchar int vertex_indices\nend_header\n";
  vertex_bytes_ = 7 * 4 + 4 + 4 * m.extra.size();
  vertices_per_piece_ = std::max<size_t>(1, piece_bytes / vertex_bytes_);
  faces_per_piece_ = std::max<size_t>(1, piece_bytes / kFaceBytes);
}

bool PlyPieces::Next(std::string& out) {
  if (!header_done_) {
    header_done_ = true;
    out.assign(header_);
    return true;
  }
  const PlyMesh& m = mesh_;
  if (next_vertex_ < vertex_count_) {
    FillRecords(out, next_vertex_, vertex_count_, vertices_per_piece_, vertex_bytes_, [&](size_t i, char* p) {
      Put(p, m.positions[i].data(), 12);
      Put(p, m.normals[i].data(), 12);
      Put(p, m.colours[i].data(), 4);
      Put(p, &m.quality[i], 4);
      for (const auto& e : m.extra) Put(p, &e.second[i], 4);
    });
    return true;
  }
  if (next_face_ < face_count_) {
    FillRecords(out, next_face_, face_count_, faces_per_piece_, kFaceBytes, [&](size_t f, char* p) {
      *p++ = 3;
      const int corners[3] = {m.faces[f][0], m.faces[f][1], m.faces[f][2]};
      Put(p, corners, 12);
    });
    return true;
  }
  return false;
}

}  // namespace surfcap
