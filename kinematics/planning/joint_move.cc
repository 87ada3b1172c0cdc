#include "kinematics/planning/joint_move.h"

#include <algorithm>
#include <cmath>

namespace surfcap {

JointMove PlanJointMove(const Joints& from, const Joints& to, const MotionLimits& limits) {
  limits.Check();
  JointMove m;
  m.from = from;
  m.to = to;
  const Joints delta = (to - from).cwiseAbs();
  if (!(delta.maxCoeff() > 0)) return m;
  // The line parameter lambda in [0, 1]: joint j moves delta_j lambda.
  double rate = 1e300, accel = 1e300;
  for (int j = 0; j < 6; ++j) {
    if (!(delta[j] > 0)) continue;
    rate = std::min(rate, limits.max_speed_rad_s[j] / delta[j]);
    accel = std::min(accel, limits.max_accel_rad_s2[j] / delta[j]);
  }
  if (rate * rate / accel >= 1) {  // a triangle: full speed is never reached
    m.ramp_s = std::sqrt(1 / accel);
    m.rate_per_s = accel * m.ramp_s;
    m.time_s = 2 * m.ramp_s;
  } else {
    m.ramp_s = rate / accel;
    m.rate_per_s = rate;
    m.time_s = 1 / rate + rate / accel;
  }
  m.accel_per_s2 = accel;
  return m;
}

void SampleJointMove(const JointMove& m, double t_s, Joints& q, Joints& qd, Joints& qdd) {
  const double t = std::clamp(t_s, 0.0, m.time_s);
  double lambda = 0, rate = 0, accel = 0;
  if (m.time_s > 0) {
    const double a = m.accel_per_s2;
    if (t < m.ramp_s) {
      lambda = 0.5 * a * t * t, rate = a * t, accel = a;
    } else if (t <= m.time_s - m.ramp_s) {
      lambda = 0.5 * a * m.ramp_s * m.ramp_s + m.rate_per_s * (t - m.ramp_s), rate = m.rate_per_s;
    } else {
      const double left = m.time_s - t;
      lambda = 1 - 0.5 * a * left * left, rate = a * left, accel = -a;
    }
  }
  const Joints delta = m.to - m.from;
  q = m.from + delta * std::clamp(lambda, 0.0, 1.0);
  qd = delta * rate;
  qdd = delta * accel;
}

}  // namespace surfcap
