// surfcap path: the feed a robot can hold along a tool path on the part (a CSV file, or a zig-zag
// raster at an angle or at the best of 12), after the main job's full analysis (whose maps are the
// layers the path is seen on in MeshLab).
//
// Outputs (besides the analyze outputs, NAME_*):
//   NAME_path.csv           one row per path point (pipeline/outputs/path_outputs.h)
//   NAME_path.ply           the path as a ribbon coloured by the feed it can hold
//   NAME_path_feed.png      feed against arc length, the limiting joint by colour (or .svg, .pdf)
//   NAME_directions.ply     the direction of the largest feasible feed at evenly spaced points
//   NAME_path_summary.json  totals, events, the cycle time, and for --raster best the time per angle
//   NAME_trajectory.csv     the timed trajectory every --period s (where acceleration limits are known)
//   NAME_path_time.png      the timed feed against time (idem)
//   NAME_collisions.ply     where the arm or tool touches the part or its table (only where it does)
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "geometry/paths/surface_path.h"
#include "kinematics/planning/path_feed.h"
#include "kinematics/planning/timed_path.h"
#include "pipeline/job/analysis_job.h"
#include "pipeline/job/path_collisions_job.h"

namespace surfcap {

struct PathJobOptions {
  std::string path_file;                ///< --path: a CSV (pipeline/io/path_csv.h); else a raster.
  std::optional<double> raster_angle_deg;  ///< --raster ANGLE; absent with a file or --raster best.
  double step_m = 0.01;                 ///< --step: between raster lines.
  /// --chord-tolerance: raster points are inserted on the surface where a chord between two would
  /// stray more than this from it (their spacing along a line is at most the surface's); G-code arcs
  /// are sampled so that their chords stay this close to the arc. 0: neither (the spacing alone).
  double chord_tolerance_m = 1e-5;
  double commanded_feed_m_s = 0;        ///< --feed (the file's feed_mm_s column overrides it per point).
  SnapOptions snap;                     ///< How far a file's point may be from the analysed surface.
  PathFeedOptions feed;                 ///< Jump threshold (its point options come from the job).
  /// --joint-accel: rad/s^2 per joint, over the robot's own (none for the built-in arms).
  std::optional<Joints> joint_accel_rad_s2;
  std::string joint_limits_file;        ///< --joint-limits: a ROS joint_limits.yaml (under --joint-accel).
  TimedPathOptions timing;              ///< --clearance, --tcp-accel (the commanded feed is set from above).
  double period_s = 0.008;              ///< --period: the trajectory's sampling period, s.
  std::string programs;                 ///< --program: formats (robot_programs.h); "" none.
  /// --max-moves: KRL and RAPID files hold at most this many motions; more are split into files
  /// called in turn (5,000: a common post-processor default, well within KRC4 and IRC5 memory).
  int max_program_moves = 5000;
  /// --ur-motion movel: the URScript as movel per machined point (ur_move_program.h) instead of
  /// servoj every --period.
  bool ur_movel = false;
  /// --tool-axis file: the tool takes the path file's axes (APT CL GOTO's i, j, k) instead of the
  /// surface normal; its feeds come from the joints' steps along the path (path_feed.h).
  bool tool_axis_from_file = false;
  /// The timed trajectory checked for collisions (path_collisions_job.h): --no-collision-check,
  /// --allow-collisions, --tool-radius, --tool-free-tip.
  CollisionCheckOptions collisions;
};

struct RasterAngle {
  double angle_deg = 0;
  int points = 0, ok_points = 0;
  double time_profile_s = 0, length_m = 0;
  double cycle_time_s = -1;  ///< Timed under acceleration limits; -1: not timed.
};

/// APT CL data's tool axes against the surface normals surfcap holds the tool along (its method's
/// premise): the angle between them over the points where the file gives one, deg.
struct ToolAxisDeviation {
  int points = 0;
  double median_deg = 0, p95_deg = 0, max_deg = 0;
};

struct PathJobResult {
  PathFeed feed;                    ///< Of the path written (for --raster best: the fastest angle's).
  std::optional<TimedPath> timed;   ///< Its timing, where the robot has acceleration limits.
  std::string untimed_reason;       ///< Why it is not timed.
  std::optional<double> angle_deg;  ///< The raster's angle.
  std::vector<RasterAngle> angles;  ///< --raster best: every angle tried.
  PathCollisionReport collisions;   ///< The timed trajectory's collision check.
  std::optional<ToolAxisDeviation> file_tool_axes;  ///< Where the path file gives tool axes.
  /// A collision remains and --allow-collisions was not given: the --program files were not written.
  bool programs_withheld = false;
  JobResult analysis;
  std::vector<std::string> files;
};

/// Throws SurfcapError: kExitBadInput for a bad path file (naming the line), kExitUsage for bad options.
PathJobResult RunPathJob(const JobOptions& job, const PathJobOptions& path);

}  // namespace surfcap
