#include "geometry/surface/surface_frame.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

namespace surfcap {

namespace {

// Everything of eqs. 8-46 but the principal directions (which SurfaceFrameFromMonge knows already).
SurfaceFrame FrameWithoutDirections(const Eigen::Vector3d& position_m, const Eigen::Vector3d& r_u,
                                    const Eigen::Vector3d& r_v, const Eigen::Vector3d& r_uu,
                                    const Eigen::Vector3d& r_uv, const Eigen::Vector3d& r_vv) {
  SurfaceFrame s;
  s.position_m = position_m;
  s.r_u = r_u;
  s.r_v = r_v;
  s.r_uu = r_uu;
  s.r_uv = r_uv;
  s.r_vv = r_vv;
  const Eigen::Vector3d cross = r_u.cross(r_v);
  const double cross_norm = cross.norm();
  if (!(cross_norm > 1e-12 * r_u.norm() * r_v.norm())) {
    throw std::invalid_argument("SurfaceFrameFromDerivatives: r_u and r_v are parallel (irregular point)");
  }
  s.normal = cross / cross_norm;  // eq. 8
  s.E = r_u.dot(r_u);             // eq. 11
  s.F = r_u.dot(r_v);
  s.G = r_v.dot(r_v);
  s.L = r_uu.dot(s.normal);  // eq. 14
  s.M = r_uv.dot(s.normal);
  s.N = r_vv.dot(s.normal);
  const double det_I = s.E * s.G - s.F * s.F;
  Eigen::Matrix2d first, second;
  first << s.E, s.F, s.F, s.G;
  second << s.L, s.M, s.M, s.N;
  s.weingarten = first.inverse() * second;                                         // eq. 17
  s.gauss_curvature_per_m2 = (s.L * s.N - s.M * s.M) / det_I;                      // eq. 20
  s.mean_curvature_per_m = (s.E * s.N + s.G * s.L - 2 * s.F * s.M) / (2 * det_I);  // eq. 21
  const double disc =
      std::sqrt(std::max(0.0, s.mean_curvature_per_m * s.mean_curvature_per_m - s.gauss_curvature_per_m2));
  s.k1_per_m = s.mean_curvature_per_m + disc;
  s.k2_per_m = s.mean_curvature_per_m - disc;

  s.S_v << r_u, r_v;                                                       // eq. 32
  s.S_v_pinv = (s.S_v.transpose() * s.S_v).inverse() * s.S_v.transpose();  // left pseudo-inverse
  Eigen::Matrix2d A;
  A << 0, 1, -1, 0;                                 // eq. 39
  s.S_w = s.S_v * (A * second) / std::sqrt(det_I);  // eq. 40
  s.S_C = s.S_w * s.S_v_pinv;                       // eq. 46
  return s;
}

}  // namespace

SurfaceFrame SurfaceFrameFromDerivatives(const Eigen::Vector3d& position_m, const Eigen::Vector3d& r_u,
                                         const Eigen::Vector3d& r_v, const Eigen::Vector3d& r_uu,
                                         const Eigen::Vector3d& r_uv, const Eigen::Vector3d& r_vv) {
  SurfaceFrame s = FrameWithoutDirections(position_m, r_u, r_v, r_uu, r_uv, r_vv);
  Eigen::Matrix2d first, second;
  first << s.E, s.F, s.F, s.G;
  second << s.L, s.M, s.M, s.N;
  // Principal directions: W is self-adjoint in the metric I, so solve the symmetric generalized
  // problem II a = k I a; the tangent vector S_v a is then a principal direction.
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::Matrix2d> eig(second, first);
  // Eigenvalues ascend: column 1 belongs to k1 (the larger).
  Eigen::Vector3d d1 = s.S_v * eig.eigenvectors().col(1);
  d1.normalize();
  s.d1 = d1;
  s.d2 = s.normal.cross(d1);  // right-handed (d1, d2, n)
  return s;
}

SurfaceFrame SurfaceFrameFromHeightField(double x_m, double y_m, double z_m, double fx, double fy, double fxx,
                                         double fxy, double fyy) {
  return SurfaceFrameFromDerivatives(Eigen::Vector3d(x_m, y_m, z_m), Eigen::Vector3d(1, 0, fx),
                                     Eigen::Vector3d(0, 1, fy), Eigen::Vector3d(0, 0, fxx),
                                     Eigen::Vector3d(0, 0, fxy), Eigen::Vector3d(0, 0, fyy));
}

SurfaceFrame SurfaceFrameFromMonge(const Eigen::Vector3d& position_m, const Eigen::Vector3d& d1,
                                   const Eigen::Vector3d& d2, const Eigen::Vector3d& normal, double k1_per_m,
                                   double k2_per_m) {
  SurfaceFrame s = FrameWithoutDirections(position_m, d1, d2, k1_per_m * normal, Eigen::Vector3d::Zero(),
                                          k2_per_m * normal);
  // The principal directions are the fit's (an eigen-solver's would be arbitrary at an umbilic).
  s.d1 = d1;
  s.d2 = d2;
  s.k1_per_m = std::max(k1_per_m, k2_per_m);
  s.k2_per_m = std::min(k1_per_m, k2_per_m);
  if (k1_per_m < k2_per_m) {
    s.d1 = d2;
    s.d2 = -d1;
  }
  return s;
}

}  // namespace surfcap
