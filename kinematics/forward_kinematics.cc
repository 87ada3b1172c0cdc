#include "kinematics/forward_kinematics.h"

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
  f.base_from_frame[0] = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 6; ++i) {
    f.base_from_frame[i + 1] =
        f.base_from_frame[i] * DhTransform(q[i], robot.d_m[i], robot.a_m[i], robot.alpha_rad[i]);
  }
  f.base_from_tcp = f.base_from_frame[6] * robot.flange_from_tcp;
  return f;
}

Eigen::Isometry3d TcpPose(const RobotModel& robot, const Joints& q) {
  return ForwardKinematics(robot, q).base_from_tcp;
}

Matrix6d GeometricJacobian(const RobotModel& robot, const Joints& q) {
  return GeometricJacobian(ForwardKinematics(robot, q));
}

Matrix6d GeometricJacobian(const LinkFrames& f) {
  const Eigen::Vector3d p = f.base_from_tcp.translation();
  Matrix6d J;
  for (int i = 0; i < 6; ++i) {
    const Eigen::Vector3d z = f.base_from_frame[i].linear().col(2);  // axis of joint i+1
    const Eigen::Vector3d o = f.base_from_frame[i].translation();
    J.block<3, 1>(0, i) = z.cross(p - o);
    J.block<3, 1>(3, i) = z;
  }
  return J;
}

}  // namespace surfcap
