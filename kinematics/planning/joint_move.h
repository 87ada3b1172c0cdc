// A rest-to-rest move in joint space along the straight line between two configurations, every
// joint on one time scale so that all start and stop together (what a controller's joint move, a
// UR movej or a KUKA PTP with synchronisation, does): the line's parameter follows a trapezoid (or a
// triangle where the move is too short to reach full speed) under the tightest joint's speed and
// acceleration limit.
#pragma once

#include "kinematics/planning/time_optimal_path.h"

namespace surfcap {

struct JointMove {
  Joints from = Joints::Zero(), to = Joints::Zero();
  double time_s = 0;         ///< 0 for no motion.
  double ramp_s = 0;         ///< Time accelerating (and, at the end, braking).
  double rate_per_s = 0;     ///< The line parameter's top speed (1 = the whole line per second).
  double accel_per_s2 = 0;   ///< Its acceleration.
};

/// The fastest synchronised move from `from` to `to` under `limits` (speed and acceleration per joint).
JointMove PlanJointMove(const Joints& from, const Joints& to, const MotionLimits& limits);

/// Joints, velocities and accelerations of the move at time t (clamped to [0, time_s]).
void SampleJointMove(const JointMove& move, double t_s, Joints& q, Joints& qd, Joints& qdd);

}  // namespace surfcap
