#include "pipeline/glyphs.h"

#include <cmath>
#include <algorithm>
#include <map>
#include <tuple>

namespace surfcap {

std::vector<int> EvenlySpacedSubset(const std::vector<Eigen::Vector3d>& positions, const std::vector<bool>& eligible,
                                    double spacing) {
  std::map<std::tuple<long, long, long>, std::pair<double, int>> best;
  for (size_t i = 0; i < positions.size(); ++i) {
    if (!eligible[i]) continue;
    const Eigen::Vector3d c = positions[i] / spacing;
    const std::tuple<long, long, long> key(std::lround(std::floor(c.x())), std::lround(std::floor(c.y())),
                                           std::lround(std::floor(c.z())));
    const Eigen::Vector3d centre(std::get<0>(key) + 0.5, std::get<1>(key) + 0.5, std::get<2>(key) + 0.5);
    const double d = (c - centre).squaredNorm();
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

void AddEllipseRibbon(PlyMesh& mesh, const Eigen::Vector3d& centre, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                      const Eigen::Vector3d& n, double width, double lift, const Rgba& colour) {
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

void AddSegmentRibbon(PlyMesh& mesh, const Eigen::Vector3d& from, const Eigen::Vector3d& to, const Eigen::Vector3d& n,
                      double width, double lift, const Rgba& colour) {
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
