// The feed a robot can hold along a tool path on the surface (the paper's future work: from maps to
// paths). The tool stays normal to the surface (or takes the axis a point gives: a CAM file's) and
// does not spin about its axis: its x axis is carried
// from point to point by the smallest rotation that follows the normal (as J_C# assumes), starting from
// the roll reference at the first point. At each point, on one IK branch throughout:
//   feed_limit = 1 / max_i (|(J_C# t)_i| / w_i)  the largest feed along the path tangent t under the
//                                                joint speed limits w, set by the limiting joint;
//   feed_2norm = 1 / ||J_C# t||                  the paper's figure (joint speeds of 2-norm 1 rad/s).
// Along the path: jumps of the joint trajectory, points outside joint limits, unreachable or singular,
// and the time at the fastest feasible feed profile (each segment at the lower of its ends' feeds,
// capped by the commanded feed; acceleration limits not modelled) and at a constant feed equal to the
// path's minimum.
#pragma once

#include <vector>

#include "kinematics/method/surface_point_kinematics.h"

namespace surfcap {

struct PathFeedOptions {
  PointKinematicsOptions point;      ///< Roll reference (the first point's tool x), tool roll, singularity.
  double commanded_feed_m_s = 0;     ///< 0: none (the joint velocities are given at the limit feed).
  double max_joint_step_rad = 0.35;  ///< A larger change of a joint between consecutive points is a jump.
  double near_singular_factor = 2;   ///< sigma_min(J) below this times the threshold: a near pass.
  void Check() const;                ///< Throws std::invalid_argument.
};

/// A path point in base axes: the surface there and whether the path leaves the surface before it
/// (a link between raster lines: not machined, not timed, no tangent across it).
struct PathPointInBase {
  SurfacePointInBase surface;
  bool gap_before = false;
  double commanded_feed_m_s = 0;  ///< This point's commanded feed; 0: PathFeedOptions::commanded_feed_m_s.
  /// A tool axis given for this point (unit, pointing away from the part like the normal: tool z is
  /// its opposite), e.g. a CAM file's; zero: the surface normal. Where given, the tool takes it instead
  /// of the normal, and the point's joint rates per unit feed are the joints' central differences
  /// along the path (q(s) between its neighbours in the run) instead of J_C# t, which assumes the tool
  /// normal to the surface.
  Eigen::Vector3d tool_axis_in_base = Eigen::Vector3d::Zero();
};

struct PathPointFeed {
  PointStatus status = PointStatus::kUnreachable;
  double s_m = 0;                                   ///< Arc length from the first point (links included).
  Eigen::Vector3d tangent_in_base = Eigen::Vector3d::Zero();  ///< Unit path tangent in the tangent plane.
  Joints q = Joints::Zero();
  double sigma_min_J = 0;
  double feed_limit_m_s = 0, feed_2norm_m_s = 0;  ///< 0 where not ok.
  int limiting_joint = -1;                        ///< 0..5; -1 where not ok.
  Joints qdot_rad_s = Joints::Zero();             ///< At min(commanded, limit) feed.
};

enum class PathEventKind { kJointJump, kOutsideJointLimits, kUnreachable, kSingular, kNearSingular };
/// "joint_jump", "outside_joint_limits", "unreachable", "singular", "near_singular".
const char* PathEventName(PathEventKind kind);

struct PathEvent {
  PathEventKind kind;
  int index = 0;     ///< The path point where it happens (the first of a run of points).
  int joint = -1;    ///< 0..5 for a jump (the joint that jumps most).
  double value = 0;  ///< The jump (rad) or sigma_min(J).
};

struct PathFeed {
  std::vector<PathPointFeed> points;
  std::vector<PathEvent> events;
  Branch branch = -1;
  int ok_points = 0, links = 0;
  double length_m = 0;           ///< Machined length (links excluded).
  double min_feed_m_s = 0;       ///< Min over ok points of min(commanded, limit).
  double time_profile_s = 0;     ///< Machined segments with both ends ok, each at its lower end's feed.
  double time_constant_s = 0;    ///< The same length at min_feed_m_s.
  bool feasible = false;         ///< Every point ok and the commanded feed (if any) held everywhere.
};

/// The feed along `path` on `branch` (>= 0). Points are analysed in parallel; the result does not
/// depend on the thread count.
PathFeed AnalyzePathFeed(const RobotModel& robot, const std::vector<PathPointInBase>& path, Branch branch,
                         const PathFeedOptions& options);

/// The branch that reaches most of the path's points (ties: the lowest), -1 if none reaches any.
Branch MostReachedPathBranch(const RobotModel& robot, const std::vector<PathPointInBase>& path,
                             const PointKinematicsOptions& options);

}  // namespace surfcap
