// Serial 6R robots of three structures:
//
// - kUr: the Universal Robots structure in standard Denavit-Hartenberg form. Frame i is reached from
//   frame i-1 by Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i); the base frame is DH frame 0. UR's ROS
//   descriptions (ur_description) put `base_link` at the same origin rotated by pi about z:
//   base_link_from_dh0 = Rz(pi). The flange is DH frame 6.
// - kOpw: industrial arms with an ortho-parallel base and a spherical wrist (opw_kinematics.h). The
//   base frame is the ROS-Industrial `base_link` (on the floor, z up along joint 1, x forward at
//   q1 = 0); the flange is REP-199's `tool0` (z out of the flange face).
// - kGeneral: any other chain of six revolute joints (joint_chain.h), e.g. from a URDF; numerical IK
//   (numerical_inverse_kinematics.h). A URDF arm's base is the URDF's base link, its flange the tip link.
//
// The TCP is flange_from_tcp in every case.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

#include "kinematics/chain/joint_chain.h"
#include "kinematics/chain/opw_kinematics.h"

namespace surfcap {

enum class RobotStructure {
  kUr,       ///< UR-type DH table (d_m, a_m, alpha_rad); closed-form IK.
  kOpw,      ///< OPW geometry (opw); forward kinematics from `chain`, closed-form IK from `opw`.
  kGeneral,  ///< Any 6R chain (`chain`); numerical IK.
};
/// "ur", "opw", "general".
const char* RobotStructureName(RobotStructure s);

struct RobotModel {
  std::string name;
  RobotStructure structure = RobotStructure::kUr;
  std::array<double, 6> d_m{};              ///< kUr: DH offsets along z, m.
  std::array<double, 6> a_m{};              ///< kUr: DH lengths along x, m.
  std::array<double, 6> alpha_rad{};        ///< kUr: DH twists, rad.
  OpwGeometry opw;                          ///< kOpw: the closed form's parameters.
  JointChain chain;                         ///< kOpw, kGeneral: what forward kinematics evaluates.
  std::array<double, 6> max_speed_rad_s{};  ///< Joint speed limits, rad/s.
  /// Joint acceleration limits, rad/s^2; all 0: not known. No built-in arm's manufacturer publishes
  /// them (UR's arms are limited by torque, the industrial arms by their controllers' dynamic models),
  /// so a timed path needs them from the user (--joint-accel, the config, a joint_limits file).
  std::array<double, 6> max_accel_rad_s2{};
  /// The joints' names as the arm's ROS description has them (UR: shoulder_pan_joint ... wrist_3_joint;
  /// ROS-Industrial ABB: joint_1 ... joint_6; KUKA: joint_a1 ... joint_a6; a URDF arm: its own), for
  /// joint_limits files and trajectories.
  std::array<std::string, 6> joint_names{"joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6"};
  std::array<double, 6> lower_limit_rad{};  ///< Joint position limits, rad.
  std::array<double, 6> upper_limit_rad{};
  Eigen::Isometry3d flange_from_tcp = Eigen::Isometry3d::Identity();  ///< Tool centre point, m.

  /// True when every joint has an acceleration limit.
  bool HasAccelLimits() const;

  /// Throws std::invalid_argument if a limit is not positive (acceleration limits: all 0 or all > 0), a value is not finite, or the structure's
  /// own description is inconsistent: kUr needs the UR table (a1 = d2 = d3 = a4 = a5 = a6 = 0,
  /// alpha = [pi/2, 0, 0, pi/2, -pi/2, 0]); kOpw needs c2 > 0, a2^2 + c3^2 > 0, signs of +-1 and the
  /// chain to agree with OpwChain(opw) (to 1e-9 m at 16 joint vectors); kGeneral needs unit axes.
  void Check() const;
};

/// Names of the built-in models: ur3, ur5, ur10, ur3e, ur5e, ur10e, then the OPW arms
/// irb2400_10, irb6700_235_265, kr6_r700_sixx, kr120_r2500_pro.
std::vector<std::string> BuiltInRobotNames();

/// A built-in model with its manufacturer's published geometry, joint speed limits and (OPW arms)
/// joint position limits, UR arms +-360 deg; with the default tool (284.5 mm along flange z, the
/// paper's hammer-peening tool). Throws std::invalid_argument for an unknown name.
RobotModel BuiltInRobot(const std::string& name);

/// Where a built-in model's numbers come from (one line, for --list and the README).
std::string BuiltInRobotSource(const std::string& name);

/// An arm from its joint chain and limits (rad, rad/s), with the default tool: kOpw with the detected
/// geometry (opw_detection.h) where the chain is an OPW arm, else kGeneral.
RobotModel ChainRobot(const std::string& name, const JointChain& chain,
                      const std::array<double, 6>& lower_rad, const std::array<double, 6>& upper_rad,
                      const std::array<double, 6>& speed_rad_s);

/// An OPW arm with the given geometry and limits (deg, deg/s) and the default tool.
RobotModel OpwRobot(const std::string& name, const OpwGeometry& geometry,
                    const std::array<double, 6>& lower_deg, const std::array<double, 6>& upper_deg,
                    const std::array<double, 6>& speed_deg_s);

/// The paper's tool: 284.5 mm along the flange z axis.
constexpr double kDefaultToolLength_m = 0.2845;

}  // namespace surfcap
