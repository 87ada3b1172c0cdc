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
                      double commanded_feed_m_s, const TimedPath* timed) {
  std::string out =
      "index,s_mm,status,px,py,pz,tx,ty,tz,q1,q2,q3,q4,q5,q6,branch,feed_limit_m_s,feed_2norm_m_s,limiting_joint,"
      "qdot1,qdot2,qdot3,qdot4,qdot5,qdot6,commanded_feed_m_s,feasible,sigma_min_J,link";
  out += timed ? ",t_s,feed_timed_m_s\n" : "\n";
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
    out += path[i].gap_before ? ",1" : ",0";
    if (timed && timed->t_s[i] >= 0) {
      add(",%.9g", timed->t_s[i]);
      add(",%.9g", timed->feed_m_s[i]);
    } else if (timed) {
      out += ",,";
    }
    out += "\n";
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
                            const std::string& title, double commanded_feed_m_s, const TimedPath* timed) {
  LinePlotFigure f;
  LineSeries limit, two_norm, commanded, timed_feed;
  timed_feed.colour = {0, 0, 0, 255};
  timed_feed.width = 1.6;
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
    for (LineSeries* s : {&limit, &two_norm, &commanded, &timed_feed}) {
      if (broken) s->x.push_back(p.s_m * 1e3), s->y.push_back(nan);
      s->x.push_back(p.s_m * 1e3);
    }
    timed_feed.y.push_back(timed && timed->t_s[i] >= 0 ? timed->feed_m_s[i] : nan);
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
  if (timed) f.series.push_back(timed_feed);
  f.title = {title, timed ? "feed under the joint speed limits (coloured by the joint that limits it) and the timed feed "
                            "under the acceleration limits too (black)"
                          : "feed along the path tangent under the joint speed limits, coloured by the joint that limits it"};
  const double length_mm = feed.points.empty() ? 1 : std::max(feed.points.back().s_m * 1e3, 1e-3);
  f.x = {"arc length along the path (mm)", 0, length_mm};
  f.y = {"feed (m/s)", 0, top > 0 ? 1.05 * top : 1};
  for (int j = 0; j < 6; ++j)
    f.legend.push_back({LegendEntry::Mark::kLine, JointColour(j), "feed limit, joint " + std::to_string(j + 1) + " at its speed limit"});
  f.legend.push_back({LegendEntry::Mark::kLine, two_norm.colour, "the paper's figure 1/||J_C# t|| (joint speeds of 2-norm 1 rad/s)"});
  if (any_command) f.legend.push_back({LegendEntry::Mark::kLine, commanded.colour, "commanded feed (dashed)"});
  if (timed) {
    f.legend.push_back({LegendEntry::Mark::kLine, timed_feed.colour,
                        "timed feed: joint speed and acceleration limits, each run from rest to rest"});
  }
  f.footnote = "gaps: links between raster lines, or points the robot cannot reach on the branch (see NAME_path.csv)";
  return f;
}

std::string ActiveLimitLabel(ActiveLimit limit, int joint) {
  std::string label = ActiveLimitName(limit);
  if (joint >= 0) label += "_" + std::to_string(joint + 1);
  return label;
}

std::string TrajectoryTable(const std::vector<TrajectorySample>& samples) {
  std::string out = "t_s,s_mm,segment";
  for (const char* name : {"q", "qd", "qdd"}) {
    for (int j = 1; j <= 6; ++j) out += std::string(",") + name + std::to_string(j);
  }
  out += ",px,py,pz,feed_m_s,active\n";
  char cell[64];
  const auto add = [&](const char* format, double v) {
    std::snprintf(cell, sizeof cell, format, v);
    out += cell;
  };
  for (const TrajectorySample& s : samples) {
    add("%.6f", s.t_s);
    add(",%.6f", s.s_m * 1e3);
    out += s.link ? ",link" : ",machining";
    for (const Joints* v : {&s.q, &s.qd, &s.qdd}) {
      for (int j = 0; j < 6; ++j) add(",%.12g", (*v)[j]);
    }
    for (int k = 0; k < 3; ++k) add(",%.9g", s.tcp_in_base_m[k]);
    add(",%.9g", s.feed_m_s);
    out += "," + (s.link ? std::string("link") : ActiveLimitLabel(s.active, s.active_joint)) + "\n";
  }
  return out;
}

LinePlotFigure PathTimePlot(const std::vector<TrajectorySample>& samples, const std::string& title) {
  LinePlotFigure f;
  LineSeries feed;
  feed.width = 2;
  double top = 0;
  for (const TrajectorySample& s : samples) {
    feed.x.push_back(s.t_s);
    feed.y.push_back(s.feed_m_s);
    feed.segment_colours.push_back(s.link ? kNeutralGrey
                                   : s.active_joint >= 0 ? JointColour(s.active_joint)
                                                         : Rgba{0, 0, 0, 255});
    top = std::max(top, s.feed_m_s);
  }
  f.series = {feed};
  f.title = {title, "the timed feed (machining) and the TCP's speed (links, grey), against time"};
  f.x = {"time (s)", 0, samples.empty() ? 1 : std::max(samples.back().t_s, 1e-6)};
  f.y = {"feed (m/s)", 0, top > 0 ? 1.05 * top : 1};
  for (int j = 0; j < 6; ++j)
    f.legend.push_back({LegendEntry::Mark::kLine, JointColour(j), "joint " + std::to_string(j + 1) + " at its speed or acceleration limit"});
  f.legend.push_back({LegendEntry::Mark::kLine, {0, 0, 0, 255}, "the commanded feed or the TCP acceleration cap"});
  f.legend.push_back({LegendEntry::Mark::kLine, kNeutralGrey, "links: retract, joint move, approach"});
  f.footnote = "every machined run starts and ends at rest; NAME_trajectory.csv has the samples";
  return f;
}

}  // namespace surfcap
