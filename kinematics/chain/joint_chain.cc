#include "kinematics/chain/joint_chain.h"

#include <cmath>

namespace surfcap {

Eigen::Matrix3d AxisRotation(const Eigen::Vector3d& axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), v = 1 - c;
  const double x = axis.x(), y = axis.y(), z = axis.z();
  Eigen::Matrix3d r;
  r << c + x * x * v, x * y * v - z * s, x * z * v + y * s,  //
      y * x * v + z * s, c + y * y * v, y * z * v - x * s,   //
      z * x * v - y * s, z * y * v + x * s, c + z * z * v;
  return r;
}

Eigen::Matrix<double, 6, 6> JacobianAtPoint(const std::array<Eigen::Vector3d, 6>& axis_in_base,
                                            const std::array<Eigen::Vector3d, 6>& point_in_base,
                                            const Eigen::Vector3d& p_in_base_m) {
  Eigen::Matrix<double, 6, 6> J;
  for (int i = 0; i < 6; ++i) {
    J.block<3, 1>(0, i) = axis_in_base[i].cross(p_in_base_m - point_in_base[i]);
    J.block<3, 1>(3, i) = axis_in_base[i];
  }
  return J;
}

ChainFrames EvaluateChain(const JointChain& chain, const Eigen::Matrix<double, 6, 1>& q) {
  ChainFrames f;
  Eigen::Isometry3d base_from_link = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    const RevoluteJoint& joint = chain.joints[i];
    base_from_link = base_from_link * joint.parent_from_joint;  // the joint frame at angle 0
    f.axis_in_base[i] = base_from_link.linear() * joint.axis;
    f.point_in_base[i] = base_from_link.translation();
    base_from_link.linear() = base_from_link.linear() * AxisRotation(joint.axis, q[i]);
  }
  f.base_from_flange = base_from_link * chain.link6_from_flange;
  return f;
}

}  // namespace surfcap
