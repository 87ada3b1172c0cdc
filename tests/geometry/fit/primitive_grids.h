// Coarse UV grids of primitives, as a CAD system's default export writes them (tests of
// geometry/fit/primitive_*).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <vector>

namespace surfcap::test {

// float32 rounding, as an STL stores coordinates.
inline Eigen::Vector3d Float32(const Eigen::Vector3d& p) { return p.cast<float>().cast<double>(); }

// A UV grid of a torus (major radius R about `axis` through `centre`, tube r), `segments` per turn both
// ways, rounded to float32, and its outward normals.
struct Grid {
  std::vector<Eigen::Vector3d> points, normals;
};
inline Grid TorusGrid(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, double big_r, double r,
               int segments) {
  const Eigen::Quaterniond turn = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis);
  Grid g;
  for (int i = 0; i < segments; ++i) {
    for (int j = 0; j < segments; ++j) {
      const double u = 2 * M_PI * i / segments, v = 2 * M_PI * j / segments;
      const Eigen::Vector3d n(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v));
      const Eigen::Vector3d p((big_r + r * std::cos(v)) * std::cos(u),
                              (big_r + r * std::cos(v)) * std::sin(u), r * std::sin(v));
      g.points.push_back(Float32(centre + turn * p));
      g.normals.push_back(turn * n);
    }
  }
  return g;
}

}  // namespace surfcap::test
