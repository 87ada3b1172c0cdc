// Differential geometry of a surface point and the paper's surface velocity constraints.
//
// Hace, "Toward Optimal Robot Machining Considering the Workpiece Surface Geometry in a
// Task-Oriented Approach", Mathematics 2024, 12(2), 257: eqs. 8-21 (fundamental forms,
// Weingarten map, curvatures), 32 (S_v), 40 (S_w), 46 (S_C).
//
// Conventions: SI units (positions in m, curvatures in 1/m). n = r_u x r_v / |r_u x r_v| is the
// outward normal (pointing away from the material, towards the tool). L = r_uu . n etc. (eq. 14),
// so H > 0 where the surface curves towards n (a valley) and H < 0 on a convex bump.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace surfcap {

/// Everything the method needs at one surface point, in one parametrisation r(u, v).
/// All vectors are in the part frame, in metres (or dimensionless / 1/m as stated).
struct SurfaceFrame {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< r(u0, v0), m.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();     ///< Outward unit normal (eq. 8).
  Eigen::Vector3d d1 = Eigen::Vector3d::UnitX();         ///< Unit principal direction of k1.
  Eigen::Vector3d d2 = Eigen::Vector3d::UnitY();         ///< Unit principal direction of k2.
  double k1_per_m = 0;                                   ///< Larger principal curvature, 1/m.
  double k2_per_m = 0;                                   ///< Smaller principal curvature, 1/m.
  double mean_curvature_per_m = 0;                       ///< H = (k1 + k2) / 2 (eq. 21), 1/m.
  double gauss_curvature_per_m2 = 0;                     ///< K = k1 k2 (eq. 20), 1/m^2.

  // The parametrisation's derivatives (first order dimensionless, second order 1/m).
  Eigen::Vector3d r_u = Eigen::Vector3d::UnitX(), r_v = Eigen::Vector3d::UnitY();
  Eigen::Vector3d r_uu = Eigen::Vector3d::Zero(), r_uv = Eigen::Vector3d::Zero(),
                  r_vv = Eigen::Vector3d::Zero();
  double E = 1, F = 0, G = 1;                            ///< First fundamental form (eq. 11), dimensionless.
  double L = 0, M = 0, N = 0;                            ///< Second fundamental form (eq. 14), 1/m.
  Eigen::Matrix2d weingarten = Eigen::Matrix2d::Zero();  ///< W = I^-1 II (eq. 17), 1/m.

  Eigen::Matrix<double, 3, 2> S_v = Eigen::Matrix<double, 3, 2>::Zero();       ///< [r_u r_v] (eq. 32).
  Eigen::Matrix<double, 2, 3> S_v_pinv = Eigen::Matrix<double, 2, 3>::Zero();  ///< (S_v^T S_v)^-1 S_v^T.
  Eigen::Matrix<double, 3, 2> S_w =
      Eigen::Matrix<double, 3, 2>::Zero();  ///< S_v A II / sqrt(EG-F^2) (eq. 40), 1/m.
  Eigen::Matrix3d S_C =
      Eigen::Matrix3d::Zero();  ///< S_w S_v^+ (eq. 46): tangent velocity -> angular velocity, 1/m.
};

/// Builds the full record from the derivatives of any regular parametrisation r(u, v) at a point.
/// @param[in] position_m  r, metres.
/// @param[in] r_u, r_v    first derivatives (must be independent).
/// @param[in] r_uu, r_uv, r_vv  second derivatives, 1/m when u, v are lengths.
/// Principal curvatures and directions are the eigen-pairs of W (k1 >= k2), mapped to space by S_v.
/// Throws std::invalid_argument if r_u and r_v are (nearly) parallel.
SurfaceFrame SurfaceFrameFromDerivatives(const Eigen::Vector3d& position_m, const Eigen::Vector3d& r_u,
                                         const Eigen::Vector3d& r_v, const Eigen::Vector3d& r_uu,
                                         const Eigen::Vector3d& r_uv, const Eigen::Vector3d& r_vv);

/// The paper's explicit parametrisation z = f(x, y) (eqs. 4-21): r = [x, y, f(x, y)], with
/// the partial derivatives of f given in SI (fx, fy dimensionless; fxx, fxy, fyy in 1/m).
SurfaceFrame SurfaceFrameFromHeightField(double x_m, double y_m, double z_m, double fx, double fy, double fxx,
                                         double fxy, double fyy);

/// The local Monge parametrisation of a jet fit of Monge degree 2: r(u, v) = p + u d1 + v d2 +
/// (k1 u^2 + k2 v^2) / 2 n. d1, d2, n must form an orthonormal frame with d1 x d2 = n.
SurfaceFrame SurfaceFrameFromMonge(const Eigen::Vector3d& position_m, const Eigen::Vector3d& d1,
                                   const Eigen::Vector3d& d2, const Eigen::Vector3d& normal, double k1_per_m,
                                   double k2_per_m);

}  // namespace surfcap
