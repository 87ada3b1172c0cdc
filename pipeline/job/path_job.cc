#include "pipeline/job/path_job.h"

#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "geometry/paths/blended_frame.h"
#include "kinematics/placement/part_placement.h"
#include "pipeline/io/cam_path.h"
#include "pipeline/io/errors.h"
#include "pipeline/io/file_io.h"
#include "pipeline/io/input_validation.h"
#include "pipeline/io/joint_limits_yaml.h"
#include "pipeline/io/path_csv.h"
#include "pipeline/job/job_stages.h"
#include "pipeline/outputs/colormap.h"
#include "pipeline/outputs/glyphs.h"
#include "pipeline/outputs/path_outputs.h"
#include "pipeline/outputs/scalar_map.h"

namespace surfcap {
namespace {

using Json = nlohmann::ordered_json;
constexpr double kDeg = M_PI / 180;
// A path point's frame blends the analysed points within this many spacings (blended_frame.h): on a
// 2 mm grid of WP2, 1.5 gave normals within 0.13 deg of the exact surface at the 95th percentile (2
// spacings: 0.24 deg), against 2.5 deg for the nearest point's frame (tests/geometry/paths).
constexpr double kBlendRadiusInSpacings = 1.5;

PathSurface OkSurface(const SurfaceAnalysis& analysis) {
  PathSurface s;
  for (int v = 0; v < static_cast<int>(analysis.points.size()); ++v) {
    if (analysis.points[v].status != SurfaceStatus::kOk) continue;
    s.positions_m.push_back(analysis.points[v].frame.position_m);
    s.normals.push_back(analysis.points[v].frame.normal);
    s.sample.push_back(v);
  }
  s.spacing_m = analysis.median_spacing_m;
  return s;
}

// The analysed points' frames and a search over them, for the path points' blended frames.
struct PathFrames {
  std::vector<SurfaceFrame> frames;  ///< One per PathSurface point.
  NearestSurfacePoint index;
  BlendOptions blend;
  PathFrames(const PathSurface& surface, const SurfaceAnalysis& analysis, double radius_m)
      : frames(Frames(surface, analysis)), index(surface.positions_m, radius_m, false) {
    blend.radius_m = radius_m;
  }
  static std::vector<SurfaceFrame> Frames(const PathSurface& surface, const SurfaceAnalysis& analysis) {
    std::vector<SurfaceFrame> f;
    for (int v : surface.sample) f.push_back(FullFrame(analysis.points[v]));
    return f;
  }
};

// Each path point moved onto the blended surface of the analysed points around it, with its frame
// there (geometry/paths/blended_frame.h), in the base frame; `points` take the blended positions.
std::vector<PathPointInBase> PathInBase(std::vector<PathPoint>& points, const PathFrames& frames,
                                        const Eigen::Isometry3d& base_from_part, const std::vector<double>& feed_m_s) {
  std::vector<PathPointInBase> out(points.size());
  tbb::parallel_for(size_t(0), points.size(), [&](size_t i) {
    PathPoint& p = points[i];
    const std::optional<SurfaceFrame> blended = BlendedFrame(
        p.position_m, frames.frames, frames.index.AllWithin(p.position_m, frames.blend.radius_m), p.nearest, frames.blend);
    SurfaceFrame f = blended ? *blended : frames.frames[p.nearest];
    if (!blended) f.position_m = p.position_m;  // (the nearest point's tangent plane, with its frame)
    p.position_m = f.position_m;
    out[i] = {InBase(f, base_from_part), p.gap_before, i < feed_m_s.size() ? feed_m_s[i] : 0.0};
  });
  return out;
}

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

Json EventsJson(const PathFeed& feed, const std::vector<PathPointInBase>& path) {
  Json events = Json::array();
  for (const PathEvent& e : feed.events) {
    if (events.size() == 200) break;
    Json j = {{"kind", PathEventName(e.kind)}, {"index", e.index}, {"s_mm", feed.points[e.index].s_m * 1e3}};
    const Eigen::Vector3d& p = path[e.index].surface.position_m;
    j["position_in_base_m"] = {p.x(), p.y(), p.z()};
    if (e.kind == PathEventKind::kJointJump) {
      j["joint"] = e.joint + 1;
      j["jump_deg"] = e.value / kDeg;
    }
    if (e.kind == PathEventKind::kNearSingular || e.kind == PathEventKind::kSingular) j["sigma_min_J"] = e.value;
    events.push_back(j);
  }
  return events;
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

Json DegreesPerJoint(const Joints& v) {
  Json a = Json::array();
  for (int j = 0; j < 6; ++j) a.push_back(v[j] / kDeg);
  return a;
}

// Machining time by what binds (ActiveLimitLabel), s.
std::map<std::string, double> TimeByLimit(const TimedPath& t) {
  std::map<std::string, double> by_limit;
  for (const MachinedRun& run : t.runs) {
    for (size_t k = 0; k + 1 < run.timing.t_s.size(); ++k)
      by_limit[ActiveLimitLabel(run.timing.active[k], run.timing.active_joint[k])] += run.timing.t_s[k + 1] - run.timing.t_s[k];
  }
  return by_limit;
}

// The timing block of the summary: the times, the limits used, the links, and how long each limit binds.
Json TimingJson(const PathJobResult& r, const PathJobOptions& po) {
  Json j;
  j["velocity_only_time_s"] = r.feed.time_profile_s;
  if (!r.timed) {
    j["timed"] = false;
    j["why"] = r.untimed_reason;
    j["cycle_time_s"] = nullptr;
    return j;
  }
  const TimedPath& t = *r.timed;
  j["timed"] = true;
  j["cycle_time_s"] = t.cycle_time_s;
  j["machining_time_s"] = t.machining_time_s;
  j["link_time_s"] = t.link_time_s;
  j["limits"] = {{"joint_speed_deg_s", DegreesPerJoint(t.limits.max_speed_rad_s)},
                 {"joint_accel_deg_s2", DegreesPerJoint(t.limits.max_accel_rad_s2)},
                 {"commanded_feed_m_s", po.commanded_feed_m_s > 0 ? Json(po.commanded_feed_m_s) : Json(nullptr)},
                 {"tcp_accel_m_s2", t.limits.max_tcp_accel_m_s2 > 0 ? Json(t.limits.max_tcp_accel_m_s2) : Json(nullptr)},
                 {"clearance_mm", po.timing.clearance_m * 1e3}};
  int direct = 0, across = 0;
  for (const PathLink& l : t.links) direct += !l.retracted, across += l.across_unmachinable;
  j["runs"] = t.runs.size();
  j["links"] = {{"count", t.links.size()}, {"without_retract", direct}, {"across_unmachinable", across}};
  Json shares = Json::object();
  for (const auto& [label, seconds] : TimeByLimit(t)) shares[label] = seconds;
  j["machining_time_by_limit_s"] = shares;
  j["feasible"] = t.feasible;
  return j;
}

Json PathSummaryJson(const PathJobResult& r, const PathJobOptions& po, const std::vector<PathPointInBase>& path,
                 const RobotModel& robot) {
  const PathFeed& f = r.feed;
  Json j;
  j["source"] = po.path_file.empty() ? Json("raster") : Json(po.path_file);
  if (r.angle_deg) {
    j["raster_angle_deg"] = *r.angle_deg;
    j["raster_step_mm"] = po.step_m * 1e3;
  }
  j["robot"] = robot.name;
  j["branch"] = f.branch >= 0 ? BranchName(f.branch, robot.structure) : std::string("none reaches the path");
  j["points"] = f.points.size();
  j["ok_points"] = f.ok_points;
  j["links"] = f.links;
  j["length_mm"] = f.length_m * 1e3;
  j["commanded_feed_m_s"] = po.commanded_feed_m_s > 0 ? Json(po.commanded_feed_m_s) : Json(nullptr);
  j["min_feed_m_s"] = f.min_feed_m_s;
  j["time_profile_s"] = f.time_profile_s;
  j["time_constant_min_feed_s"] = f.time_constant_s;
  j["feasible"] = f.feasible;
  j["note"] = "time_profile_s: the velocity-only time (machined segments with both ends ok, at the joint-speed limit "
              "feed, capped by the commanded feed; no accelerations, no links); timing: the cycle under the joint "
              "acceleration limits too, each run from rest to rest, with its links";
  j["timing"] = TimingJson(r, po);
  j["events"] = EventsJson(f, path);
  if (!r.angles.empty()) {
    Json angles = Json::array();
    for (const RasterAngle& a : r.angles)
      angles.push_back({{"angle_deg", a.angle_deg}, {"points", a.points}, {"ok_points", a.ok_points},
                        {"length_mm", a.length_m * 1e3}, {"time_profile_s", a.time_profile_s},
                        {"cycle_time_s", a.cycle_time_s >= 0 ? Json(a.cycle_time_s) : Json(nullptr)}});
    j["raster_angles"] = angles;
  }
  return j;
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
};

PathRun Analyse(const PathContext& c, std::vector<PathPoint> points, const std::vector<double>& feed_m_s) {
  const RobotJobOptions& ro = c.options.robot;
  PathRun r;
  r.points = std::move(points);
  r.in_base = PathInBase(r.points, c.frames, c.base_from_part, feed_m_s);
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
    return Analyse(c, std::move(points), feed_m_s);
  } catch (const std::invalid_argument& e) {
    throw InputError(po.path_file, e.what());
  }
}

// The raster at the given angle, or the fastest of every 15 deg (each recorded in result.angles).
PathRun BestRaster(const PathContext& c, const PathJobOptions& po, PathJobResult& result) {
  std::vector<double> angles;
  if (po.raster_angle_deg) {
    angles.push_back(*po.raster_angle_deg);
  } else {
    for (int a = 0; a < 180; a += 15) angles.push_back(a);
  }
  PathRun best;
  for (double angle : angles) {
    RasterOptions ro;
    ro.angle_rad = angle * kDeg;
    ro.approach = c.options.surface.approach;
    ro.step_m = po.step_m;
    PathRun r = Analyse(c, RasterPath(c.surface, ro), {});
    if (!po.raster_angle_deg)
      result.angles.push_back({angle, static_cast<int>(r.points.size()), r.feed.ok_points, r.feed.time_profile_s,
                               r.feed.length_m, r.timed ? r.timed->cycle_time_s : -1});
    if (best.points.empty() || Faster(r, best)) {
      best = std::move(r);
      result.angle_deg = angle;
    }
  }
  return best;
}

// NAME_path.csv, NAME_path.ply, NAME_directions.ply, the feed plot (`plot_png` if PNG) and the summary;
// returns their paths.
std::vector<std::string> WritePathFiles(const PathContext& c, const PathJobOptions& po, const PathRun& best, const PathJobResult& result,
                    const LinePlotFigure& plot, const std::string& plot_png) {
  const JobOptions& options = c.options;
  OutputSet files(options.output_dir, options.input);
  const std::string prefix = OutputPrefix(options);
  const TimedPath* timed = best.timed ? &*best.timed : nullptr;
  files.Add(prefix + "_path.csv", PathTable(best.in_base, best.feed, options.robot.robot, po.commanded_feed_m_s, timed));
  if (timed) {
    const std::vector<TrajectorySample> samples = SampleTimedPath(options.robot.robot, *timed, best.feed, po.period_s);
    files.Add(prefix + "_trajectory.csv", TrajectoryTable(samples));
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
  files.Add(prefix + "_path_summary.json", PathSummaryJson(result, po, best.in_base, options.robot.robot).dump(2) + "\n");
  files.Commit();
  return files.paths();
}

std::string SecondsText(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", s);
  return text;
}

// The report's opening: the times, where the robot slows and why, and the events.
Json PathLead(const PathJobResult& r) {
  Json j;
  const PathFeed& f = r.feed;
  if (r.timed) {
    const TimedPath& t = *r.timed;
    j["cycle time"] = SecondsText(t.cycle_time_s) + " (joint speed and acceleration limits, every run from rest to rest)";
    j["machining"] = SecondsText(t.machining_time_s) + " in " + std::to_string(t.runs.size()) + " runs";
    j["links"] = SecondsText(t.link_time_s) + " for " + std::to_string(t.links.size()) + " links (retract, joint move, approach)";
    std::vector<std::pair<double, std::string>> ranked;
    for (const auto& [label, seconds] : TimeByLimit(t)) ranked.emplace_back(-seconds, label);
    std::sort(ranked.begin(), ranked.end());
    std::string slow;
    for (size_t i = 0; i < ranked.size() && i < 4; ++i) slow += (i ? ", " : "") + ranked[i].second + " " + SecondsText(-ranked[i].first);
    j["machining time by what binds"] = slow;
  } else {
    j["cycle time"] = "not timed: " + r.untimed_reason;
  }
  j["velocity-only time"] = SecondsText(f.time_profile_s) + " (joint speed limits alone, no links)";
  j["length machined"] = std::to_string(static_cast<long>(std::lround(f.length_m * 1e3))) + " mm";
  j["points"] = std::to_string(f.ok_points) + " of " + std::to_string(f.points.size()) + " reachable";
  std::string events = f.events.empty() ? "none" : std::to_string(f.events.size()) + ":";
  for (size_t i = 0; i < f.events.size() && i < 5; ++i) {
    char text[96];
    std::snprintf(text, sizeof text, " %s at s = %.1f mm%s", PathEventName(f.events[i].kind),
                  f.points[f.events[i].index].s_m * 1e3, i + 1 < std::min<size_t>(f.events.size(), 5) ? ";" : "");
    events += text;
  }
  j["events"] = events + (f.events.size() > 5 ? " ... (NAME_path_summary.json)" : "");
  return j;
}

// A path file by its extension: G-code, APT CL data or CSV (arcs sampled every arc_step_mm).
PathCsv ReadPathFile(const std::string& file, double arc_step_mm) {
  const std::string text = ReadWholeFile(file);
  if (IsGcodeFile(file)) return ParseGcode(file, text, arc_step_mm);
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
  MotionLimits l;
  for (int j = 0; j < 6; ++j) {
    l.max_speed_rad_s[j] = robot.max_speed_rad_s[j];
    l.max_accel_rad_s2[j] = robot.max_accel_rad_s2[j];
  }
  return l;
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
  // So does a bad joint_limits file.
  if (!po.joint_limits_file.empty()) {
    const JointLimitsYaml file = ReadJointLimitsYaml(po.joint_limits_file, ReadWholeFile(po.joint_limits_file),
                                                     options.robot.robot.joint_names);
    options.robot.robot.max_accel_rad_s2 = file.max_accel_rad_s2;
    for (int j = 0; j < 6; ++j) {
      if (file.max_speed_rad_s[j]) options.robot.robot.max_speed_rad_s[j] = *file.max_speed_rad_s[j];
    }
  }

  const AnalysedPart part = LoadAndAnalyse(options);
  options = part.options;
  feed.point = options.robot.point;
  const PathSurface surface = OkSurface(part.surface.analysis);
  const PartBounds bounds = BoundsOf(part.loaded.samples.positions_m);
  PathJobResult result;
  if (po.joint_accel_rad_s2) {
    for (int j = 0; j < 6; ++j) options.robot.robot.max_accel_rad_s2[j] = (*po.joint_accel_rad_s2)[j];
  }
  const std::optional<MotionLimits> limits = TimingLimits(options.robot.robot, result.untimed_reason);
  const PathFrames frames(surface, part.surface.analysis, kBlendRadiusInSpacings * surface.spacing_m);
  const PathContext c{options, part, surface, BaseFromPart(options.robot.placement, bounds.lo, bounds.hi), feed,
                      MetresPerUnit(IsCadFormat(part.loaded.info.format) ? LengthUnit::kMillimetre : options.unit), po,
                      limits, frames};
  if (!limits && !options.quiet) std::fprintf(stderr, "surfcap path: warning: %s\n", result.untimed_reason.c_str());
  if (!po.path_file.empty() && (IsGcodeFile(po.path_file) || IsAptFile(po.path_file)))
    csv = ReadPathFile(po.path_file, surface.spacing_m * 1e3);  // arcs at the mesh spacing
  const PathRun best = po.path_file.empty() ? BestRaster(c, po, result) : FilePath(c, csv, po);
  if (best.points.empty()) throw InputError(options.input, "the raster has no point on the analysed surface");
  result.feed = best.feed;
  result.timed = best.timed;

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
  result.analysis = RunJobOnPart(options, part, options.write_report ? report : std::vector<ReportPicture>{},
                                 {"The path: " + what + ", robot " + options.robot.robot.name, PathLead(result).dump()});
  result.files = WritePathFiles(c, po, best, result, plot, report.empty() ? "" : report[0].png);
  return result;
}

}  // namespace surfcap
