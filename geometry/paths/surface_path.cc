#include "geometry/paths/surface_path.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <stdexcept>

namespace surfcap {

NearestSurfacePoint::NearestSurfacePoint(const std::vector<Eigen::Vector3d>& positions_m, double cell_m, bool planar)
    : positions_(positions_m), cell_(cell_m > 0 ? cell_m : 1e-3), planar_(planar) {
  std::vector<std::pair<long long, int>> keyed(positions_m.size());
  for (size_t i = 0; i < positions_m.size(); ++i) {
    const Eigen::Vector3d c = (positions_m[i] / cell_).array().floor();
    keyed[i] = {Key(static_cast<long long>(c.x()), static_cast<long long>(c.y()),
                    planar ? 0 : static_cast<long long>(c.z())),
                static_cast<int>(i)};
  }
  std::sort(keyed.begin(), keyed.end());
  for (const auto& [key, index] : keyed) {
    keys_.push_back(key);
    order_.push_back(index);
  }
}

long long NearestSurfacePoint::Key(long long ix, long long iy, long long iz) const {
  // 21 bits per axis: cells of a part up to 2^21 cells across (2 km at 1 mm).
  const long long m = (1LL << 21) - 1;
  return ((ix & m) << 42) | ((iy & m) << 21) | (iz & m);
}

template <typename Visit>
void NearestSurfacePoint::ForEachNear(const Eigen::Vector3d& q, double reach_m, Visit visit) const {
  const int reach = static_cast<int>(std::ceil(reach_m / cell_));
  const Eigen::Vector3d c = (q / cell_).array().floor();
  const long long cx = static_cast<long long>(c.x()), cy = static_cast<long long>(c.y()),
                  cz = planar_ ? 0 : static_cast<long long>(c.z());
  const int zreach = planar_ ? 0 : reach;
  for (long long ix = cx - reach; ix <= cx + reach; ++ix) {
    for (long long iy = cy - reach; iy <= cy + reach; ++iy) {
      for (long long iz = cz - zreach; iz <= cz + zreach; ++iz) {
        const long long key = Key(ix, iy, iz);
        for (auto it = std::lower_bound(keys_.begin(), keys_.end(), key); it != keys_.end() && *it == key; ++it) {
          const int i = order_[it - keys_.begin()];
          Eigen::Vector3d d = positions_[i] - q;
          if (planar_) d.z() = 0;
          visit(i, d.squaredNorm());
        }
      }
    }
  }
}

std::optional<int> NearestSurfacePoint::Find(const Eigen::Vector3d& q, double max_distance_m) const {
  if (!q.allFinite()) return std::nullopt;
  double best = max_distance_m * max_distance_m;
  std::optional<int> found;
  ForEachNear(q, max_distance_m, [&](int i, double d2) {
    if (d2 < best || (d2 == best && found && i < *found)) best = d2, found = i;
  });
  return found;
}

std::vector<int> NearestSurfacePoint::AllWithin(const Eigen::Vector3d& q, double radius_m) const {
  std::vector<int> within;
  if (!q.allFinite()) return within;
  ForEachNear(q, radius_m, [&](int i, double d2) {
    if (d2 <= radius_m * radius_m) within.push_back(i);
  });
  std::sort(within.begin(), within.end());
  return within;
}

namespace {

std::string Mm(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g mm", metres * 1e3);
  return text;
}

Eigen::Vector3d OnTangentPlane(const PathSurface& s, int i, const Eigen::Vector3d& p) {
  return p - (p - s.positions_m[i]).dot(s.normals[i]) * s.normals[i];
}

}  // namespace

std::vector<PathPoint> SnapPathToSurface(const PathSurface& surface, const std::vector<Eigen::Vector3d>& points_m,
                                         const SnapOptions& options, const std::vector<int>& lines) {
  const double lateral = options.max_lateral_spacings * surface.spacing_m;
  const double reach = std::hypot(lateral, options.max_normal_distance_m);
  const NearestSurfacePoint nearest(surface.positions_m, std::max(reach, 1e-6), false);
  std::vector<PathPoint> path;
  for (size_t r = 0; r < points_m.size(); ++r) {
    const std::string row =
        "line " + std::to_string(r < lines.size() ? lines[r] : static_cast<int>(r) + 1) + ": ";
    const Eigen::Vector3d& p = points_m[r];
    if (!p.allFinite()) throw std::invalid_argument(row + "the point is not finite");
    const std::optional<int> i = nearest.Find(p, reach);
    if (!i) {
      throw std::invalid_argument(row + "no analysed surface point within " + Mm(reach) +
                                  ": the path leaves the analysed surface (or is in another unit or frame)");
    }
    const double off = std::abs((p - surface.positions_m[*i]).dot(surface.normals[*i]));
    if (off > options.max_normal_distance_m) {
      throw std::invalid_argument(row + "the point is " + Mm(off) + " off the surface (at most " +
                                  Mm(options.max_normal_distance_m) + ", --tolerance)");
    }
    path.push_back({OnTangentPlane(surface, *i, p), *i, false});
  }
  return path;
}

std::vector<PathPoint> RasterPath(const PathSurface& surface, const RasterOptions& options) {
  const double h = options.point_spacing_m > 0 ? options.point_spacing_m : surface.spacing_m;
  if (!(h > 0) || !(options.step_m > 0) || surface.positions_m.empty() || !(options.approach.norm() > 0)) return {};
  // The plane's axes: e1 the part's x projected on it (y where x is the approach), e2 = approach x e1.
  const Eigen::Vector3d w = options.approach.normalized();
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX() - w.x() * w;
  if (e1.norm() < 1e-6) e1 = Eigen::Vector3d::UnitY() - w.y() * w;
  e1.normalize();
  const Eigen::Vector3d e2 = w.cross(e1);
  const Eigen::Vector3d along = std::cos(options.angle_rad) * e1 + std::sin(options.angle_rad) * e2;
  const Eigen::Vector3d across = w.cross(along);
  // Positions in (along, across, approach) coordinates: the nearest point as seen from the approach
  // side is the nearest in the first two.
  std::vector<Eigen::Vector3d> seen(surface.positions_m.size());
  double a_lo = 1e300, a_hi = -1e300, b_lo = 1e300, b_hi = -1e300;
  for (size_t i = 0; i < seen.size(); ++i) {
    const Eigen::Vector3d& p = surface.positions_m[i];
    seen[i] = Eigen::Vector3d(p.dot(along), p.dot(across), p.dot(w));
    a_lo = std::min(a_lo, seen[i].x());
    a_hi = std::max(a_hi, seen[i].x());
    b_lo = std::min(b_lo, seen[i].y());
    b_hi = std::max(b_hi, seen[i].y());
  }
  const NearestSurfacePoint nearest(seen, 1.5 * h, true);
  const int lines = std::max(1, static_cast<int>(std::floor((b_hi - b_lo) / options.step_m)) + 1);
  const double b0 = 0.5 * (b_lo + b_hi) - 0.5 * (lines - 1) * options.step_m;  // centred across
  const int steps = static_cast<int>(std::ceil((a_hi - a_lo) / h));
  std::vector<PathPoint> path;
  bool gap = false;
  for (int k = 0; k < lines; ++k) {
    const double b = b0 + k * options.step_m;
    for (int j = 0; j <= steps; ++j) {
      const double a = k % 2 == 0 ? a_lo + j * h : a_hi - j * h;
      const std::optional<int> i = nearest.Find(Eigen::Vector3d(a, b, 0), 1.5 * h);
      if (!i) {
        gap = !path.empty();
        continue;
      }
      // Along the approach onto the nearest point's tangent plane (n . w > 0 on a surface seen from it).
      const Eigen::Vector3d& n = surface.normals[*i];
      const Eigen::Vector3d& q = surface.positions_m[*i];
      Eigen::Vector3d p = a * along + b * across + q.dot(w) * w;
      if (std::abs(n.dot(w)) > 1e-6) p -= ((p - q).dot(n)) / n.dot(w) * w;
      path.push_back({p, *i, gap});
      gap = false;
    }
    gap = !path.empty();  // the move to the next line is a link, not machining
  }
  if (!path.empty()) path.front().gap_before = false;
  return path;
}

}  // namespace surfcap
