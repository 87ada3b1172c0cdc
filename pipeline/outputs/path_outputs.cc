#include "pipeline/outputs/path_outputs.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "pipeline/outputs/colormap.h"
#include "pipeline/outputs/glyphs.h"

#ifndef SURFCAP_VERSION
#define SURFCAP_VERSION "dev"
#endif

namespace surfcap {

Rgba JointColour(int joint) {
  constexpr Rgba kColours[6] = {{31, 119, 180, 255}, {255, 127, 14, 255}, {44, 160, 44, 255},
                                {214, 39, 40, 255},  {148, 103, 189, 255}, {140, 86, 75, 255}};
  return kColours[std::clamp(joint, 0, 5)];
}

std::string PathTable(const std::vector<PathPointInBase>& path, const PathFeed& feed, const RobotModel& robot,
                      double commanded_feed_m_s) {
  std::string out =
      "index,s_mm,status,px,py,pz,tx,ty,tz,q1,q2,q3,q4,q5,q6,branch,feed_limit_m_s,feed_2norm_m_s,limiting_joint,"
      "qdot1,qdot2,qdot3,qdot4,qdot5,qdot6,commanded_feed_m_s,feasible,sigma_min_J,link\n";
  char cell[64];
  const auto add = [&](const char* format, double v) {
    std::snprintf(cell, sizeof cell, format, v);
    out += cell;
  };
  for (size_t i = 0; i < feed.points.size(); ++i) {
    const PathPointFeed& p = feed.points[i];
    const bool ok = p.status == PointStatus::kOk;
    const double commanded = path[i].commanded_feed_m_s > 0 ? path[i].commanded_feed_m_s : commanded_feed_m_s;
    out += std::to_string(i);
    add(",%.6f", p.s_m * 1e3);
    out += std::string(",") + PointStatusName(p.status);
    for (int k = 0; k < 3; ++k) add(",%.9g", path[i].surface.position_m[k]);
    for (int k = 0; k < 3; ++k) add(",%.9g", p.tangent_in_base[k]);
    for (int k = 0; k < 6; ++k) ok ? add(",%.12g", p.q[k]) : void(out += ",");
    out += "," + (ok ? BranchName(feed.branch, robot.structure) : std::string());
    ok ? add(",%.9g", p.feed_limit_m_s) : void(out += ",");
    ok ? add(",%.9g", p.feed_2norm_m_s) : void(out += ",");
    out += "," + (ok ? std::to_string(p.limiting_joint + 1) : std::string());
    for (int k = 0; k < 6; ++k) ok ? add(",%.9g", p.qdot_rad_s[k]) : void(out += ",");
    commanded > 0 ? add(",%.9g", commanded) : void(out += ",");
    out += ok && !(commanded > p.feed_limit_m_s) ? ",1" : ",0";
    add(",%.9g", p.sigma_min_J);
    out += path[i].gap_before ? ",1\n" : ",0\n";
  }
  return out;
}

PlyMesh PathRibbon(const std::vector<PathPoint>& points, const PathSurface& surface, const PathFeed& feed,
                   double metres_per_unit, double width_m, double lift_m, const std::array<double, 2>& range) {
  PlyMesh m;
  m.comments = {"surfcap " SURFCAP_VERSION ": the tool path as a ribbon coloured by the feed it can hold (viridis)",
                "feed range " + std::to_string(range[0]) + " .. " + std::to_string(range[1]) +
                    " m/s; grey where the robot cannot follow it; positions in the input unit"};
  const double span = range[1] > range[0] ? range[1] - range[0] : 1;
  for (size_t i = 1; i < points.size(); ++i) {
    if (points[i].gap_before) continue;
    const PathPointFeed &a = feed.points[i - 1], &b = feed.points[i];
    const bool ok = a.status == PointStatus::kOk && b.status == PointStatus::kOk;
    const Rgba colour = ok ? MapColour(ColourMap::kViridis,
                                       (std::min(a.feed_limit_m_s, b.feed_limit_m_s) - range[0]) / span)
                           : kNeutralGrey;
    const Eigen::Vector3d& n = surface.normals[points[i].nearest];
    AddSegmentRibbon(m, points[i - 1].position_m / metres_per_unit, points[i].position_m / metres_per_unit, n,
                     width_m / metres_per_unit, lift_m / metres_per_unit, colour);
  }
  return m;
}

LinePlotFigure PathFeedPlot(const PathFeed& feed, const std::vector<PathPointInBase>& path,
                            const std::string& title, double commanded_feed_m_s) {
  LinePlotFigure f;
  LineSeries limit, two_norm, commanded;
  limit.width = 2.5;
  two_norm.colour = {150, 150, 150, 255};
  two_norm.width = 1.2;
  commanded.colour = {0, 0, 0, 255};
  commanded.dashed = true;
  double top = 0;
  bool any_command = false;
  for (size_t i = 0; i < feed.points.size(); ++i) {
    const PathPointFeed& p = feed.points[i];
    const bool ok = p.status == PointStatus::kOk;
    const double nan = std::nan("");
    const bool broken = i > 0 && path[i].gap_before;  // a link: break every line before this point
    for (LineSeries* s : {&limit, &two_norm, &commanded}) {
      if (broken) s->x.push_back(p.s_m * 1e3), s->y.push_back(nan);
      s->x.push_back(p.s_m * 1e3);
    }
    limit.y.push_back(ok ? p.feed_limit_m_s : nan);
    two_norm.y.push_back(ok ? p.feed_2norm_m_s : nan);
    const double c = path[i].commanded_feed_m_s > 0 ? path[i].commanded_feed_m_s : commanded_feed_m_s;
    commanded.y.push_back(c > 0 ? c : nan);
    any_command = any_command || c > 0;
    if (broken) limit.segment_colours.push_back(JointColour(0));
    limit.segment_colours.push_back(ok ? JointColour(p.limiting_joint) : kNeutralGrey);
    if (ok) top = std::max({top, p.feed_limit_m_s, p.feed_2norm_m_s});
    if (c > 0) top = std::max(top, c);
  }
  f.series = {two_norm, limit};
  if (any_command) f.series.push_back(commanded);
  f.title = {title, "feed along the path tangent under the joint speed limits, coloured by the joint that limits it"};
  const double length_mm = feed.points.empty() ? 1 : std::max(feed.points.back().s_m * 1e3, 1e-3);
  f.x = {"arc length along the path (mm)", 0, length_mm};
  f.y = {"feed (m/s)", 0, top > 0 ? 1.05 * top : 1};
  for (int j = 0; j < 6; ++j)
    f.legend.push_back({LegendEntry::Mark::kLine, JointColour(j), "feed limit, joint " + std::to_string(j + 1) + " at its speed limit"});
  f.legend.push_back({LegendEntry::Mark::kLine, two_norm.colour, "the paper's figure 1/||J_C# t|| (joint speeds of 2-norm 1 rad/s)"});
  if (any_command) f.legend.push_back({LegendEntry::Mark::kLine, commanded.colour, "commanded feed (dashed)"});
  f.footnote = "gaps: links between raster lines, or points the robot cannot reach on the branch (see NAME_path.csv)";
  return f;
}

}  // namespace surfcap
