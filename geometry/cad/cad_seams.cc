#include "geometry/cad/cad_seams.h"

#include <cmath>
#include <unordered_map>
#include <vector>

namespace surfcap {
namespace {

struct PositionHash {
  size_t operator()(const Eigen::Vector3d& p) const {
    size_t h = 0;
    for (int i = 0; i < 3; ++i) h = h * 1000003u ^ std::hash<double>()(p[i] == 0 ? 0.0 : p[i]);  // +0 = -0
    return h;
  }
};

bool Agree(const ExactCurvature& a, const ExactCurvature& b, double cos_max) {
  return !a.defined || !b.defined || a.normal.dot(b.normal) >= cos_max;
}

// Drops the vertices that map elsewhere, keeping the order of the others; `target` becomes old -> new.
void Compact(SurfaceSamples& s, std::vector<int>& target) {
  const int n = s.VertexCount();
  std::vector<int> slot(n, -1);
  int kept = 0;
  for (int v = 0; v < n; ++v) {
    if (target[v] != v) continue;
    slot[v] = kept;
    s.positions_m[kept] = s.positions_m[v];
    s.exact[kept] = s.exact[v];
    if (s.cad_face.size() == static_cast<size_t>(n)) s.cad_face[kept] = s.cad_face[v];
    if (s.normals.size() == static_cast<size_t>(n)) s.normals[kept] = s.normals[v];
    ++kept;
  }
  for (int v = 0; v < n; ++v) target[v] = slot[target[v]];
  s.positions_m.resize(kept);
  s.exact.resize(kept);
  if (s.cad_face.size() == static_cast<size_t>(n)) s.cad_face.resize(kept);
  if (s.normals.size() == static_cast<size_t>(n)) s.normals.resize(kept);
}

}  // namespace

SeamWeld WeldSmoothSeams(SurfaceSamples& samples, double max_angle_deg) {
  SeamWeld result;
  const int n = samples.VertexCount();
  if (samples.exact.size() != static_cast<size_t>(n) || n == 0) return result;
  const double cos_max = std::cos(max_angle_deg * M_PI / 180);
  std::unordered_map<Eigen::Vector3d, std::vector<int>, PositionHash> at;  // position -> kept vertices
  at.reserve(n);
  std::vector<int> target(n);
  for (int v = 0; v < n; ++v) {
    target[v] = v;
    std::vector<int>& here = at[samples.positions_m[v]];
    for (int k : here) {
      if (Agree(samples.exact[k], samples.exact[v], cos_max)) {
        target[v] = k;
        break;
      }
    }
    if (target[v] == v) here.push_back(v);
  }
  Compact(samples, target);
  result.merged_vertices = n - samples.VertexCount();
  std::vector<std::array<int, 3>> faces;
  faces.reserve(samples.faces.size());
  for (const auto& f : samples.faces) {
    const std::array<int, 3> t{target[f[0]], target[f[1]], target[f[2]]};
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++result.dropped_faces;
      continue;
    }
    faces.push_back(t);
  }
  samples.faces.swap(faces);
  return result;
}

}  // namespace surfcap
