// How far an arm reaches: what a user whose part is out of reach needs to hear (issue 15, first
// contact: "1475 unreachable" and nothing else).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "kinematics/arms/robot_model.h"

namespace surfcap {

/// The largest distance from the base origin to the TCP over the joint limits, m: sampled on a grid
/// of q2..q6 (q1 turns about the base z axis and cannot change it), then refined around the best
/// sample by halving coordinate steps. Checked against the UR5's published reach in the tests.
double MaxTcpReach(const RobotModel& robot);

/// Where a set of points (base frame, m) lies against that reach.
struct ReachReport {
  double nearest_m = 0, farthest_m = 0;  ///< Distances of the points from the base origin.
  double reach_m = 0;                    ///< MaxTcpReach.
  /// How far the part must come closer for its nearest point to be within reach (0 if it is).
  double move_closer_m() const { return nearest_m > reach_m ? nearest_m - reach_m : 0; }
};
ReachReport ReportReach(const RobotModel& robot, const std::vector<Eigen::Vector3d>& points_in_base_m);

}  // namespace surfcap
