#include "geometry/fit/chord_curvature.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace surfcap {
namespace {

constexpr int kMinChords = 6;
// Of the column-scaled system: chords in fewer than three directions (a strip seen from one of its
// lines, chords along two lines only) make it singular, and it bounds how far the chords' errors are
// amplified.
constexpr double kMaxCondition = 1e3;

// Any unit vector perpendicular to n.
Eigen::Vector3d Perpendicular(const Eigen::Vector3d& n) {
  const Eigen::Vector3d a = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(a).normalized();
}

}  // namespace

ChordCurvature FitChordCurvature(const Eigen::Vector3d& centre_m, const Eigen::Vector3d& normal,
                                 const std::vector<Eigen::Vector3d>& ring_m) {
  ChordCurvature out;
  const Eigen::Vector3d t1 = Perpendicular(normal), t2 = normal.cross(t1);
  // Rows in curvature units: 2 z / rho^2 = a cos^2 + 2 b cos sin + c sin^2 (Euler's formula in the
  // chord's direction in the tangent plane), rho the chord's length.
  Eigen::Matrix<double, Eigen::Dynamic, 3> a(ring_m.size(), 3);
  Eigen::VectorXd b(ring_m.size());
  int rows = 0;
  out.min_chord_k_per_m = 1e300;
  out.max_chord_k_per_m = -1e300;
  for (const Eigen::Vector3d& p : ring_m) {
    const Eigen::Vector3d d = p - centre_m;
    const double x = d.dot(t1), y = d.dot(t2), z = d.dot(normal), w = x * x + y * y, rho2 = w + z * z;
    if (!(w > 1e-6 * rho2) || !std::isfinite(rho2)) continue;
    a.row(rows) << x * x / w, 2 * x * y / w, y * y / w;
    b(rows) = 2 * z / rho2;
    out.min_chord_k_per_m = std::min(out.min_chord_k_per_m, b(rows));
    out.max_chord_k_per_m = std::max(out.max_chord_k_per_m, b(rows));
    ++rows;
  }
  if (rows < kMinChords) return out;
  Eigen::MatrixXd m = a.topRows(rows);
  Eigen::VectorXd scale = m.colwise().norm().transpose();
  for (int c = 0; c < 3; ++c) {
    if (!(scale(c) > 0)) return out;
    m.col(c) /= scale(c);
  }
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd sv = svd.singularValues();
  out.condition = sv(0) / sv(2);
  if (!(out.condition <= kMaxCondition)) return out;
  Eigen::VectorXd coef = svd.solve(b.head(rows));
  for (int c = 0; c < 3; ++c) coef(c) /= scale(c);
  Eigen::Matrix2d shape;
  shape << coef(0), coef(1), coef(1), coef(2);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(shape);  // ascending
  out.residual_per_m = std::sqrt((a.topRows(rows) * coef - b.head(rows)).squaredNorm() / rows);
  out.k2_per_m = eig.eigenvalues()(0);
  out.k1_per_m = eig.eigenvalues()(1);
  const Eigen::Vector2d e1 = eig.eigenvectors().col(1);
  out.d1 = (e1(0) * t1 + e1(1) * t2).normalized();
  out.d2 = normal.cross(out.d1);
  out.determined = std::isfinite(out.k1_per_m) && std::isfinite(out.k2_per_m);
  return out;
}

}  // namespace surfcap
