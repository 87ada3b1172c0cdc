#include "pipeline/outputs/robot_maps.h"

#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cstdio>
#include <functional>

#include "kinematics/method/ellipse_verification.h"
#include "pipeline/io/text_format.h"
#include "pipeline/outputs/map_picture.h"

#ifndef SURFCAP_VERSION
#define SURFCAP_VERSION "dev"
#endif

namespace surfcap {
namespace {

struct Glyphs {
  PlyMesh ellipses, verification;
  double worst_misfit = 0;
};

// The ellipses of J_C# and the verification vectors of eq. 68 at `glyph_points`, in the part frame.
Glyphs VelocityGlyphs(const MapSources& sources, const RobotMapSources& robot,
                      const std::vector<int>& glyph_points, const GlyphLayout& layout, double scale) {
  const double m = sources.metres_per_unit;
  const Eigen::Matrix3d part_from_base = robot.base_from_part.linear().transpose();
  Glyphs g;
  g.ellipses.comments = {"surfcap " SURFCAP_VERSION ": manipulability ellipses of J_C# (paper Figs. 8-9)",
                         "semi-axes 1/sigma_i (m/s per rad/s) times scale " + JsonNumber(scale) +
                             " m per (m/s); positions in " + sources.unit};
  g.verification.comments = {"surfcap " SURFCAP_VERSION ": verification vectors of eq. 68 (paper Fig. 11)",
                             "8 directions per ellipse, length 1/||J_C# u|| times scale " +
                                 JsonNumber(scale) + "; they end on the ellipses"};
  for (int v : glyph_points) {
    const PointKinematics& k = robot.points[v];
    const MongeFrame& f = sources.analysis.points[v].frame;
    const Eigen::Vector3d minor = part_from_base * k.ellipse.minor_axis,
                          major = part_from_base * k.ellipse.major_axis;
    const Eigen::Vector3d a = minor * k.ellipse.minor_m_s() * scale;
    const Eigen::Vector3d b = major * k.ellipse.major_m_s() * scale;
    const Eigen::Vector3d c = f.position_m / m;
    AddEllipseRibbon(g.ellipses, c, a / m, b / m, f.normal, layout.width_m / m, layout.lift_m / m,
                     {20, 20, 20, 255});
    for (const VerificationVector& u : VerifyEllipse(k.JC, k.ellipse)) {
      g.worst_misfit = std::max(g.worst_misfit, u.relative_misfit);
      const Eigen::Vector3d tip = c + (part_from_base * u.direction_in_base) * u.speed_m_s * scale / m;
      AddSegmentRibbon(g.verification, c, tip, f.normal, 0.5 * layout.width_m / m, 2 * layout.lift_m / m,
                       {255, 160, 200, 255});
    }
  }
  return g;
}

// The velocity-ellipse scale: as given, or the 90th percentile of the drawn major semi-axes fills
// 0.45 spacing.
double VelocityGlyphScale(const MapSources& sources, const RobotMapSources& robot,
                          const std::vector<int>& points, double spacing_m) {
  if (sources.glyphs.velocity_scale != 0) return sources.glyphs.velocity_scale;
  std::vector<double> major;
  for (int v : points) major.push_back(robot.points[v].capability.major_m_s);
  const double major90 = Percentile(major, 0.9);
  return major90 > 0 ? 0.45 * spacing_m / major90 : 0.05;
}

}  // namespace

RobotMaps WriteRobotMaps(ParallelWriter& writer, const MapSources& sources, const RobotMapSources& robot,
                         const GlyphLayout& layout, const std::string& prefix, PlyMesh (&spare_meshes)[2],
                         const SurfaceView* view) {
  const int n = sources.samples.VertexCount();
  std::vector<bool> ok(n, false);
  for (int v = 0; v < n; ++v) ok[v] = robot.points[v].status == PointStatus::kOk;
  const auto capability = [&](int v) -> const Capability& { return robot.points[v].capability; };
  const Values cap = MapValues(ok, [&](int v) { return capability(v).capability_m_s; });
  const Values feed = MapValues(ok, [&](int v) { return capability(v).feed_min_m_s; });
  // As for H and K: statistics first, then the colour ranges.
  Values ok_cap = OkValues(ok, [&](int v) { return cap[v]; });
  Values ok_feed_min = OkValues(ok, [&](int v) { return feed[v]; });
  RobotMaps out;
  tbb::parallel_invoke(
      [&] { out.capability_m_s = StatsOf(ok_cap); }, [&] { out.feed_min_m_s = StatsOf(ok_feed_min); },
      [&] { out.minor_m_s = OkStats(ok, [&](int v) { return capability(v).minor_m_s; }); },
      [&] { out.major_m_s = OkStats(ok, [&](int v) { return capability(v).major_m_s; }); },
      [&] { out.feed_max_m_s = OkStats(ok, [&](int v) { return capability(v).feed_max_m_s; }); },
      [&] { out.sigma_min_J = OkStats(ok, [&](int v) { return robot.points[v].sigma_min_J; }); });
  const std::string note = "robot " + robot.robot_name + "; grey = not ok (see status)";
  PlyMesh &velocity_mesh = spare_meshes[0], &feed_mesh = spare_meshes[1];
  const std::array<double, 2> cap_range =
      MakeScalarMap(velocity_mesh, sources, cap, ok, ok_cap, ColourMap::kViridis,
                    {"velocity capability (paper Fig. 10)",
                     "mean semi-axis of the J_C# ellipse, m/s per rad/s of joint-speed 2-norm",
                     "m/s per rad/s",
                     {note}});
  writer.Ply(prefix + "_velocity.ply", velocity_mesh);
  const std::array<double, 2> feed_range =
      MakeScalarMap(feed_mesh, sources, feed, ok, ok_feed_min, ColourMap::kViridis,
                    {"feed safe in every tangent direction",
                     "min over directions u of 1/||W^-1 J_C# u||_inf, m/s, W = joint speed limits",
                     "m/s",
                     {note}});
  writer.Ply(prefix + "_feed.ply", feed_mesh);

  const std::vector<int> glyph_points =
      EvenlySpacedSubset(sources.samples.positions_m, ok, layout.spacing_m, sources.approach);
  out.velocity_scale = VelocityGlyphScale(sources, robot, glyph_points, layout.spacing_m);
  const Glyphs glyphs = VelocityGlyphs(sources, robot, glyph_points, layout, out.velocity_scale);
  out.worst_verification_misfit = glyphs.worst_misfit;
  writer.Ply(prefix + "_velocity_ellipses.ply", glyphs.ellipses);
  writer.Ply(prefix + "_verification.ply", glyphs.verification);
  if (view && (sources.write_png || sources.report_pictures)) {
    const int not_ok = n - out.capability_m_s.count;
    const std::string setup = "robot " + robot.robot_name + ", branch " + robot.branch;
    MapPicture picture;
    picture.base_in_part_m = robot.base_from_part.inverse().translation();
    picture.legend = {NotOkLegend(not_ok, "not ok (grey; NAME_points.csv status says why)")};
    MapPicture velocity = picture, feed_picture = picture;
    velocity.title = {sources.part_name + ": velocity capability (paper Fig. 10)",
                      "mean semi-axis of the J_C# ellipse, per rad/s of joint-speed 2-norm; " + setup};
    feed_picture.title = {sources.part_name + ": feed safe in every tangent direction",
                          "under the joint speed limits, min over directions u of 1/||W^-1 J_C# u||_inf; " + setup};
    if (out.capability_m_s.count == 0) {
      velocity.centre_note = feed_picture.centre_note =
          "no point is ok: the summary's status counts and warnings say why";
    } else {
      velocity.colour_bar = ColourBar{ColourMap::kViridis, cap_range, "velocity capability (m/s per rad/s)"};
      feed_picture.colour_bar = ColourBar{ColourMap::kViridis, feed_range, "feed (m/s)"};
    }
    char scale[160];
    std::snprintf(scale, sizeof scale, "J_C# ellipses (paper Figs. 8-9): 1 %s of semi-axis = %.3g m/s per rad/s",
                  sources.unit.c_str(), sources.metres_per_unit / out.velocity_scale);
    velocity.legend.push_back({LegendEntry::Mark::kLine, {20, 20, 20, 255}, scale});
    velocity.legend.push_back({LegendEntry::Mark::kLine, {255, 160, 200, 255},
                               "eq. 68 check vectors (paper Fig. 11): 8 directions, they end on the ellipse"});
    const bool values = out.capability_m_s.count > 0;
    if (sources.report_pictures) out.pictures.resize(values ? 4 : 2);
    const auto slot = [&](int i) { return sources.report_pictures ? &out.pictures[i] : nullptr; };
    WriteMapPicture(writer, prefix + "_velocity", sources, slot(0),
                    "velocity capability with the J_C# ellipses and the eq. 68 check vectors", [&, velocity] {
                      return MapPictureFigure(*view, velocity_mesh.colours, {&glyphs.ellipses, &glyphs.verification},
                                              sources.unit, sources.metres_per_unit, velocity);
                    });
    WriteMapPicture(writer, prefix + "_feed", sources, slot(1),
                    "feed safe in every tangent direction under the joint speed limits", [&, feed_picture] {
                      return MapPictureFigure(*view, feed_mesh.colours, {}, sources.unit, sources.metres_per_unit,
                                              feed_picture);
                    });
    if (sources.report_pictures && values) {
      const std::string points = ", " + std::to_string(out.capability_m_s.count) + " points ok";
      out.pictures[2] = HistogramPicture("distribution of the velocity capability",
                                         sources.part_name + ": velocity capability" + points,
                                         "velocity capability (m/s per rad/s)", cap, ok, cap_range,
                                         ColourMap::kViridis);
      out.pictures[3] = HistogramPicture("distribution of the feed safe in every direction",
                                         sources.part_name + ": feed safe in every tangent direction" + points,
                                         "feed (m/s)", feed, ok, feed_range, ColourMap::kViridis);
    }
  }
  writer.Flush();
  return out;
}

}  // namespace surfcap
