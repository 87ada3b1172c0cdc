// A ROS joint_limits.yaml, as MoveIt configurations write it:
//   joint_limits:
//     shoulder_pan_joint:
//       has_velocity_limits: true
//       max_velocity: 3.14          (rad/s)
//       has_acceleration_limits: true
//       max_acceleration: 5.0       (rad/s^2)
// A URDF's <limit> carries no acceleration; this file is where ROS users keep it. Read with yaml-cpp
// (anchors and aliases, as some configurations use, resolve).
#pragma once

#include <array>
#include <optional>
#include <string>

namespace surfcap {

struct JointLimitsYaml {
  std::array<double, 6> max_accel_rad_s2{};                ///< Every joint's, > 0.
  std::array<std::optional<double>, 6> max_speed_rad_s;    ///< Where has_velocity_limits is true.
};

/// The limits of the six joints `joint_names` (chain order) from the file's text. A joint's entry is
/// the key equal to its name or the one key ending in "_" + its name (a prefixed configuration, e.g.
/// "ur5_shoulder_pan_joint"). Throws SurfcapError(kExitBadConfig), one line naming `path`: the text is
/// not YAML, has no joint_limits map, a joint has no entry (or two), or no acceleration limit > 0.
JointLimitsYaml ReadJointLimitsYaml(const std::string& path, const std::string& text,
                                    const std::array<std::string, 6>& joint_names);

}  // namespace surfcap
