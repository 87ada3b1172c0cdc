#include "geometry/fit/two_lines.h"

namespace surfcap {
namespace {

// Whether q lies farther than tolerance_m from the line through a and b (a != b).
bool OffLine(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& q,
             double tolerance_m) {
  const Eigen::Vector3d u = (b - a).normalized();
  const Eigen::Vector3d d = q - a;
  return (d - d.dot(u) * u).norm() > tolerance_m;
}

}  // namespace

bool OnTwoLines(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& points, double tolerance_m) {
  if (points.size() <= 2) return true;
  // The first line runs from p through one of the points; the others must then lie on one line.
  for (const Eigen::Vector3d& a : points) {
    if (!((a - p).norm() > tolerance_m)) continue;
    std::vector<const Eigen::Vector3d*> rest;
    for (const Eigen::Vector3d& q : points) {
      if (OffLine(p, a, q, tolerance_m)) rest.push_back(&q);
    }
    if (rest.size() <= 2) return true;
    if ((*rest[1] - *rest[0]).norm() <= tolerance_m) continue;  // (a repeated point: try another line)
    bool second_line = true;
    for (const Eigen::Vector3d* q : rest)
      second_line = second_line && !OffLine(*rest[0], *rest[1], *q, tolerance_m);
    if (second_line) return true;
  }
  return false;
}

}  // namespace surfcap
