// surfcap path: the feed the robot can hold along a tool path on the part, and the raster direction
// that machines it fastest.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pipeline/job/config.h"
#include "pipeline/job/path_job.h"
#include "tools/commands/commands.h"
#include "tools/commands/flags.h"

namespace surfcap::commands {
namespace {

class PathCommand : public Command {
 public:
  void Register(CLI::App& app) override {
    app_ = app.add_subcommand(
        "path",
        "The feed the robot can hold along a tool path on the part under its joint speed limits, with the\n"
        "tool normal to the surface: --path FILE.csv (x,y,z in the part frame and the input's unit, optional\n"
        "feed_mm_s) or a zig-zag --raster ANGLE|best --step MM over the analysed surface. Per point: the\n"
        "feed limit along the path tangent, the paper's 2-norm figure, the limiting joint and the joint\n"
        "speeds; along the path: joint jumps, points out of reach, outside limits or near singularities,\n"
        "and the path's time. With joint acceleration limits (--joint-accel; no built-in arm has\n"
        "published ones) the path is timed as a robot runs it: each machined run time-optimally from\n"
        "rest to rest, the links between runs as retract, joint move, approach; the summary gives the\n"
        "cycle, machining and link times beside the velocity-only one. Writes NAME_path.csv,\n"
        "NAME_path.ply, NAME_path_feed.png, NAME_directions.ply, NAME_path_summary.json (and, timed,\n"
        "NAME_trajectory.csv and NAME_path_time.png) and the analyze outputs");
    AddSurfaceFlags(app_, job_, surface_flags_);
    AddRobotFlags(app_, job_, robot_flags_);
    app_->add_option(
        "--path", path_.path_file,
        "Tool path: a CSV (header naming x, y, z and optionally feed_mm_s, the input's unit), G-code\n"
        "(.nc .ngc .gcode .tap: G0 links, G1, G2/G3 arcs, F, G17-G19, G20/G21, G90/G91) or APT CL\n"
        "data (.cls .apt: GOTO, RAPID, FEDRAT, UNITS), in the part frame; the CAM files' own unit. The\n"
        "tool is held normal to the surface; GOTO's tool axes (i, j, k) are compared with the normal\n"
        "and the angles reported (summary: file_tool_axes), or taken with --tool-axis file");
    app_->add_option(
            "--tool-axis", tool_axis_,
            "normal (default): the tool normal to the surface; file: the path file's tool axes (APT CL\n"
            "GOTO/x,y,z,i,j,k: i, j, k from the part towards the spindle), e.g. a CAM's lead and tilt; the\n"
            "feeds then come from the joints' steps between the points instead of J_C#")
        ->check(CLI::IsMember({"normal", "file"}));
    app_->add_option("--raster", raster_,
                     "Instead of --path: lines at ANGLE deg on the plane normal to --approach (the part's x-y\n"
                     "plane by default, from x towards y), or best: every 15 deg, the fastest kept. The tool\n"
                     "keeps the roll it starts with (--roll-reference, --roll DEG); --roll best is for the maps");
    app_->add_option("--step", step_mm_, "Distance between raster lines, mm (default 10)");
    app_->add_option(
        "--chord-tolerance", chord_tolerance_mm_,
        "Raster points: at most the mesh spacing apart along a line, and closer where the straight\n"
        "segment between two would stray more than this from the surface; G-code arcs: pieces\n"
        "whose chords stay this close to the arc. mm (default 0.01; 0: the spacing alone). A\n"
        "path file's own points are kept as they are");
    app_->add_option("--feed", feed_mm_s_, "Commanded feed, mm/s (default: none; the file's feed_mm_s overrides it)");
    app_->add_option("--tolerance", tolerance_mm_,
                     "A path file's point may be this far from the analysed surface, mm (default 0.5)");
    app_->add_option("--joint-accel", joint_accel_,
                     "Joint acceleration limits, rad/s^2: one value for every joint or six (a1,...,a6); over\n"
                     "the config's robot.max_accel_deg_s2. Needed for the cycle time");
    app_->add_option("--joint-limits", path_.joint_limits_file,
                     "A ROS joint_limits.yaml (MoveIt's): each joint's max_acceleration (rad/s^2) and, where\n"
                     "has_velocity_limits, max_velocity (rad/s); joints matched by name (robot --list names them,\n"
                     "a URDF arm's are its own). --joint-accel overrides its accelerations");
    app_->add_option("--tcp-accel", tcp_accel_mm_s2_, "Cap on the TCP's acceleration along the path, mm/s^2 (default: none)");
    app_->add_option("--clearance", clearance_mm_,
                     "Links between runs retract and approach along the surface normal by this, mm (default 10)");
    app_->add_option("--period", path_.period_s,
                     "NAME_trajectory.csv's sampling period, s (default 0.008, a UR CB3's servo period)");
    app_->add_option(
        "--program", path_.programs,
        "Robot programs from the timed trajectory, comma-separated: ur (NAME.script, URScript servoj at\n"
        "--period; UR arms), ros (NAME_trajectory.yaml, a ROS 2 JointTrajectory; every arm), krl\n"
        "(NAME.src + NAME.dat, KUKA KRL LIN with $VEL.CP per segment; built-in KUKA arms) and rapid\n"
        "(NAME.mod, ABB RAPID MoveL with speeddata per segment; built-in ABB arms). Needs the\n"
        "acceleration limits. The trajectory is checked for collisions first: while one remains\n"
        "no program is written (exit 6; --allow-collisions writes them, saying so)");
    app_->add_option(
            "--ur-motion", ur_motion_,
            "--program ur as servoj (default: the timed trajectory every --period, the controller\n"
            "following it exactly) or movel (each machined point a movel at its segment's speed, blended;\n"
            "the links movej: the controller plans the ramps, so the time differs)")
        ->check(CLI::IsMember({"servoj", "movel"}));
    app_->add_flag(
        "--no-collision-check", no_collision_check_,
        "Do not check the timed trajectory for collisions (every program's header then says so). By\n"
        "default every sample is checked: the arm as capsules (robot --list gives their source;\n"
        "robot.collision_radii_m overrides the radii) and the tool as a capsule of --tool-radius from\n"
        "the flange to --tool-free-tip short of the TCP, against the part's mesh (a cloud's points)\n"
        "and a table: the part's footprint plus 50 mm, 50 mm thick, under its bottom face.\n"
        "Collisions are events in NAME_path_summary.json and points in NAME_collisions.ply");
    app_->add_flag("--allow-collisions", path_.collisions.allow,
                   "Write the --program files even where a collision remains (their headers say how many)");
    app_->add_option("--tool-radius", tool_radius_mm_,
                     "The tool's radius for the collision check, mm (default 10)");
    app_->add_option("--tool-free-tip", tool_free_tip_mm_,
                     "The tool's working end, not checked (it touches the part by design), mm (default 10)");
    app_->add_option("--max-moves", path_.max_program_moves,
                     "KRL and RAPID programs hold at most this many motions per file; a longer path is split\n"
                     "into NAME_1, NAME_2, ... called in turn from NAME (default 5000)")
        ->check(CLI::Range(10, 1000000));
    app_->add_option("--jump", jump_deg_,
                     "A joint moving more than this between consecutive points is reported as a jump, deg "
                     "(default 20)");
  }
  void BeforeParse(int argc, char** argv) override { ApplyConfigArgument("path", argc, argv, job_); }
  int Run(const std::string& command_line) override {
    ApplySurfaceFlags(job_, surface_flags_, app_);
    ApplyRobotFlags(job_, robot_flags_, app_);
    job_.command_line = command_line;
    if (path_.path_file.empty() == raster_.empty())
      throw SurfcapError(kExitUsage, "path: give exactly one of --path FILE.csv and --raster ANGLE|best");
    if (!raster_.empty() && raster_ != "best") {
      char* end = nullptr;
      const double angle = std::strtod(raster_.c_str(), &end);
      if (*end != '\0' || !std::isfinite(angle))
        throw SurfcapError(kExitUsage, "--raster: expected an angle in degrees or best, got '" + raster_ + "'");
      path_.raster_angle_deg = angle;
    }
    if (!(step_mm_ > 0)) throw SurfcapError(kExitUsage, "--step must be > 0 mm");
    if (!(feed_mm_s_ >= 0)) throw SurfcapError(kExitUsage, "--feed must be >= 0 mm/s");
    if (!(tolerance_mm_ > 0)) throw SurfcapError(kExitUsage, "--tolerance must be > 0 mm");
    if (!(chord_tolerance_mm_ >= 0) || !std::isfinite(chord_tolerance_mm_))
      throw SurfcapError(kExitUsage, "--chord-tolerance must be >= 0 mm");
    path_.chord_tolerance_m = chord_tolerance_mm_ * 1e-3;
    path_.tool_axis_from_file = tool_axis_ == "file";
    path_.step_m = step_mm_ * 1e-3;
    path_.commanded_feed_m_s = feed_mm_s_ * 1e-3;
    path_.snap.max_normal_distance_m = tolerance_mm_ * 1e-3;
    path_.feed.max_joint_step_rad = jump_deg_ * M_PI / 180;
    if (!joint_accel_.empty()) {
      const size_t count = joint_accel_.find(',') == std::string::npos ? 1 : 6;
      const std::vector<double> a = ParseList(joint_accel_, count, "--joint-accel");
      Joints accel;
      for (int j = 0; j < 6; ++j) accel[j] = a[count == 1 ? 0 : j];
      if (!(accel.minCoeff() > 0)) throw SurfcapError(kExitUsage, "--joint-accel: every limit must be > 0 rad/s^2");
      path_.joint_accel_rad_s2 = accel;
    }
    if (!(tcp_accel_mm_s2_ >= 0)) throw SurfcapError(kExitUsage, "--tcp-accel must be >= 0 mm/s^2");
    if (!(clearance_mm_ > 0)) throw SurfcapError(kExitUsage, "--clearance must be > 0 mm");
    path_.timing.max_tcp_accel_m_s2 = tcp_accel_mm_s2_ * 1e-3;
    path_.timing.clearance_m = clearance_mm_ * 1e-3;
    if (!(tool_radius_mm_ > 0) || !(tool_radius_mm_ < 1000))
      throw SurfcapError(kExitUsage, "--tool-radius must be > 0 and < 1000 mm");
    if (!(tool_free_tip_mm_ >= 0) || !(tool_free_tip_mm_ < 1000))
      throw SurfcapError(kExitUsage, "--tool-free-tip must be >= 0 and < 1000 mm");
    path_.collisions.enabled = !no_collision_check_;
    path_.ur_movel = ur_motion_ == "movel";
    path_.collisions.tool.radius_m = tool_radius_mm_ * 1e-3;
    path_.collisions.tool.free_tip_m = tool_free_tip_mm_ * 1e-3;
    const PathJobResult r = RunPathJob(job_, path_);
    Print(r);
    if (r.programs_withheld) {
      const auto& on_link = r.collisions.on_link;
      const long links = std::count(on_link.begin(), on_link.end(), 1);
      char hint[160] = "";
      if (links > 0) {
        std::snprintf(hint, sizeof hint,
                      "; %ld on links between runs, which retract by --clearance %g mm: a larger one lifts "
                      "them clear",
                      links, clearance_mm_);
      }
      std::fprintf(stderr,
                   "surfcap: %zu collision(s) on the trajectory (NAME_path_summary.json, "
                   "NAME_collisions.ply): no robot program written (--allow-collisions writes it anyway)%s\n",
                   r.collisions.found.events.size(), hint);
      return kExitCollision;
    }
    return kExitOk;
  }

 private:
  void Print(const PathJobResult& r) const {
    PrintResult(r.analysis);
    const PathFeed& f = r.feed;
    if (!r.angles.empty()) {
      std::printf("raster every 15 deg (step %.1f mm):\n", step_mm_);
      for (const RasterAngle& a : r.angles) {
        std::printf("  %5.0f deg: %6d points, %6d ok, %8.1f mm, %8.2f s velocity-only", a.angle_deg, a.points,
                    a.ok_points, a.length_m * 1e3, a.time_profile_s);
        if (a.cycle_time_s >= 0) std::printf(", cycle %8.2f s", a.cycle_time_s);
        std::printf("\n");
      }
    }
    if (r.angle_deg) std::printf("raster at %.0f deg:\n", *r.angle_deg);
    std::printf("%zu points (%d ok, %d links), %.1f mm machined; min feed %.4f m/s; velocity-only time %.2f s at "
                "the fastest feasible feed profile, %.2f s at the constant min feed%s\n",
                f.points.size(), f.ok_points, f.links, f.length_m * 1e3, f.min_feed_m_s, f.time_profile_s,
                f.time_constant_s, f.feasible ? "" : " (NOT feasible everywhere: see the events)");
    if (r.timed) {
      std::printf("cycle time %.2f s under the joint acceleration limits: machining %.2f s in %zu runs, links %.2f s%s\n",
                  r.timed->cycle_time_s, r.timed->machining_time_s, r.timed->runs.size(), r.timed->link_time_s,
                  f.ok_points < static_cast<int>(f.points.size())
                      ? " (only the reachable points: the path is NOT feasible, see the events)"
                      : "");
    } else {
      std::printf("not timed: %s\n", r.untimed_reason.c_str());
    }
    int shown = 0;
    for (const PathEvent& e : f.events) {
      if (shown++ == 10) {
        std::printf("  ... %zu events in all (NAME_path_summary.json)\n", f.events.size());
        break;
      }
      std::printf("  %s at point %d (s = %.1f mm)", PathEventName(e.kind), e.index, f.points[e.index].s_m * 1e3);
      if (e.kind == PathEventKind::kJointJump) std::printf(": joint %d by %.1f deg", e.joint + 1, e.value * 180 / M_PI);
      std::printf("\n");
    }
    if (r.file_tool_axes)
      std::printf(
          "the file's tool axes: %d, from the surface normal median %.3f, p95 %.3f, max %.3f deg (the feeds "
          "and times are for the tool normal to the surface)\n",
          r.file_tool_axes->points, r.file_tool_axes->median_deg, r.file_tool_axes->p95_deg,
          r.file_tool_axes->max_deg);
    PrintCollisions(r);
    for (const std::string& file : r.files) std::printf("  %s\n", file.c_str());
  }
  static void PrintCollisions(const PathJobResult& r) {
    const PathCollisionReport& c = r.collisions;
    if (!r.timed) return;
    if (!c.checked) {
      std::printf("collisions: %s\n", c.note.c_str());
      return;
    }
    std::printf("collisions: %zu in %d samples checked (%d poses with those between them)\n",
                c.found.events.size(), c.found.samples, c.found.poses);
    for (size_t i = 0; i < c.found.events.size() && i < 10; ++i) {
      const CollisionEvent& e = c.found.events[i];
      std::printf("  %s into the %s at t = %.2f s (s = %.1f mm, %s), %.1f mm deep\n", e.link.c_str(),
                  CollisionObjectName(e.object), c.t_s[i], c.s_m[i] * 1e3,
                  c.on_link[i] ? "link" : "machining", e.depth_m * 1e3);
    }
  }
  JobOptions job_ = DefaultAnalyzeJob();
  SurfaceFlags surface_flags_;
  RobotFlags robot_flags_;
  PathJobOptions path_;
  std::string raster_, joint_accel_;
  bool no_collision_check_ = false;
  std::string ur_motion_ = "servoj";
  double tool_radius_mm_ = 10, tool_free_tip_mm_ = 10;
  std::string tool_axis_ = "normal";
  double step_mm_ = 10, chord_tolerance_mm_ = 0.01, feed_mm_s_ = 0, tolerance_mm_ = 0.5, jump_deg_ = 20,
         tcp_accel_mm_s2_ = 0, clearance_mm_ = 10;
};

}  // namespace

std::unique_ptr<Command> MakePathCommand() { return std::make_unique<PathCommand>(); }

}  // namespace surfcap::commands
