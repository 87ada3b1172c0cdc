// The tool's roll about its own axis that lets the robot feed fastest at one surface point (`surfcap
// analyze --roll best`): the roll maximising feed_min, the feed safe in every tangent direction under the
// joint speed limits. The tool is symmetric about its axis (peening, polishing, milling), so the roll is
// free; RoboDK sweeps it in 20 deg steps, here a sweep is refined. It matters only for a TCP off the
// flange axis (or joint 6's limits): with the tool along the flange z axis, rolling it turns joint 6 alone,
// J and J_C# do not change, and every roll gives the same feed (the roll then stays 0).
//
// Sweep the roll over a full turn in `sweep_step_deg` steps (0 among them: the fixed roll reference),
// then refine the best sample by golden-section search over one step either side (unimodal there at
// this step, as the sweep's samples show on WP1/WP2). Ties keep the roll nearer 0.
#pragma once

#include "kinematics/method/surface_point_kinematics.h"

namespace surfcap {

struct BestRollOptions {
  double sweep_step_deg = 15;  ///< 24 samples over the turn.
  int refine_iterations = 16;  ///< Golden-section steps: the bracket shrinks to 0.618^16 ~ 5e-4 of 30 deg.
  void Check() const;
};

struct BestRoll {
  PointKinematics kinematics;  ///< At the best roll (status not ok: no roll reaches the point ok).
  double tool_roll_rad = 0;    ///< The best roll about the tool axis, in (-pi, pi].
  PointKinematics fixed;       ///< At roll 0 (options.tool_roll_rad ignored): the reference.
};

/// `options.tool_roll_rad` is ignored (the roll is what is chosen).
BestRoll AnalyzeSurfacePointAtBestRoll(const RobotModel& robot, const SurfacePointInBase& point,
                                       Branch branch, const PointKinematicsOptions& options,
                                       const BestRollOptions& roll = {});

}  // namespace surfcap
