// The report of `surfcap robot`: one pose of one robot, as text or JSON (the JSON names are stable:
// tcp, jacobian, singular_values, solutions[{branch, q, status}], and with a surface point
// jc, ellipse, capability).
#pragma once

#include <optional>
#include <string>

#include "kinematics/method/surface_point_kinematics.h"

namespace surfcap {

struct RobotQuery {
  RobotModel robot;
  std::optional<Joints> joints;                    ///< Either joints...
  std::optional<Eigen::Isometry3d> base_from_tcp;  ///< ...or a TCP pose.
  /// A surface point: position, outward normal, k1, k2 (1/m), d1 (base axes). The tool pose is then
  /// the one at that point (z = -n), and J_C#, the ellipse and the capability figures are reported.
  struct Surface {
    Eigen::Vector3d position_m, normal, d1;
    double k1_per_m = 0, k2_per_m = 0;
  };
  std::optional<Surface> surface;
  Branch branch = -1;  ///< For the surface point: the branch to use (-1: best).
  PointKinematicsOptions point;
};

/// Runs the query; throws std::invalid_argument on inconsistent input (e.g. d1 parallel to n).
std::string RobotReport(const RobotQuery& query, bool json);

}  // namespace surfcap
