// The fastest traversal of a machined run of a tool path under joint speed and joint acceleration
// limits, a TCP speed cap (the commanded feed) and an optional TCP acceleration cap, from rest to
// rest: time-optimal path parameterisation by reachability analysis (Pham and Pham, "A New Approach
// to Time-Optimal Path Parameterization Based on Reachability Analysis", IEEE T-RO 2018).
//
// The path coordinate s is the TCP's arc length (m), so sdot is the feed (m/s). With x = sdot^2 and
// u = sddot, the joint velocities are q'(s) sdot and the accelerations q'(s) u + q''(s) x: speed
// limits bound x, acceleration limits are linear in (x, u), and over a grid segment of length d with
// u constant, x(s + d) = x(s) + 2 u d. A backward pass gives each grid point's controllable interval
// [0, x_max] (the speeds from which the rest of the run can still stop at its end within the
// limits), each a two-variable linear programme solved in closed form; a forward pass from rest takes
// the largest u that stays controllable. q' and q'' are those of the natural cubic spline through the
// grid's joints, which is also the curve the samples follow; the acceleration limits are imposed at
// each segment's start, quarters and end. A segment whose ends are both held near rest (a sharp turn
// of the joints in s between two points), where a constant sddot would crawl, is halved on the same
// spline until the speed can rise inside it: the timing grid is the points given plus those.
#pragma once

#include <string>
#include <vector>

#include "kinematics/arms/forward_kinematics.h"

namespace surfcap {

struct MotionLimits {
  Joints max_speed_rad_s = Joints::Zero();   ///< Per joint, > 0.
  Joints max_accel_rad_s2 = Joints::Zero();  ///< Per joint, > 0.
  double max_tcp_accel_m_s2 = 0;             ///< Along the path; 0: none.
  void Check() const;                        ///< Throws std::invalid_argument.
};

/// What limits the motion at a grid point.
enum class ActiveLimit { kJointSpeed, kJointAccel, kJointDecel, kFeed, kTcpAccel, kRest };
/// "joint_speed", "joint_accel", "joint_decel", "feed", "tcp_accel", "rest".
const char* ActiveLimitName(ActiveLimit limit);

/// Per grid point below: the timing grid, the points given and any inserted between them.
struct TimedRun {
  std::vector<double> s_m;         ///< The timing grid's arc length.
  std::vector<Joints> q;           ///< The spline's joints there.
  std::vector<int> point_at;       ///< Each given point's index in the grid.
  std::vector<double> speed_m_s;   ///< sdot per grid point: 0 at both ends.
  std::vector<double> accel_m_s2;  ///< sddot per segment (one fewer).
  std::vector<double> t_s;         ///< Time at each grid point from the run's start.
  std::vector<ActiveLimit> active;  ///< Per grid point: what binds on the segment it starts (kRest: the end).
  std::vector<int> active_joint;    ///< Per grid point: 0..5 for a joint limit, else -1.
  std::vector<Joints> dq_ds, d2q_ds2;  ///< q'(s) (rad/m) and q''(s) (rad/m^2) per grid point.
  double time_s = 0;
  bool feasible = true;  ///< False where no positive speed is controllable (a zero-speed point inside).
};

/// The time-optimal timing of one run: grid s_m (strictly increasing, >= 2 points), joints q per point,
/// speed_cap_m_s per point (the commanded feed; <= 0: none). Throws std::invalid_argument on bad input.
TimedRun TimeOptimalRun(const std::vector<double>& s_m, const std::vector<Joints>& q,
                        const std::vector<double>& speed_cap_m_s, const MotionLimits& limits);

/// One sample of a timed run at time t: position along the path, joints and their derivatives
/// (the cubic spline in s through the grid's joints).
struct RunSample {
  double s_m = 0, speed_m_s = 0, accel_m_s2 = 0;
  Joints q = Joints::Zero(), qd = Joints::Zero(), qdd = Joints::Zero();
  int segment = 0;                          ///< The timing grid's segment the sample lies on.
  ActiveLimit active = ActiveLimit::kRest;  ///< What binds on that segment.
  int active_joint = -1;
};

/// The run at time t_s (clamped to [0, time_s]).
RunSample SampleRun(const TimedRun& run, double t_s);

}  // namespace surfcap
