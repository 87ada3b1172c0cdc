// Forward kinematics and the geometric Jacobian of a RobotModel: standard DH for UR arms, the joint
// chain for the others.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "kinematics/arms/robot_model.h"

namespace surfcap {

using Joints = Eigen::Matrix<double, 6, 1>;  ///< Joint angles q1..q6, rad.
using Matrix6d = Eigen::Matrix<double, 6, 6>;

struct LinkFrames {
  std::array<Eigen::Vector3d, 6> axis_in_base;   ///< Unit axis of joint i+1 (UR: z of DH frame i).
  std::array<Eigen::Vector3d, 6> point_in_base;  ///< A point on that axis (UR: DH frame i's origin), m.
  Eigen::Isometry3d base_from_flange;            ///< m.
  Eigen::Isometry3d base_from_tcp;               ///< Flange composed with the tool, m.
};

/// Every joint axis, the flange and the TCP at joint angles q.
LinkFrames ForwardKinematics(const RobotModel& robot, const Joints& q);

/// base_from_tcp only.
Eigen::Isometry3d TcpPose(const RobotModel& robot, const Joints& q);

/// Geometric Jacobian at the TCP, 6x6: rows [J_T; J_R] map qdot (rad/s) to the TCP's linear
/// velocity (m/s, rows 0-2) and angular velocity (rad/s, rows 3-5), both in base axes.
Matrix6d GeometricJacobian(const RobotModel& robot, const Joints& q);
/// The same from frames already computed (no second forward kinematics).
Matrix6d GeometricJacobian(const LinkFrames& frames);

}  // namespace surfcap
