#include "kinematics/planning/joint_move.h"

#include <gtest/gtest.h>

#include <cmath>

namespace surfcap {
namespace {

MotionLimits Limits() {
  MotionLimits l;
  l.max_speed_rad_s << 2, 2, 3, 3, 3, 3;
  l.max_accel_rad_s2 << 4, 4, 8, 8, 8, 8;
  return l;
}

TEST(JointMove, TrapezoidAndTriangleInClosedForm) {
  // Joint 1 alone over 2 rad: 0.5 s ramps to 2 rad/s, 0.5 s at it: 1.5 s.
  const JointMove long_move = PlanJointMove(Joints::Zero(), Joints::Unit(0) * 2, Limits());
  EXPECT_NEAR(long_move.time_s, 2.0 / 2 + 2.0 / 4, 1e-12);
  // 0.25 rad: a triangle, 2 sqrt(0.25 / 4).
  const JointMove short_move = PlanJointMove(Joints::Zero(), Joints::Unit(0) * 0.25, Limits());
  EXPECT_NEAR(short_move.time_s, 2 * std::sqrt(0.25 / 4), 1e-12);
  EXPECT_EQ(PlanJointMove(Joints::Ones(), Joints::Ones(), Limits()).time_s, 0);
}

TEST(JointMove, JointsMoveTogetherWithinTheirLimits) {
  Joints to;
  to << 1.0, -0.5, 2.5, 0.2, -3.0, 0.0;
  const MotionLimits l = Limits();
  const JointMove m = PlanJointMove(Joints::Zero(), to, l);
  // Joint 5 (3 rad at 3 rad/s, 8 rad/s^2) is the slowest: 3/3 + 3/8.
  EXPECT_NEAR(m.time_s, 1.0 + 3.0 / 8, 1e-12);
  Joints q, qd, qdd;
  SampleJointMove(m, m.time_s, q, qd, qdd);
  EXPECT_LT((q - to).norm(), 1e-12);
  EXPECT_LT(qd.norm(), 1e-12);
  const double dt = 1e-3;
  Joints previous_qd = Joints::Zero();
  double worst_speed = 0, worst_accel = 0;
  for (double t = dt; t <= m.time_s; t += dt) {
    SampleJointMove(m, t, q, qd, qdd);
    for (int j = 0; j < 6; ++j) {
      worst_speed = std::max(worst_speed, std::abs(qd[j]) / l.max_speed_rad_s[j]);
      worst_accel = std::max(worst_accel, std::abs(qd[j] - previous_qd[j]) / dt / l.max_accel_rad_s2[j]);
      // Every joint is the same fraction of the way.
      if (to[j] != 0) {
        EXPECT_NEAR(q[j] / to[j], q[4] / to[4], 1e-12);
      }
    }
    previous_qd = qd;
  }
  EXPECT_NEAR(worst_speed, 1, 1e-12);
  EXPECT_LE(worst_accel, 1 + 1e-9);
}

}  // namespace
}  // namespace surfcap
