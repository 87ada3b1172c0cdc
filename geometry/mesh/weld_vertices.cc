#include "geometry/mesh/weld_vertices.h"

#include <algorithm>
#include <array>
#include <cstring>

namespace surfcap {
namespace {

std::uint64_t Bits(double v) {
  v += 0.0;  // -0 becomes +0
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

bool Same(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.x() == b.x() && a.y() == b.y() && a.z() == b.z();
}

size_t TableSizeFor(size_t vertices) {
  size_t capacity = 16;
  while (capacity < 2 * vertices) capacity *= 2;
  return capacity;
}

}  // namespace

std::uint64_t VertexWelder::Hash(const Eigen::Vector3d& p) {
  // Mix the three coordinates' bit patterns (multiply-xorshift; a grid's coordinates share many bits).
  std::uint64_t h = Bits(p.x()) * 0x9E3779B97F4A7C15ull;
  h ^= (h >> 29) ^ (Bits(p.y()) * 0xC2B2AE3D27D4EB4Full);
  h ^= (h >> 31) ^ (Bits(p.z()) * 0x165667B19E3779F9ull);
  return h ^ (h >> 32);
}

VertexWelder::VertexWelder(size_t expected_vertices)
    : slot_(TableSizeFor(expected_vertices), -1), mask_(slot_.size() - 1) {
  positions_.reserve(expected_vertices);
}

int VertexWelder::Add(const Eigen::Vector3d& p) {
  size_t h = Hash(p) & mask_;
  while (slot_[h] >= 0 && !Same(positions_[slot_[h]], p)) h = (h + 1) & mask_;
  if (slot_[h] >= 0) return slot_[h];
  const int index = static_cast<int>(positions_.size());
  slot_[h] = index;
  positions_.push_back(p);
  if (2 * positions_.size() > slot_.size()) Grow();
  return index;
}

void VertexWelder::Grow() {
  std::vector<int>(2 * slot_.size(), -1).swap(slot_);
  mask_ = slot_.size() - 1;
  for (size_t i = 0; i < positions_.size(); ++i) {
    size_t h = Hash(positions_[i]) & mask_;
    while (slot_[h] >= 0) h = (h + 1) & mask_;  // all distinct: no comparisons needed
    slot_[h] = static_cast<int>(i);
  }
}

WeldResult WeldIdenticalVertices(SurfaceSamples& s) {
  WeldResult result;
  const size_t n = s.positions_m.size();
  VertexWelder welder(n);
  std::vector<int> remap(n);
  std::vector<Eigen::Vector3d> kept_normals;
  const bool with_normals = s.normals.size() == n;
  constexpr size_t kAhead = 16;  // see VertexWelder::Prefetch
  for (size_t i = 0; i < std::min(n, kAhead); ++i) welder.Prefetch(s.positions_m[i]);
  for (size_t i = 0; i < n; ++i) {
    if (i + kAhead < n) welder.Prefetch(s.positions_m[i + kAhead]);
    const size_t before = welder.positions().size();
    remap[i] = welder.Add(s.positions_m[i]);
    if (with_normals && welder.positions().size() > before) kept_normals.push_back(s.normals[i]);
  }
  result.merged_vertices = static_cast<int>(n - welder.positions().size());
  size_t out = 0;
  for (size_t f = 0; f < s.faces.size(); ++f) {
    std::array<int, 3> face = s.faces[f];
    for (int& v : face) v = remap[v];
    if (face[0] == face[1] || face[1] == face[2] || face[0] == face[2]) {
      ++result.dropped_faces;
      continue;
    }
    s.faces[out++] = face;
  }
  s.faces.resize(out);
  s.positions_m.swap(welder.positions());
  if (with_normals) s.normals.swap(kept_normals);
  return result;
}

}  // namespace surfcap
