#include "kinematics/arms/workspace_reach.h"

#include <algorithm>
#include <cmath>

#include "kinematics/arms/forward_kinematics.h"

namespace surfcap {
namespace {

// The joint angle at step i of n across joint j's limits (at most one turn: beyond it repeats).
double Across(const RobotModel& robot, int j, int i, int n) {
  const double lo = robot.lower_limit_rad[j];
  const double hi = std::min(robot.upper_limit_rad[j], lo + 2 * M_PI);
  return lo + (hi - lo) * i / (n - 1);
}

}  // namespace

double MaxTcpReach(const RobotModel& robot) {
  constexpr int kSteps = 17;
  Joints q = Joints::Zero(), best_q = q;
  double best = 0;
  for (int a = 0; a < kSteps; ++a) {
    q[1] = Across(robot, 1, a, kSteps);
    for (int b = 0; b < kSteps; ++b) {
      q[2] = Across(robot, 2, b, kSteps);
      for (int c = 0; c < kSteps; ++c) {
        q[3] = Across(robot, 3, c, kSteps);
        for (int d = 0; d < kSteps; ++d) {
          q[4] = Across(robot, 4, d, kSteps);
          for (int e = 0; e < 5; ++e) {
            q[5] = Across(robot, 5, e, 5);
            const double r = TcpPose(robot, q).translation().norm();
            if (r > best) {
              best = r;
              best_q = q;
            }
          }
        }
      }
    }
  }
  // Coordinate refinement around the best sample, halving the step (within the limits).
  double step = 2 * M_PI / (kSteps - 1);
  for (int round = 0; round < 30; ++round, step *= 0.5) {
    for (int j = 1; j < 6; ++j) {
      for (double s : {-step, step}) {
        Joints t = best_q;
        t[j] = std::clamp(t[j] + s, robot.lower_limit_rad[j], robot.upper_limit_rad[j]);
        const double r = TcpPose(robot, t).translation().norm();
        if (r > best) {
          best = r;
          best_q = t;
        }
      }
    }
  }
  return best;
}

ReachReport ReportReach(const RobotModel& robot, const std::vector<Eigen::Vector3d>& points_in_base_m) {
  ReachReport report;
  report.reach_m = MaxTcpReach(robot);
  report.nearest_m = 1e300;
  for (const Eigen::Vector3d& p : points_in_base_m) {
    report.nearest_m = std::min(report.nearest_m, p.norm());
    report.farthest_m = std::max(report.farthest_m, p.norm());
  }
  if (points_in_base_m.empty()) report.nearest_m = 0;
  return report;
}

}  // namespace surfcap
