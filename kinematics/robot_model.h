// Serial 6R robots with the Universal Robots structure, in standard Denavit-Hartenberg form.
//
// Frame i is reached from frame i-1 by Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i); the base frame is DH
// frame 0. UR's ROS descriptions (ur_description) put `base_link` at the same origin rotated by pi
// about z: base_link_from_dh0 = Rz(pi). The flange is DH frame 6; the TCP is flange_from_tcp.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <string>
#include <vector>

namespace surfcap {

struct RobotModel {
  std::string name;
  std::array<double, 6> d_m{};              ///< DH offsets along z, m.
  std::array<double, 6> a_m{};              ///< DH lengths along x, m.
  std::array<double, 6> alpha_rad{};        ///< DH twists, rad.
  std::array<double, 6> max_speed_rad_s{};  ///< Joint speed limits, rad/s.
  std::array<double, 6> lower_limit_rad{};  ///< Joint position limits, rad.
  std::array<double, 6> upper_limit_rad{};
  Eigen::Isometry3d flange_from_tcp = Eigen::Isometry3d::Identity();  ///< Tool centre point, m.

  /// Throws std::invalid_argument if the table is not of the UR type (a1 = d2 = d3 = a4 = a5 = a6 = 0,
  /// alpha = [pi/2, 0, 0, pi/2, -pi/2, 0]), a limit is not positive, or a value is not finite.
  void Check() const;
};

/// Names of the built-in models: ur3, ur5, ur10, ur3e, ur5e, ur10e.
std::vector<std::string> BuiltInRobotNames();

/// A built-in model with UR's published DH table and speed limits, joint limits +-360 deg and the
/// default tool (284.5 mm along flange z, the paper's hammer-peening tool). Throws
/// std::invalid_argument for an unknown name.
RobotModel BuiltInRobot(const std::string& name);

/// The paper's tool: 284.5 mm along the flange z axis.
constexpr double kDefaultToolLength_m = 0.2845;

}  // namespace surfcap
