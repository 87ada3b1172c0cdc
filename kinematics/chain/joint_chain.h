// A serial chain of six revolute joints as a URDF describes it: each joint's fixed origin in the
// previous link and its axis, then the flange in the last link. Forward kinematics and the
// Jacobian of the industrial arms (OPW class) and of any arm read from a URDF come from here.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

namespace surfcap {

struct RevoluteJoint {
  /// The joint's frame at joint angle 0, in the previous link's frame (the base frame for joint 1), m.
  Eigen::Isometry3d parent_from_joint = Eigen::Isometry3d::Identity();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< Unit rotation axis in the joint's own frame.
};

struct JointChain {
  std::array<RevoluteJoint, 6> joints;
  /// The flange frame (REP-199 `tool0`: z out of the flange face) in the last link's frame, m.
  Eigen::Isometry3d link6_from_flange = Eigen::Isometry3d::Identity();
};

/// What one evaluation of the chain gives, in base axes.
struct ChainFrames {
  std::array<Eigen::Vector3d, 6> axis_in_base;   ///< Unit axis of joint i.
  std::array<Eigen::Vector3d, 6> point_in_base;  ///< A point on that axis (the joint frame's origin), m.
  Eigen::Isometry3d base_from_flange;
};

/// @param[in] q  joint angles q1..q6, rad (no limits applied).
ChainFrames EvaluateChain(const JointChain& chain, const Eigen::Matrix<double, 6, 1>& q);

/// The geometric Jacobian at the point `p_in_base_m` of the last link: column i is
/// [axis_i x (p - point_i); axis_i] (linear m/s and angular rad/s per rad/s, base axes).
Eigen::Matrix<double, 6, 6> JacobianAtPoint(const std::array<Eigen::Vector3d, 6>& axis_in_base,
                                            const std::array<Eigen::Vector3d, 6>& point_in_base,
                                            const Eigen::Vector3d& p_in_base_m);

/// Rotation by `angle` (rad) about the unit vector `axis`, written out (Rodrigues).
Eigen::Matrix3d AxisRotation(const Eigen::Vector3d& axis, double angle);

}  // namespace surfcap
