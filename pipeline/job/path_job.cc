#include "pipeline/job/path_job.h"

#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "kinematics/placement/part_placement.h"
#include "pipeline/io/errors.h"
#include "pipeline/io/file_io.h"
#include "pipeline/io/input_validation.h"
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

// Each path point with its nearest sample's frame, in the base frame.
std::vector<PathPointInBase> PathInBase(const std::vector<PathPoint>& points, const PathSurface& surface,
                                    const SurfaceAnalysis& analysis, const Eigen::Isometry3d& base_from_part,
                                    const std::vector<double>& feed_m_s) {
  std::vector<PathPointInBase> out;
  for (size_t i = 0; i < points.size(); ++i) {
    SurfaceFrame f = FullFrame(analysis.points[surface.sample[points[i].nearest]]);
    f.position_m = points[i].position_m;  // on the nearest point's tangent plane, with its frame
    out.push_back({InBase(f, base_from_part), points[i].gap_before,
                   i < feed_m_s.size() ? feed_m_s[i] : 0.0});
  }
  return out;
}

struct PathRun {
  std::vector<PathPoint> points;
  std::vector<PathPointInBase> in_base;
  PathFeed feed;
};

// Lower is better: every point ok first, then the higher share of ok points, then the shorter time.
bool Faster(const PathFeed& a, const PathFeed& b) {
  const double share_a = a.points.empty() ? 0 : static_cast<double>(a.ok_points) / a.points.size();
  const double share_b = b.points.empty() ? 0 : static_cast<double>(b.ok_points) / b.points.size();
  if (share_a != share_b) return share_a > share_b;
  return a.time_profile_s < b.time_profile_s;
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
  j["note"] = "times: machined segments with both ends ok, at the joint-speed limit feed (capped by the commanded "
              "feed); links between raster lines and acceleration limits are not included";
  j["events"] = EventsJson(f, path);
  if (!r.angles.empty()) {
    Json angles = Json::array();
    for (const RasterAngle& a : r.angles)
      angles.push_back({{"angle_deg", a.angle_deg}, {"points", a.points}, {"ok_points", a.ok_points},
                        {"length_mm", a.length_m * 1e3}, {"time_profile_s", a.time_profile_s}});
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
};

PathRun Analyse(const PathContext& c, std::vector<PathPoint> points, const std::vector<double>& feed_m_s) {
  const RobotJobOptions& ro = c.options.robot;
  PathRun r;
  r.points = std::move(points);
  r.in_base = PathInBase(r.points, c.surface, c.part.surface.analysis, c.base_from_part, feed_m_s);
  const Branch branch = ro.branch.policy == BranchPolicy::kNamed ? ro.branch.named
                                                                : MostReachedPathBranch(ro.robot, r.in_base, ro.point);
  r.feed = AnalyzePathFeed(ro.robot, r.in_base, branch, c.feed);
  return r;
}

// The file's path, snapped onto the surface (InputError naming the line where it is not on it).
PathRun FilePath(const PathContext& c, const PathCsv& csv, const PathJobOptions& po) {
  std::vector<Eigen::Vector3d> points_m;
  for (const Eigen::Vector3d& p : csv.points) points_m.push_back(p * c.metres_per_unit);
  std::vector<double> feed_m_s;
  for (double f : csv.feed_mm_s) feed_m_s.push_back(f * 1e-3);
  try {
    return Analyse(c, SnapPathToSurface(c.surface, points_m, po.snap, csv.lines), feed_m_s);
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
                               r.feed.length_m});
    if (best.points.empty() || Faster(r.feed, best.feed)) {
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
  files.Add(prefix + "_path.csv", PathTable(best.in_base, best.feed, options.robot.robot, po.commanded_feed_m_s));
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

}  // namespace

PathJobResult RunPathJob(const JobOptions& requested, const PathJobOptions& po) {
  JobOptions options = requested;
  CheckJobOptions(options);
  PathFeedOptions feed = po.feed;
  feed.point = options.robot.point;
  feed.commanded_feed_m_s = po.commanded_feed_m_s;
  try {
    feed.Check();
  } catch (const std::invalid_argument& e) {
    throw SurfcapError(kExitUsage, e.what());
  }
  if (po.path_file.empty() && !(po.step_m > 0)) throw SurfcapError(kExitUsage, "--step must be > 0 mm");
  std::optional<tbb::global_control> limit;
  if (options.surface.threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, options.surface.threads);

  // A bad path file fails before any work.
  PathCsv csv;
  if (!po.path_file.empty()) csv = ParsePathCsv(po.path_file, ReadWholeFile(po.path_file));

  const AnalysedPart part = LoadAndAnalyse(options);
  options = part.options;
  feed.point = options.robot.point;
  const PathSurface surface = OkSurface(part.surface.analysis);
  const PartBounds bounds = BoundsOf(part.loaded.samples.positions_m);
  const PathContext c{options, part, surface, BaseFromPart(options.robot.placement, bounds.lo, bounds.hi), feed,
                      MetresPerUnit(IsCadFormat(part.loaded.info.format) ? LengthUnit::kMillimetre : options.unit)};
  PathJobResult result;
  const PathRun best = po.path_file.empty() ? BestRaster(c, po, result) : FilePath(c, csv, po);
  if (best.points.empty()) throw InputError(options.input, "the raster has no point on the analysed surface");
  result.feed = best.feed;

  const std::string what = result.angle_deg
                               ? "raster at " + std::to_string(static_cast<int>(*result.angle_deg)) + " deg"
                               : std::string("path");
  const LinePlotFigure plot = PathFeedPlot(
      best.feed, best.in_base, OutputName(options) + ": feed along the " + what + ", robot " + options.robot.robot.name,
      po.commanded_feed_m_s);
  std::vector<ReportPicture> report;
  if (options.write_report || options.write_png) {
    const std::string file = OutputPrefix(options) + "_path_feed." + PlotFormatName(options.plot_format);
    report.push_back({"feed along the path", options.write_png ? file : "", DrawLinePlot(plot, PlotFormat::kPng)});
  }
  result.analysis = RunJobOnPart(options, part, options.write_report ? report : std::vector<ReportPicture>{});
  result.files = WritePathFiles(c, po, best, result, plot, report.empty() ? "" : report[0].png);
  return result;
}

}  // namespace surfcap
