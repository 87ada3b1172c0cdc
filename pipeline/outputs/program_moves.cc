#include "pipeline/outputs/program_moves.h"

#include <algorithm>
#include <cmath>

#include "kinematics/arms/forward_kinematics.h"

namespace surfcap {
namespace {

// A joint move's peak speed as a share of the limits: the line parameter's top rate times the
// largest joint's travel over its speed limit.
double PeakShare(const JointMove& move, const MotionLimits& limits) {
  double share = 0;
  for (int j = 0; j < 6; ++j)
    share =
        std::max(share, std::abs(move.to[j] - move.from[j]) * move.rate_per_s / limits.max_speed_rad_s[j]);
  return std::clamp(share, 1e-3, 1.0);
}

ProgramMove JointTarget(const RobotModel& robot, const Joints& q, const Eigen::Isometry3d& part_from_base,
                        double share, double time_s) {
  ProgramMove m;
  m.q = q;
  m.part_from_tcp = part_from_base * TcpPose(robot, q);
  m.joint_share = share;
  m.time_s = time_s;
  return m;
}

}  // namespace

std::vector<ProgramMove> ProgramMoves(const RobotModel& robot, const TimedPath& timed,
                                      const Eigen::Isometry3d& base_from_part, double first_share) {
  const Eigen::Isometry3d part_from_base = base_from_part.inverse();
  std::vector<ProgramMove> moves;
  for (size_t r = 0; r < timed.runs.size(); ++r) {
    const MachinedRun& run = timed.runs[r];
    if (r == 0) {
      moves.push_back(JointTarget(robot, run.q.front(), part_from_base, first_share, 0));
    } else {
      for (const JointMove& leg : timed.links[r - 1].legs) {
        if (leg.time_s > 0)
          moves.push_back(
              JointTarget(robot, leg.to, part_from_base, PeakShare(leg, timed.limits), leg.time_s));
      }
    }
    for (size_t k = 1; k < run.q.size(); ++k) {
      ProgramMove m = JointTarget(robot, run.q[k], part_from_base, 0, 0);
      m.linear = true;
      m.time_s = run.timing.t_s[run.timing.point_at[k]] - run.timing.t_s[run.timing.point_at[k - 1]];
      m.speed_m_s = (run.s_m[k] - run.s_m[k - 1]) / std::max(m.time_s, 1e-9);
      m.stop = k + 1 == run.q.size();
      moves.push_back(m);
    }
  }
  return moves;
}

double ProgramTime(const std::vector<ProgramMove>& moves) {
  double total = 0;
  for (size_t i = 1; i < moves.size(); ++i) total += moves[i].time_s;
  return total;
}

}  // namespace surfcap
