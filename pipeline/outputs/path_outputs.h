// What `surfcap path` writes about one path: NAME_path.csv (one row per point, fixed column names),
// NAME_path.ply (the path as a ribbon on the surface coloured by the feasible feed), NAME_path_feed
// picture (feed against arc length, the limiting joint by colour, the commanded feed) and
// NAME_directions.ply (the direction of the largest feasible feed at evenly spaced points).
#pragma once

#include <string>
#include <vector>

#include "geometry/paths/surface_path.h"
#include "kinematics/planning/path_feed.h"
#include "kinematics/planning/timed_path.h"
#include "kinematics/arms/robot_model.h"
#include "pipeline/io/ply_writer.h"
#include "pipeline/outputs/figure.h"

namespace surfcap {

/// The table: index, s_mm, status, px, py, pz (TCP, base frame, m), tx, ty, tz (unit tangent, base),
/// q1..q6 (rad), branch, feed_limit_m_s, feed_2norm_m_s, limiting_joint (1-6, empty where not ok),
/// qdot1..qdot6 (rad/s at the lower of the commanded and the limit feed), commanded_feed_m_s (empty:
/// none), feasible (1: the commanded feed is held here), sigma_min_J, link (1: the path leaves the
/// surface before this point); with a timing also t_s (from the path's start; empty where not
/// machined) and feed_timed_m_s (the feed there under the acceleration limits).
std::string PathTable(const std::vector<PathPointInBase>& path, const PathFeed& feed, const RobotModel& robot,
                      double commanded_feed_m_s, const TimedPath* timed);

/// What binds, as the summary and the trajectory name it: joint_speed_3, joint_accel_2, joint_decel_5,
/// feed, tcp_accel, rest.
std::string ActiveLimitLabel(ActiveLimit limit, int joint);

/// NAME_trajectory.csv: t_s, s_mm, segment (machining or link), q1..q6 (rad), qd1..qd6 (rad/s),
/// qdd1..qdd6 (rad/s^2), px, py, pz (TCP, base frame, m), feed_m_s (machining: along the path; link:
/// the TCP's speed), active (ActiveLimitLabel; link on a link).
std::string TrajectoryTable(const std::vector<TrajectorySample>& samples);

/// The timed feed against time, machining coloured by what binds, links grey.
LinePlotFigure PathTimePlot(const std::vector<TrajectorySample>& samples, const std::string& title);

/// The path in the part frame (positions in the unit of `metres_per_unit`) as a ribbon of `width_m`
/// lifted by `lift_m` along the normal, each segment coloured by the lower of its ends' feeds over
/// [range]; grey where an end is not ok; links left out.
PlyMesh PathRibbon(const std::vector<PathPoint>& points, const PathSurface& surface, const PathFeed& feed,
                   double metres_per_unit, double width_m, double lift_m, const std::array<double, 2>& range);

/// Feed against arc length: the feed limit coloured by the limiting joint, the 2-norm figure, the
/// commanded feed; links and points not ok leave gaps.
LinePlotFigure PathFeedPlot(const PathFeed& feed, const std::vector<PathPointInBase>& path,
                            const std::string& title, double commanded_feed_m_s, const TimedPath* timed);

/// The six colours of joints 1-6 in the plot.
Rgba JointColour(int joint);

}  // namespace surfcap
