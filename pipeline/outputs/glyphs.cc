#include "pipeline/outputs/glyphs.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <tuple>

namespace surfcap {

void GlyphOptions::Check() const {
  if (!(spacing_m >= 0) || !(surface_scale >= 0) || !(velocity_scale >= 0) || !std::isfinite(spacing_m) ||
      !std::isfinite(surface_scale) || !std::isfinite(velocity_scale)) {
    throw std::invalid_argument("glyph spacing and scales must be >= 0 (0 = automatic)");
  }
  if (!(width_fraction > 0 && width_fraction < 1))
    throw std::invalid_argument("glyph width fraction must be in (0, 1)");
}

std::vector<int> EvenlySpacedSubset(const std::vector<Eigen::Vector3d>& positions,
                                    const std::vector<bool>& eligible, double spacing,
                                    const Eigen::Vector3d& view) {
  const Eigen::Vector3d w = view.normalized();
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(w) * w;
  if (e1.norm() < 1e-6) e1 = Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY().dot(w) * w;
  e1.normalize();
  const Eigen::Vector3d e2 = w.cross(e1);
  // The squares tile the eligible points' extent exactly (sides within a factor 1.5 of `spacing`), so
  // that no thin column of squares holds only the border.
  double u0 = 1e300, u1 = -1e300, v0 = 1e300, v1 = -1e300;
  for (size_t i = 0; i < positions.size(); ++i) {
    if (!eligible[i]) continue;
    u0 = std::min(u0, positions[i].dot(e1));
    u1 = std::max(u1, positions[i].dot(e1));
    v0 = std::min(v0, positions[i].dot(e2));
    v1 = std::max(v1, positions[i].dot(e2));
  }
  if (u0 > u1) return {};
  const long nu = std::max(1L, std::lround((u1 - u0) / spacing)),
             nv = std::max(1L, std::lround((v1 - v0) / spacing));
  const double su = std::max((u1 - u0) / nu, 1e-300), sv = std::max((v1 - v0) / nv, 1e-300);
  // Per square: (distance to the square's centre, index).
  std::map<std::pair<long, long>, std::pair<double, int>> best;
  for (size_t i = 0; i < positions.size(); ++i) {
    if (!eligible[i]) continue;
    const double u = (positions[i].dot(e1) - u0) / su, v = (positions[i].dot(e2) - v0) / sv;
    const std::pair<long, long> key(std::min(nu - 1, std::lround(std::floor(u))),
                                    std::min(nv - 1, std::lround(std::floor(v))));
    const double du = u - (key.first + 0.5), dv = v - (key.second + 0.5);
    const double d = du * du + dv * dv;
    auto it = best.find(key);
    if (it == best.end() || d < it->second.first) best[key] = {d, static_cast<int>(i)};
  }
  std::vector<int> out;
  out.reserve(best.size());
  for (const auto& [key, value] : best) out.push_back(value.second);
  std::sort(out.begin(), out.end());
  return out;
}

namespace {

void AddVertex(PlyMesh& m, const Eigen::Vector3d& p, const Eigen::Vector3d& n, const Rgba& colour) {
  m.positions.push_back(p.cast<float>());
  m.normals.push_back(n.cast<float>());
  m.colours.push_back(colour);
  m.quality.push_back(0);
}

}  // namespace

void AddEllipseRibbon(PlyMesh& mesh, const Eigen::Vector3d& centre, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b, const Eigen::Vector3d& n, double width, double lift,
                      const Rgba& colour) {
  constexpr int kSegments = 48;
  const int first = static_cast<int>(mesh.positions.size());
  const Eigen::Vector3d c = centre + lift * n;
  for (int k = 0; k < kSegments; ++k) {
    const double t = 2 * M_PI * k / kSegments;
    const Eigen::Vector3d p = c + std::cos(t) * a + std::sin(t) * b;
    const Eigen::Vector3d tangent = -std::sin(t) * a + std::cos(t) * b;
    Eigen::Vector3d side = tangent.cross(n);
    side = side.norm() > 0 ? Eigen::Vector3d(side.normalized()) : Eigen::Vector3d(a.normalized());
    AddVertex(mesh, p - 0.5 * width * side, n, colour);
    AddVertex(mesh, p + 0.5 * width * side, n, colour);
  }
  for (int k = 0; k < kSegments; ++k) {
    const int i0 = first + 2 * k, i1 = first + 2 * ((k + 1) % kSegments);
    mesh.faces.push_back({i0, i0 + 1, i1 + 1});
    mesh.faces.push_back({i0, i1 + 1, i1});
  }
}

void AddSegmentRibbon(PlyMesh& mesh, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                      const Eigen::Vector3d& n, double width, double lift, const Rgba& colour) {
  const Eigen::Vector3d dir = to - from;
  if (!(dir.norm() > 0)) return;
  const Eigen::Vector3d side = dir.cross(n).normalized() * (0.5 * width);
  const int first = static_cast<int>(mesh.positions.size());
  const Eigen::Vector3d l = lift * n;
  AddVertex(mesh, from + l - side, n, colour);
  AddVertex(mesh, from + l + side, n, colour);
  AddVertex(mesh, to + l + side, n, colour);
  AddVertex(mesh, to + l - side, n, colour);
  mesh.faces.push_back({first, first + 1, first + 2});
  mesh.faces.push_back({first, first + 2, first + 3});
}

}  // namespace surfcap
