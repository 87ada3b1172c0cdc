#include "geometry/weld_vertices.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>

namespace surfcap {
namespace {

std::uint64_t Bits(double v) {
  v += 0.0;  // -0 becomes +0
  std::uint64_t b;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

std::uint64_t Hash(const Eigen::Vector3d& p) {
  // Mix the three coordinates' bit patterns (multiply-xorshift; a grid's coordinates share many bits).
  std::uint64_t h = Bits(p.x()) * 0x9E3779B97F4A7C15ull;
  h ^= (h >> 29) ^ (Bits(p.y()) * 0xC2B2AE3D27D4EB4Full);
  h ^= (h >> 31) ^ (Bits(p.z()) * 0x165667B19E3779F9ull);
  return h ^ (h >> 32);
}

bool Same(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return a.x() == b.x() && a.y() == b.y() && a.z() == b.z();
}

}  // namespace

WeldResult WeldIdenticalVertices(SurfaceSamples& s) {
  WeldResult result;
  const size_t n = s.positions_m.size();
  size_t capacity = 16;
  while (capacity < 2 * n) capacity *= 2;
  std::vector<int> slot(capacity, -1);  // index into `kept`, or -1
  const size_t mask = capacity - 1;
  std::vector<int> remap(n);
  std::vector<Eigen::Vector3d> kept;
  std::vector<Eigen::Vector3d> kept_normals;
  const bool with_normals = s.normals.size() == n;
  // The table is far larger than the caches: each corner's first probe is a cache miss. Hashing a
  // few corners ahead and prefetching their slots lets those misses overlap.
  constexpr size_t kAhead = 16;
  std::array<size_t, kAhead> ahead;
  for (size_t i = 0; i < std::min(n, kAhead); ++i) {
    ahead[i] = Hash(s.positions_m[i]) & mask;
    __builtin_prefetch(&slot[ahead[i]]);
  }
  kept.reserve(n / 4);
  for (size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d& p = s.positions_m[i];
    size_t h = ahead[i % kAhead];
    if (i + kAhead < n) {
      const size_t next = Hash(s.positions_m[i + kAhead]) & mask;
      ahead[i % kAhead] = next;
      __builtin_prefetch(&slot[next]);
    }
    while (slot[h] >= 0 && !Same(kept[slot[h]], p)) h = (h + 1) & mask;
    if (slot[h] < 0) {
      slot[h] = static_cast<int>(kept.size());
      kept.push_back(p);
      if (with_normals) kept_normals.push_back(s.normals[i]);
    }
    remap[i] = slot[h];
  }
  result.merged_vertices = static_cast<int>(n - kept.size());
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
  s.positions_m.swap(kept);
  if (with_normals) s.normals.swap(kept_normals);
  return result;
}

}  // namespace surfcap
