// Velocity capability figures at a surface point, from J_C# (kinematics/method/constrained_jacobian.h).
//
// The paper (Fig. 10, eq. 68) bounds the joint-speed 2-norm: ||qdot||_2 <= 1 rad/s. Going beyond it,
// the real limits are per joint, |qdot_i| <= w_i; then the feed reachable along a tangent direction u
// is 1 / ||W^-1 J_C# u||_inf (the decomposed-twist-feasibility idea of the paper's ref. [30]).
#pragma once

#include <Eigen/Core>
#include <array>

#include "kinematics/method/constrained_jacobian.h"

namespace surfcap {

/// The largest speed along unit tangent u with ||qdot||_2 <= 1 rad/s: 1 / ||J_C# u||_2 (eq. 68), m/s.
double SpeedAlongDirection(const Matrix63d& JC, const Eigen::Vector3d& u);

/// The largest feed along unit tangent u with |qdot_i| <= w_i: 1 / ||W^-1 J_C# u||_inf, m/s.
double FeedAlongDirection(const Matrix63d& JC, const std::array<double, 6>& max_speed_rad_s,
                          const Eigen::Vector3d& u);

struct Capability {
  double capability_m_s = 0;  ///< The paper's velocity capability: mean of the two semi-axes (Fig. 10).
  double minor_m_s = 0;       ///< Smallest semi-axis 1/sigma1.
  double major_m_s = 0;       ///< Largest semi-axis 1/sigma2.
  double feed_min_m_s = 0;    ///< Feed safe in every tangent direction under the joint speed limits.
  double feed_max_m_s = 0;    ///< Best feed over all tangent directions under the limits...
  Eigen::Vector3d feed_max_direction = Eigen::Vector3d::UnitX();  ///< ...and its unit direction (base).
};

/// feed_min alone, as ComputeCapability gives it: 1 / max_i ||row_i(W^-1 J_C#)|| in the ellipse's tangent
/// basis (the placement search needs no more).
double FeedMin(const Matrix63d& JC, const VelocityEllipse& ellipse, const std::array<double, 6>& max_speed_rad_s);

/// `tangent1`, `tangent2`: an orthonormal basis of the tangent plane (base axes), e.g. the ellipse axes.
/// feed_min = 1 / max_i ||row_i(W^-1 J_C#)||_2 (exact); feed_max minimises the piecewise-linear
/// max_i |b_i . u| over the unit circle by testing every direction where it can be minimal
/// (u orthogonal to some b_i or to some b_i -+ b_j), also exact.
Capability ComputeCapability(const Matrix63d& JC, const VelocityEllipse& ellipse,
                             const std::array<double, 6>& max_speed_rad_s);

}  // namespace surfcap
