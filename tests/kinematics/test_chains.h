// Joint chains for the kinematics tests, written independently of the models they check: the
// manufacturers' ROS-Industrial URDFs of the built-in OPW arms (from their joint origins and axes, not
// from the OPW parameters), and the UR5's DH table as a chain (an arm without a spherical wrist).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "kinematics/chain/joint_chain.h"
#include "kinematics/arms/robot_model.h"

namespace surfcap::test {

struct UrdfJoint {
  double x, y, z;  ///< origin xyz in the parent link, m (every rpy is 0 in these URDFs)
  double ax, ay, az;
};

// base_link -> tool0 as the URDF writes it; tool0 = (last fixed origin) * Ry(90 deg) (REP-199, z out of
// the flange face).
inline JointChain UrdfChain(const std::array<UrdfJoint, 6>& joints, double flange_x) {
  JointChain c;
  for (int i = 0; i < 6; ++i) {
    c.joints[i].parent_from_joint =
        Eigen::Translation3d(joints[i].x, joints[i].y, joints[i].z) * Eigen::Isometry3d::Identity();
    c.joints[i].axis = Eigen::Vector3d(joints[i].ax, joints[i].ay, joints[i].az);
  }
  c.link6_from_flange =
      Eigen::Translation3d(flange_x, 0, 0) * Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY());
  return c;
}

struct UrdfCase {
  const char* model;
  JointChain chain;
};

// From abb_irb2400_support/urdf/irb2400_macro.xacro, abb_irb6700_support/urdf/irb6700_235_265_macro.xacro,
// kuka_kr6_support/urdf/kr6r700sixx_macro.xacro, kuka_kr120_support/urdf/kr120r2500pro_macro.xacro.
// (The older IRB 2400 macro puts tool0 on link_6 with x out of the flange; REP-199's tool0, used here
// as for the others, turns it by 90 deg about y.)
inline std::vector<UrdfCase> UrdfCases() {
  return {
      {"irb2400_10", UrdfChain({{{0, 0, 0, 0, 0, 1},
                                 {0.1, 0, 0.615, 0, 1, 0},
                                 {0, 0, 0.705, 0, 1, 0},
                                 {0.258, 0, 0.135, 1, 0, 0},
                                 {0.497, 0, 0, 0, 1, 0},
                                 {0.085, 0, 0, 1, 0, 0}}},
                               0)},
      {"irb6700_235_265", UrdfChain({{{0, 0, 0.288, 0, 0, 1},
                                      {0.32, 0, 0.492, 0, 1, 0},
                                      {0, 0, 1.135, 0, 1, 0},
                                      {0, 0, 0.2, 1, 0, 0},
                                      {1.1825, 0, 0, 0, 1, 0},
                                      {0.165, 0, 0, 1, 0, 0}}},
                                    0.035)},
      {"kr6_r700_sixx", UrdfChain({{{0, 0, 0.4, 0, 0, -1},
                                    {0.025, 0, 0, 0, 1, 0},
                                    {0.315, 0, 0, 0, 1, 0},
                                    {0, 0, 0.035, -1, 0, 0},
                                    {0.365, 0, 0, 0, 1, 0},
                                    {0.080, 0, 0, -1, 0, 0}}},
                                  0)},
      {"kr120_r2500_pro", UrdfChain({{{0, 0, 0.675, 0, 0, -1},
                                      {0.35, 0, 0, 0, 1, 0},
                                      {1.150, 0, 0, 0, 1, 0},
                                      {1.0, 0, -0.041, -1, 0, 0},
                                      {0, 0, 0, 0, 1, 0},
                                      {0, 0, 0, -1, 0, 0}}},
                                    0.215)},
  };
}

// The DH table of a UR model as a chain: joint i+1 turns about z of DH frame i, reached from frame i-1 by
// the fixed part Tz(d) Tx(a) Rx(alpha) of the previous row.
inline JointChain DhChain(const RobotModel& ur) {
  JointChain c;
  auto fixed = [&](int i) {
    return Eigen::Isometry3d(Eigen::Translation3d(0, 0, ur.d_m[i]) * Eigen::Translation3d(ur.a_m[i], 0, 0) *
                             Eigen::AngleAxisd(ur.alpha_rad[i], Eigen::Vector3d::UnitX()));
  };
  for (int i = 0; i < 6; ++i) {
    c.joints[i].parent_from_joint = i == 0 ? Eigen::Isometry3d::Identity() : fixed(i - 1);
    c.joints[i].axis = Eigen::Vector3d::UnitZ();
  }
  c.link6_from_flange = fixed(5);
  return c;
}

}  // namespace surfcap::test
