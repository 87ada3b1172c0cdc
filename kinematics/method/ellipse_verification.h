// The paper's check of the velocity ellipse (eq. 68, Fig. 11): along a tangent direction u, the
// largest tool speed for a unit joint-speed 2-norm is 1/||J_C# u||, and the tip of u times that speed
// must lie on the ellipse of J_C# (eqs. 60-67). surfcap draws these vectors and reports the worst
// relative misfit of every analysed point's ellipse.
#pragma once

#include <Eigen/Core>
#include <array>

#include "kinematics/method/constrained_jacobian.h"

namespace surfcap {

constexpr int kVerificationDirections = 8;

struct VerificationVector {
  Eigen::Vector3d
      direction_in_base;  ///< u_j = cos(phi_j) major_axis + sin(phi_j) minor_axis, phi_j = j pi/4.
  double speed_m_s = 0;   ///< 1/||J_C# u_j|| (eq. 68), m/s per rad/s.
  /// |(x/a)^2 + (y/b)^2 - 1| for the tip (x, y) = speed (cos phi_j, sin phi_j) in the ellipse's axes,
  /// a = major_m_s, b = minor_m_s: 0 when the tip lies on the ellipse (rounding: ~1e-15).
  double relative_misfit = 0;
};

/// The 8 verification vectors of `ellipse`, which must be ComputeVelocityEllipse(JC, normal).
std::array<VerificationVector, kVerificationDirections> VerifyEllipse(const Matrix63d& JC,
                                                                      const VelocityEllipse& ellipse);

}  // namespace surfcap
