#include "pipeline/job/path_job.h"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "geometry/paths/blended_frame.h"
#include "kinematics/placement/part_placement.h"
#include "pipeline/io/cam_path.h"
#include "pipeline/io/errors.h"
#include "pipeline/io/file_io.h"
#include "pipeline/io/input_validation.h"
#include "pipeline/io/joint_limits_yaml.h"
#include "pipeline/io/load_surface.h"
#include "pipeline/io/path_csv.h"
#include "pipeline/job/job_stages.h"
#include "pipeline/job/path_summary.h"
#include "pipeline/job/path_surface.h"
#include "pipeline/outputs/colormap.h"
#include "pipeline/outputs/glyphs.h"
#include "pipeline/outputs/krl_program.h"
#include "pipeline/outputs/path_outputs.h"
#include "pipeline/outputs/program_moves.h"
#include "pipeline/outputs/rapid_program.h"
#include "pipeline/outputs/robot_programs.h"
#include "pipeline/outputs/scalar_map.h"
#include "pipeline/outputs/ur_move_program.h"

namespace surfcap {
namespace {

constexpr double kDeg = M_PI / 180;
struct PathRun {
  std::vector<PathPoint> points;
  std::vector<PathPointInBase> in_base;
  PathFeed feed;
  std::optional<TimedPath> timed;
};

// Lower is better: every point ok first, then the higher share of ok points, then the shorter cycle
// (timed) or velocity-only time.
bool Faster(const PathRun& a, const PathRun& b) {
  const double share_a = a.feed.points.empty() ? 0 : static_cast<double>(a.feed.ok_points) / a.feed.points.size();
  const double share_b = b.feed.points.empty() ? 0 : static_cast<double>(b.feed.ok_points) / b.feed.points.size();
  if (share_a != share_b) return share_a > share_b;
  if (a.timed && b.timed) return a.timed->cycle_time_s < b.timed->cycle_time_s;
  return a.feed.time_profile_s < b.feed.time_profile_s;
}

// NAME_directions.ply: at evenly spaced ok points, a ribbon along the direction of the largest feed
// the joint speed limits allow (both ways: a direction, not a sense), coloured by that feed.
PlyMesh Directions(const AnalysedPart& part, const JobOptions& options, const Eigen::Isometry3d& base_from_part,
                   Branch branch, double metres_per_unit) {
  const SurfaceAnalysis& analysis = part.surface.analysis;
  const int n = static_cast<int>(analysis.points.size());
  std::vector<bool> ok(n);
  for (int v = 0; v < n; ++v) ok[v] = analysis.points[v].status == SurfaceStatus::kOk;
  const PartBounds bounds = BoundsOf(part.loaded.samples.positions_m);
  const GlyphLayout layout = LayOutGlyphs(options.glyphs, bounds.hi - bounds.lo);
  const std::vector<int> at = EvenlySpacedSubset(part.loaded.samples.positions_m, ok, layout.spacing_m,
                                                 options.surface.approach);
  std::vector<std::pair<int, Capability>> found;
  double top = 0;
  for (int v : at) {
    const PointKinematics k = AnalyzeSurfacePoint(options.robot.robot, InBase(FullFrame(analysis.points[v]), base_from_part),
                                                  branch, options.robot.point);
    if (k.status != PointStatus::kOk) continue;
    found.emplace_back(v, k.capability);
    top = std::max(top, k.capability.feed_max_m_s);
  }
  PlyMesh m;
  m.comments = {"surfcap: direction of the largest feed under the joint speed limits (the machining direction "
                "field), coloured by that feed over 0 .. " + std::to_string(top) + " m/s (viridis)"};
  const double m_u = metres_per_unit;
  for (const auto& [v, c] : found) {
    const MongeFrame& f = analysis.points[v].frame;
    const Eigen::Vector3d d = base_from_part.linear().transpose() * c.feed_max_direction * 0.4 * layout.spacing_m;
    AddSegmentRibbon(m, (f.position_m - d) / m_u, (f.position_m + d) / m_u, f.normal, layout.width_m / m_u,
                     layout.lift_m / m_u, MapColour(ColourMap::kViridis, top > 0 ? c.feed_max_m_s / top : 0));
  }
  return m;
}

// What every path of one job is analysed on.
struct PathContext {
  const JobOptions& options;
  const AnalysedPart& part;
  const PathSurface& surface;
  Eigen::Isometry3d base_from_part;
  PathFeedOptions feed;
  double metres_per_unit;
  const PathJobOptions& po;
  std::optional<MotionLimits> limits;  ///< Where the robot has acceleration limits: every path is timed.
  const PathFrames& frames;
  std::vector<ProgramFormat> programs;  ///< --program: written from the timed trajectory.
  ExactSurfaceAt exact;                 ///< CAD input: its faces (path points go onto them); else empty.
};

PathRun Analyse(const PathContext& c, std::vector<PathPoint> points, const std::vector<double>& feed_m_s,
                bool by_chord_tolerance = false, const std::vector<Eigen::Vector3d>& tool_axes = {}) {
  const RobotJobOptions& ro = c.options.robot;
  PathRun r;
  r.points = by_chord_tolerance && c.po.chord_tolerance_m > 0
                 ? ByChordTolerance(c.frames, std::move(points), c.po.chord_tolerance_m)
                 : std::move(points);
  r.in_base = PathInBase(r.points, c.frames, c.base_from_part, feed_m_s, c.exact);
  for (size_t i = 0; i < tool_axes.size() && i < r.in_base.size(); ++i) {
    if (tool_axes[i].allFinite()) r.in_base[i].tool_axis_in_base = c.base_from_part.linear() * tool_axes[i];
  }
  const Branch branch = ro.branch.policy == BranchPolicy::kNamed ? ro.branch.named
                                                                : MostReachedPathBranch(ro.robot, r.in_base, ro.point);
  r.feed = AnalyzePathFeed(ro.robot, r.in_base, branch, c.feed);
  if (c.limits) {
    TimedPathOptions timing = c.po.timing;
    timing.commanded_feed_m_s = c.po.commanded_feed_m_s;
    r.timed = TimePath(ro.robot, r.in_base, r.feed, *c.limits, timing);
  }
  return r;
}

// The file's path, snapped onto the surface (InputError naming the line where it is not on it).
PathRun FilePath(const PathContext& c, const PathCsv& csv, const PathJobOptions& po) {
  std::vector<Eigen::Vector3d> points_m;
  const double metres_per_unit = csv.in_millimetres ? 1e-3 : c.metres_per_unit;
  for (const Eigen::Vector3d& p : csv.points) points_m.push_back(p * metres_per_unit);
  std::vector<double> feed_m_s;
  for (double f : csv.feed_mm_s) feed_m_s.push_back(f * 1e-3);
  try {
    std::vector<PathPoint> points = SnapPathToSurface(c.surface, points_m, po.snap, csv.lines);
    for (size_t i = 0; i < csv.gap_before.size() && i < points.size(); ++i) points[i].gap_before = csv.gap_before[i];
    return Analyse(c, std::move(points), feed_m_s, false,
                   po.tool_axis_from_file ? csv.tool_axis : std::vector<Eigen::Vector3d>{});
  } catch (const std::invalid_argument& e) {
    throw InputError(po.path_file, e.what());
  }
}

// The angles between the file's tool axes (part frame) and the path's outward normals (base frame),
// with a warning beyond 1 deg where the tool is held normal to the surface.
std::optional<ToolAxisDeviation> ToolAxesAgainstNormals(const PathCsv& csv, const PathRun& run,
                                                        const Eigen::Isometry3d& base_from_part,
                                                        const PathJobOptions& po, bool quiet) {
  std::vector<double> deg;
  for (size_t i = 0; i < csv.tool_axis.size() && i < run.in_base.size(); ++i) {
    if (!csv.tool_axis[i].allFinite()) continue;
    const Eigen::Vector3d axis = base_from_part.linear() * csv.tool_axis[i],
                          &n = run.in_base[i].surface.normal;
    deg.push_back(std::atan2(axis.cross(n).norm(), axis.dot(n)) / kDeg);
  }
  if (deg.empty()) return std::nullopt;
  std::sort(deg.begin(), deg.end());
  const auto at = [&](double share) {
    return deg[std::min(deg.size() - 1, static_cast<size_t>(share * deg.size()))];
  };
  const ToolAxisDeviation d{static_cast<int>(deg.size()), at(0.5), at(0.95), deg.back()};
  if (d.max_deg > 1 && !po.tool_axis_from_file && !quiet)
    std::fprintf(
        stderr,
        "surfcap path: warning: %s: its tool axes (i, j, k) are up to %.2f deg from the surface normal "
        "(median %.2f): surfcap holds the tool normal to the surface, so its feeds and times are for "
        "that tool axis, not the file's (--tool-axis file takes the file's)\n",
        po.path_file.c_str(), d.max_deg, d.median_deg);
  return d;
}

// The raster at the given angle, or the fastest of every 15 deg (each recorded in result.angles). On
// CAD input the angles are ranked on the blended surface (within a micrometre of the faces) and only
// the chosen one is put onto the faces: one projection in the parser's child, not one per angle.
PathRun BestRaster(const PathContext& given, const PathJobOptions& po, PathJobResult& result) {
  PathContext c = given;
  if (!po.raster_angle_deg) c.exact = {};
  std::vector<double> angles;
  if (po.raster_angle_deg) {
    angles.push_back(*po.raster_angle_deg);
  } else {
    for (int a = 0; a < 180; a += 15) angles.push_back(a);
  }
  const auto raster_at = [&](double angle_deg) {
    RasterOptions ro;
    ro.angle_rad = angle_deg * kDeg;
    ro.approach = c.options.surface.approach;
    ro.step_m = po.step_m;
    return RasterPath(c.surface, ro);
  };
  PathRun best;
  for (double angle : angles) {
    PathRun r = Analyse(c, raster_at(angle), {}, true);
    if (!po.raster_angle_deg)
      result.angles.push_back({angle, static_cast<int>(r.points.size()), r.feed.ok_points, r.feed.time_profile_s,
                               r.feed.length_m, r.timed ? r.timed->cycle_time_s : -1});
    if (best.points.empty() || Faster(r, best)) {
      best = std::move(r);
      result.angle_deg = angle;
    }
  }
  if (!po.raster_angle_deg && given.exact && result.angle_deg)
    best = Analyse(given, raster_at(*result.angle_deg), {}, true);
  return best;
}

// The --program formats, checked against the arm before any work (exit 2).
std::vector<ProgramFormat> CheckedPrograms(const PathJobOptions& po, const RobotJobOptions& ro) {
  const RobotModel& robot = ro.robot;
  if (po.programs.empty()) return {};
  try {
    const std::vector<ProgramFormat> formats = ParseProgramFormats(po.programs, robot);
    if (!robot.HasAccelLimits())
      throw std::invalid_argument("--program needs the timed path: give --joint-accel or --joint-limits (" +
                                  robot.name + " has no published joint acceleration limits)");
    if (po.collisions.enabled) {
      const ArmCapsules arm = ArmCapsulesFor(ro);
      if (!arm.Usable() && !ro.collision_radii_m.empty()) throw ConfigError(arm.why);
      if (!arm.Usable()) throw std::invalid_argument("--program checks collisions first: " + arm.why);
    }
    return formats;
  } catch (const std::invalid_argument& e) {
    throw SurfcapError(kExitUsage, e.what());
  }
}

std::string Numbers(const double* v, int n, double scale, const char* format) {
  std::string out;
  char cell[32];
  for (int i = 0; i < n; ++i) {
    std::snprintf(cell, sizeof cell, format, v[i] * scale);
    out += (i ? ", " : "") + std::string(cell);
  }
  return out;
}

// What a program's header says it was made from.
ProgramHeader HeaderOf(const PathContext& c, const TimedPath& timed, Branch branch) {
  const RobotModel& r = c.options.robot.robot;
  ProgramHeader h;
  h.input = c.options.input;
  h.robot = r.name + " (" + RobotStructureName(r.structure) + "), branch " + BranchName(branch, r.structure);
  const Eigen::Vector3d t = c.base_from_part.translation() * 1e3;
  const Eigen::AngleAxisd turn(c.base_from_part.linear());
  const Eigen::Vector3d rv = turn.angle() * turn.axis();
  h.placement = "base_from_part: translation (" + Numbers(t.data(), 3, 1, "%.3f") + ") mm, rotation vector (" +
                Numbers(rv.data(), 3, 1, "%.6f") + ") rad";
  const Eigen::Vector3d tool = r.flange_from_tcp.translation() * 1e3;
  h.tool = "flange_from_tcp: translation (" + Numbers(tool.data(), 3, 1, "%.3f") + ") mm";
  h.limits = "joint speeds (" + Numbers(timed.limits.max_speed_rad_s.data(), 6, 1, "%.4g") + ") rad/s, accelerations (" +
             Numbers(timed.limits.max_accel_rad_s2.data(), 6, 1, "%.4g") + ") rad/s^2";
  if (c.po.commanded_feed_m_s > 0) h.limits += ", feed " + std::to_string(c.po.commanded_feed_m_s) + " m/s";
  h.command_line = c.options.command_line;
  h.cycle_time_s = timed.cycle_time_s;
  h.period_s = c.po.period_s;
  return h;
}

// The blend radius of a controller program's linear moves: a quarter of the median segment, at most
// 1 mm (a blend must stay within its segment; the surface's error along a chord stays that small).
double BlendMm(const std::vector<ProgramMove>& moves) {
  std::vector<double> lengths_mm;
  for (size_t i = 1; i < moves.size(); ++i) {
    if (moves[i].linear)
      lengths_mm.push_back((moves[i].part_from_tcp.translation() - moves[i - 1].part_from_tcp.translation()).norm() * 1e3);
  }
  if (lengths_mm.empty()) return 0;
  std::nth_element(lengths_mm.begin(), lengths_mm.begin() + lengths_mm.size() / 2, lengths_mm.end());
  return std::clamp(0.25 * lengths_mm[lengths_mm.size() / 2], 0.01, 1.0);
}

// One --program file (or two: KRL's .src and .dat), added to `files`.
void WriteProgram(const PathContext& c, const TimedPath& timed, Branch branch,
                  const std::vector<TrajectorySample>& samples, ProgramFormat format,
                  const PathCollisionReport& collisions, OutputSet& files) {
  const RobotModel& robot = c.options.robot.robot;
  ProgramHeader header = HeaderOf(c, timed, branch);
  header.collisions = CollisionHeaderLine(collisions, c.po.collisions);
  const std::string prefix = OutputPrefix(c.options);
  if (format == ProgramFormat::kUrScript && c.po.ur_movel) {
    const std::vector<ProgramMove> moves = ProgramMoves(robot, timed, c.base_from_part);
    files.Add(prefix + ".script",
              UrMoveScript(moves, robot, c.base_from_part, header, 1e-3 * BlendMm(moves)));
  } else if (format == ProgramFormat::kUrScript) {
    files.Add(prefix + ".script", UrScript(samples, robot, header));
  } else if (format == ProgramFormat::kRosTrajectory) {
    files.Add(prefix + "_trajectory.yaml", RosTrajectoryYaml(samples, robot, header));
  } else {
    const std::vector<ProgramMove> moves = ProgramMoves(robot, timed, c.base_from_part);
    const std::string name = OutputName(c.options);
    const std::vector<ProgramFile> program =
        format == ProgramFormat::kKrl
            ? WriteKrl(moves, robot, c.base_from_part, header, name, BlendMm(moves), c.po.max_program_moves)
            : WriteRapid(moves, robot, c.base_from_part, header, name, BlendMm(moves), c.po.max_program_moves);
    for (const ProgramFile& f : program) files.Add(prefix + f.suffix, f.content);
  }
}

// NAME_path.csv, NAME_path.ply, NAME_directions.ply, the feed plot (`plot_png` if PNG) and the summary;
// returns their paths.
std::vector<std::string> WritePathFiles(const PathContext& c, const PathJobOptions& po, const PathRun& best,
                                        const PathJobResult& result,
                                        const std::vector<TrajectorySample>& samples,
                                        const LinePlotFigure& plot, const std::string& plot_png) {
  const JobOptions& options = c.options;
  OutputSet files(options.output_dir, options.input);
  const std::string prefix = OutputPrefix(options);
  const TimedPath* timed = best.timed ? &*best.timed : nullptr;
  files.Add(prefix + "_path.csv", PathTable(best.in_base, best.feed, options.robot.robot, po.commanded_feed_m_s, timed));
  if (timed) {
    files.Add(prefix + "_trajectory.csv", TrajectoryTable(samples));
    if (!result.programs_withheld) {
      for (ProgramFormat f : c.programs)
        WriteProgram(c, *timed, best.feed.branch, samples, f, result.collisions, files);
    }
    if (!result.collisions.found.events.empty())
      files.Add(prefix + "_collisions.ply",
                EncodePly(CollisionsPly(result.collisions, c.base_from_part, c.metres_per_unit)));
    if (options.write_png) {
      const LinePlotFigure time_plot =
          PathTimePlot(samples, OutputName(options) + ": timed feed, robot " + options.robot.robot.name);
      files.Add(prefix + "_path_time." + PlotFormatName(options.plot_format), DrawLinePlot(time_plot, options.plot_format));
    }
  }
  double lo = 1e300, hi = 0;
  for (const PathPointFeed& p : best.feed.points) {
    if (p.status != PointStatus::kOk) continue;
    lo = std::min(lo, p.feed_limit_m_s);
    hi = std::max(hi, p.feed_limit_m_s);
  }
  const double spacing = c.surface.spacing_m;
  const double width_m = std::max(1.5 * spacing, po.path_file.empty() ? 0.25 * po.step_m : 0.0);
  files.Add(prefix + "_path.ply", EncodePly(PathRibbon(best.points, c.surface, best.feed, c.metres_per_unit, width_m,
                                                       0.3 * spacing, {lo <= hi ? lo : 0, hi})));
  files.Add(prefix + "_directions.ply",
            EncodePly(Directions(c.part, options, c.base_from_part, best.feed.branch, c.metres_per_unit)));
  if (options.write_png) {
    files.Add(prefix + "_path_feed." + PlotFormatName(options.plot_format),
              options.plot_format == PlotFormat::kPng && !plot_png.empty() ? plot_png
                                                                           : DrawLinePlot(plot, options.plot_format));
  }
  nlohmann::ordered_json summary = PathSummaryJson(result, po, best.in_base, options.robot.robot);
  summary["collisions"] = CollisionsJson(result.collisions, po.collisions, c.base_from_part);
  files.Add(prefix + "_path_summary.json", summary.dump(2) + "\n");
  files.Commit();
  return files.paths();
}

// A path file by its extension: G-code, APT CL data or CSV (arcs sampled every arc_step_mm and within
// chord_tolerance_mm).
PathCsv ReadPathFile(const std::string& file, double arc_step_mm, double chord_tolerance_mm = 0) {
  const std::string text = ReadWholeFile(file);
  if (IsGcodeFile(file)) return ParseGcode(file, text, arc_step_mm, chord_tolerance_mm);
  if (IsAptFile(file)) return ParseAptCl(file, text);
  return ParsePathCsv(file, text);
}

// The limits a timed path needs, or none (and why) where the robot has no acceleration limits.
std::optional<MotionLimits> TimingLimits(const RobotModel& robot, std::string& why) {
  if (!robot.HasAccelLimits()) {
    why = robot.name + " has no joint acceleration limits (none is published for it): the path's time is "
          "velocity-only, too short by 2-5x; give --joint-accel RAD_S2 (one value or six) or "
          "robot.max_accel_deg_s2 in the config for the cycle time";
    return std::nullopt;
  }
  return MotionLimitsOf(robot);
}


// --joint-limits (a ROS joint_limits.yaml), then --joint-accel, over the robot's own limits.
void ApplyJointLimits(const PathJobOptions& po, RobotModel& robot) {
  if (!po.joint_limits_file.empty()) {
    const JointLimitsYaml file =
        ReadJointLimitsYaml(po.joint_limits_file, ReadWholeFile(po.joint_limits_file), robot.joint_names);
    robot.max_accel_rad_s2 = file.max_accel_rad_s2;
    for (int j = 0; j < 6; ++j) {
      if (file.max_speed_rad_s[j]) robot.max_speed_rad_s[j] = *file.max_speed_rad_s[j];
    }
  }
  if (po.joint_accel_rad_s2) {
    for (int j = 0; j < 6; ++j) robot.max_accel_rad_s2[j] = (*po.joint_accel_rad_s2)[j];
  }
}

}  // namespace

PathJobResult RunPathJob(const JobOptions& requested, const PathJobOptions& po) {
  JobOptions options = requested;
  CheckJobOptions(options);
  PathFeedOptions feed = po.feed;
  feed.point = options.robot.point;
  feed.commanded_feed_m_s = po.commanded_feed_m_s;
  try {
    feed.Check();
    po.timing.Check();
    if (!(po.period_s > 0) || !std::isfinite(po.period_s)) throw std::invalid_argument("--period must be > 0 s");
  } catch (const std::invalid_argument& e) {
    throw SurfcapError(kExitUsage, e.what());
  }
  if (po.path_file.empty() && !(po.step_m > 0)) throw SurfcapError(kExitUsage, "--step must be > 0 mm");
  std::optional<tbb::global_control> limit;
  if (options.surface.threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, options.surface.threads);

  // A bad path file fails before any work.
  PathCsv csv;
  if (!po.path_file.empty()) csv = ReadPathFile(po.path_file, 1.0);
  if (po.tool_axis_from_file && csv.tool_axis.empty())
    throw SurfcapError(
        kExitUsage,
        "--tool-axis file needs a path file with tool axes (APT CL data: GOTO/x,y,z,i,j,k)" +
            (po.path_file.empty() ? std::string(": give --path") : ": " + po.path_file + " gives none"));
  ApplyJointLimits(po, options.robot.robot);  // (so does a bad joint_limits file)
  const std::vector<ProgramFormat> programs = CheckedPrograms(po, options.robot);

  const AnalysedPart part = LoadAndAnalyse(options);
  options = part.options;
  feed.point = options.robot.point;
  const PathSurface surface = OkSurface(part.surface.analysis);
  const PartBounds bounds = BoundsOf(part.loaded.samples.positions_m);
  PathJobResult result;
  const std::optional<MotionLimits> limits = TimingLimits(options.robot.robot, result.untimed_reason);
  const PathFrames frames(surface, part.surface.analysis, kPathBlendRadiusInSpacings * surface.spacing_m);
  const PathContext c{
      options,
      part,
      surface,
      BaseFromPart(options.robot.placement, bounds.lo, bounds.hi),
      feed,
      MetresPerUnit(IsCadFormat(part.loaded.info.format) ? LengthUnit::kMillimetre : options.unit),
      po,
      limits,
      frames,
      programs,
      CadFacesOf(part, surface, options.input)};
  if (!limits && !options.quiet) std::fprintf(stderr, "surfcap path: warning: %s\n", result.untimed_reason.c_str());
  if (!po.path_file.empty() && (IsGcodeFile(po.path_file) || IsAptFile(po.path_file)))
    csv = ReadPathFile(po.path_file, surface.spacing_m * 1e3,
                       po.chord_tolerance_m * 1e3);  // arcs at the mesh spacing
  const PathRun best = po.path_file.empty() ? BestRaster(c, po, result) : FilePath(c, csv, po);
  result.file_tool_axes = ToolAxesAgainstNormals(csv, best, c.base_from_part, po, options.quiet);
  if (best.points.empty()) throw InputError(options.input, "the raster has no point on the analysed surface");
  result.feed = best.feed;
  result.timed = best.timed;

  std::vector<TrajectorySample> samples;
  result.collisions.note = "NOT checked: the path is not timed (no joint acceleration limits: --joint-accel)";
  if (best.timed) {
    try {
      samples = SampleTimedPath(options.robot.robot, *best.timed, best.feed, po.period_s);
    } catch (const std::length_error& e) {
      throw SurfcapError(kExitUsage, std::string("--period: ") + e.what() + ": give a longer --period");
    }
    result.collisions =
        CheckTrajectory(options.robot, part.loaded.samples, c.base_from_part, samples, po.collisions);
    result.programs_withheld =
        !programs.empty() && !result.collisions.found.events.empty() && !po.collisions.allow;
  }
  const std::string what = result.angle_deg
                               ? "raster at " + std::to_string(static_cast<int>(*result.angle_deg)) + " deg"
                               : std::string("path");
  const LinePlotFigure plot = PathFeedPlot(
      best.feed, best.in_base, OutputName(options) + ": feed along the " + what + ", robot " + options.robot.robot.name,
      po.commanded_feed_m_s, best.timed ? &*best.timed : nullptr);
  std::vector<ReportPicture> report;
  if (options.write_report || options.write_png) {
    const std::string file = OutputPrefix(options) + "_path_feed." + PlotFormatName(options.plot_format);
    report.push_back({"feed along the path", options.write_png ? file : "", DrawLinePlot(plot, PlotFormat::kPng)});
  }
  result.analysis =
      RunJobOnPart(options, part, options.write_report ? report : std::vector<ReportPicture>{},
                   {"The path: " + what + ", robot " + options.robot.robot.name, PathLead(result).dump()});
  result.files = WritePathFiles(c, po, best, result, samples, plot, report.empty() ? "" : report[0].png);
  return result;
}

}  // namespace surfcap
