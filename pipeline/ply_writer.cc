#include "pipeline/ply_writer.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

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

}  // namespace

std::string EncodePly(const PlyMesh& m) {
  std::string out;
  EncodePly(m, out);
  return out;
}

void EncodePly(const PlyMesh& m, std::string& out) {
  const size_t n = m.positions.size();
  if (m.normals.size() != n || m.colours.size() != n || m.quality.size() != n) {
    throw std::invalid_argument("EncodePly: per-vertex arrays differ in size");
  }
  for (const auto& e : m.extra) {
    if (e.second.size() != n)
      throw std::invalid_argument("EncodePly: extra property '" + e.first + "' has the wrong size");
  }
  out.assign("ply\nformat binary_little_endian 1.0\n");
  for (const std::string& c : m.comments) out += "comment " + c + "\n";
  out += "element vertex " + std::to_string(n) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  out += "property float nx\nproperty float ny\nproperty float nz\n";
  out += "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  out += "property float quality\n";
  for (const auto& e : m.extra) out += "property float " + e.first + "\n";
  out += "element face " + std::to_string(m.faces.size()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  // Fixed-size records at known offsets: the body is written in place, in parallel.
  const size_t record = 7 * 4 + 4 + 4 * m.extra.size(), face_record = 13;
  const size_t header = out.size(), faces_at = header + n * record;
  for (const auto& f : m.faces) {
    for (int k = 0; k < 3; ++k) {
      if (f[k] < 0 || static_cast<size_t>(f[k]) >= n)
        throw std::invalid_argument("EncodePly: face index out of range");
    }
  }
  out.resize(faces_at + m.faces.size() * face_record);
  char* body = &out[0];
  tbb::parallel_for(tbb::blocked_range<size_t>(0, n, 1 << 14), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t i = r.begin(); i != r.end(); ++i) {
      char* p = body + header + i * record;
      Put(p, m.positions[i].data(), 12);
      Put(p, m.normals[i].data(), 12);
      Put(p, m.colours[i].data(), 4);
      Put(p, &m.quality[i], 4);
      for (const auto& e : m.extra) Put(p, &e.second[i], 4);
    }
  });
  tbb::parallel_for(tbb::blocked_range<size_t>(0, m.faces.size(), 1 << 15), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t f = r.begin(); f != r.end(); ++f) {
      char* p = body + faces_at + f * face_record;
      *p++ = 3;
      const int corners[3] = {m.faces[f][0], m.faces[f][1], m.faces[f][2]};
      Put(p, corners, 12);
    }
  });
}

}  // namespace surfcap
