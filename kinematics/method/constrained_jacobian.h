// The surface-constrained kinematics of the paper (Hace 2024, section 3.3-3.4):
// strong Jacobians (eqs. 48-49), the block inverse (eq. 50), the augmented inverse Jacobian
// J_C# (eq. 55) and its velocity ellipse in the tangent plane (eqs. 61-67).
//
// Everything is in base axes: J is the TCP's geometric Jacobian [J_T; J_R]; S_v (3x2) and S_w (3x2)
// are the surface's velocity constraints (geometry/surface/surface_frame.h) rotated into the base frame.
#pragma once

#include <Eigen/Core>

#include "kinematics/arms/forward_kinematics.h"

namespace surfcap {

using Matrix63d = Eigen::Matrix<double, 6, 3>;
using Matrix32d = Eigen::Matrix<double, 3, 2>;
using Matrix36d = Eigen::Matrix<double, 3, 6>;

struct StrongJacobians {
  Matrix36d J_T_strong;  ///< J~_T = J_T (I - J_R^+ J_R) (eq. 48), m/rad.
  Matrix36d J_R_strong;  ///< J~_R = J_R (I - J_T^+ J_T) (eq. 49), dimensionless.
};
StrongJacobians ComputeStrongJacobians(const Matrix6d& J);

/// [J~_T^+  J~_R^+] (eq. 50): equals J^-1 for a non-singular J. Computed by pseudo-inverses (SVD).
Matrix6d BlockInverseFromStrongJacobians(const Matrix6d& J);

/// J_C# = J~_T^+ S_v S_v^+ + J~_R^+ S_w S_v^+ (eq. 55), 6x3 rad/m: maps a tangent TCP velocity (m/s,
/// base axes) to joint rates (rad/s) that move the tool along the surface keeping it normal.
/// Uses J^-1 = [J~_T^+ J~_R^+] (eq. 50) through an LU solve; J must be non-singular.
Matrix63d AugmentedInverseJacobian(const Matrix6d& J, const Matrix32d& S_v_base, const Matrix32d& S_w_base);

/// The ellipse {v : v^T J_C#^T J_C# v <= 1} in the tangent plane (eqs. 60-67).
struct VelocityEllipse {
  double sigma1 = 0, sigma2 = 0;  ///< Non-zero singular values of J_C#, sigma1 >= sigma2, rad/m.
  double sigma3 = 0;              ///< |J_C# n|: 0 to rounding (rank 2).
  Eigen::Vector3d minor_axis = Eigen::Vector3d::UnitX();  ///< Unit direction of semi-axis 1/sigma1 (base).
  Eigen::Vector3d major_axis = Eigen::Vector3d::UnitY();  ///< Unit direction of semi-axis 1/sigma2 (base).
  double minor_m_s() const { return 1 / sigma1; }         ///< m/s per rad/s of joint-speed 2-norm.
  double major_m_s() const { return 1 / sigma2; }
};
/// The SVD of J_C# (eqs. 61-67), computed in closed form from J_C# restricted to the tangent plane
/// (J_C# n = 0 by eq. 58). The axes' signs are fixed so that (minor, major, normal) is right-handed
/// with `normal` the outward surface normal in base axes; sigma3 = |J_C# n|.
VelocityEllipse ComputeVelocityEllipse(const Matrix63d& JC, const Eigen::Vector3d& normal_in_base);

}  // namespace surfcap
