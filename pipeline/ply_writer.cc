#include "pipeline/ply_writer.h"

#include <cstring>
#include <stdexcept>

namespace surfcap {
namespace {

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__, "the PLY writer assumes a little-endian host");

template <typename T>
void Put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

}  // namespace

std::string EncodePly(const PlyMesh& m) {
  const size_t n = m.positions.size();
  if (m.normals.size() != n || m.colours.size() != n || m.quality.size() != n) {
    throw std::invalid_argument("EncodePly: per-vertex arrays differ in size");
  }
  for (const auto& e : m.extra) {
    if (e.second.size() != n)
      throw std::invalid_argument("EncodePly: extra property '" + e.first + "' has the wrong size");
  }
  std::string out = "ply\nformat binary_little_endian 1.0\n";
  for (const std::string& c : m.comments) out += "comment " + c + "\n";
  out += "element vertex " + std::to_string(n) + "\n";
  out += "property float x\nproperty float y\nproperty float z\n";
  out += "property float nx\nproperty float ny\nproperty float nz\n";
  out += "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n";
  out += "property float quality\n";
  for (const auto& e : m.extra) out += "property float " + e.first + "\n";
  out += "element face " + std::to_string(m.faces.size()) + "\n";
  out += "property list uchar int vertex_indices\nend_header\n";
  const size_t record = 7 * 4 + 4 + 4 * m.extra.size();
  out.reserve(out.size() + n * record + m.faces.size() * 13);
  for (size_t i = 0; i < n; ++i) {
    for (int k = 0; k < 3; ++k) Put(out, m.positions[i][k]);
    for (int k = 0; k < 3; ++k) Put(out, m.normals[i][k]);
    for (int k = 0; k < 4; ++k) Put(out, m.colours[i][k]);
    Put(out, m.quality[i]);
    for (const auto& e : m.extra) Put(out, e.second[i]);
  }
  for (const auto& f : m.faces) {
    Put(out, static_cast<unsigned char>(3));
    for (int k = 0; k < 3; ++k) {
      if (f[k] < 0 || static_cast<size_t>(f[k]) >= n)
        throw std::invalid_argument("EncodePly: face index out of range");
      Put(out, static_cast<int>(f[k]));
    }
  }
  return out;
}

}  // namespace surfcap
