#include "kinematics/arms/forward_kinematics.h"

#include <cmath>

namespace surfcap {
namespace {

// Rz(theta) Tz(d) Tx(a) Rx(alpha).
Eigen::Isometry3d DhTransform(double theta, double d, double a, double alpha) {
  const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
  Eigen::Matrix4d m;
  m << ct, -st * ca, st * sa, a * ct,  //
      st, ct * ca, -ct * sa, a * st,   //
      0, sa, ca, d,                    //
      0, 0, 0, 1;
  return Eigen::Isometry3d(m);
}

}  // namespace

LinkFrames ForwardKinematics(const RobotModel& robot, const Joints& q) {
  LinkFrames f;
  if (robot.structure == RobotStructure::kUr) {
    Eigen::Isometry3d base_from_frame = Eigen::Isometry3d::Identity();  // DH frame i
    for (int i = 0; i < 6; ++i) {
      f.axis_in_base[i] = base_from_frame.linear().col(2);
      f.point_in_base[i] = base_from_frame.translation();
      base_from_frame = base_from_frame * DhTransform(q[i], robot.d_m[i], robot.a_m[i], robot.alpha_rad[i]);
    }
    f.base_from_flange = base_from_frame;
  } else {
    const ChainFrames c = EvaluateChain(robot.chain, q);
    f.axis_in_base = c.axis_in_base;
    f.point_in_base = c.point_in_base;
    f.base_from_flange = c.base_from_flange;
  }
  f.base_from_tcp = f.base_from_flange * robot.flange_from_tcp;
  return f;
}

Eigen::Isometry3d TcpPose(const RobotModel& robot, const Joints& q) {
  return ForwardKinematics(robot, q).base_from_tcp;
}

Matrix6d GeometricJacobian(const RobotModel& robot, const Joints& q) {
  return GeometricJacobian(ForwardKinematics(robot, q));
}

Matrix6d GeometricJacobian(const LinkFrames& f) {
  return JacobianAtPoint(f.axis_in_base, f.point_in_base, f.base_from_tcp.translation());
}

}  // namespace surfcap
