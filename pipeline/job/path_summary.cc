// What `surfcap path` says about a path in NAME_path_summary.json and at the top of its report: the
// totals, the events, the timing (cycle, machining, link and velocity-only times, the limits, what
// binds) and, for --raster best, every angle.
#include "pipeline/job/path_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "pipeline/outputs/path_outputs.h"

namespace surfcap {
namespace {

using Json = nlohmann::ordered_json;
constexpr double kDeg = M_PI / 180;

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
  // The cycle covers the machinable points only: feasible only where every point is one of them.
  j["timed_points"] = r.feed.ok_points;
  j["untimed_points"] = static_cast<long>(r.feed.points.size()) - r.feed.ok_points;
  j["feasible"] = t.feasible && r.feed.ok_points == static_cast<int>(r.feed.points.size());
  return j;
}

}  // namespace

Json PathSummaryJson(const PathJobResult& r, const PathJobOptions& po, const std::vector<PathPointInBase>& path,
                     const RobotModel& robot) {
  const PathFeed& f = r.feed;
  Json j;
  j["source"] = po.path_file.empty() ? Json("raster") : Json(po.path_file);
  if (r.angle_deg) {
    j["raster_angle_deg"] = *r.angle_deg;
    j["raster_step_mm"] = po.step_m * 1e3;
  }
  j["tool_axis"] = po.tool_axis_from_file
                       ? "file (the path file's i, j, k; feeds from the joints' steps along the path)"
                       : "surface normal";
  if (r.file_tool_axes) {
    j["file_tool_axes"] = {
        {"points", r.file_tool_axes->points},
        {"deviation_from_normal_median_deg", r.file_tool_axes->median_deg},
        {"deviation_from_normal_p95_deg", r.file_tool_axes->p95_deg},
        {"deviation_from_normal_max_deg", r.file_tool_axes->max_deg},
        {"note", po.tool_axis_from_file
                     ? "the file's i, j, k against the surface normal; the tool takes the "
                       "file's axes (--tool-axis file)"
                     : "the file's i, j, k against the surface normal; surfcap holds the tool "
                       "normal to the surface (its feeds and times are for that axis; "
                       "--tool-axis file takes the file's)"}};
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

namespace {

std::string SecondsText(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", s);
  return text;
}

}  // namespace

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
  const PathCollisionReport& c = r.collisions;
  if (r.timed && !c.checked) {
    j["collisions"] = c.note;
  } else if (r.timed) {
    std::string text =
        std::to_string(c.found.events.size()) + " in " + std::to_string(c.found.samples) + " samples";
    for (size_t i = 0; i < c.found.events.size() && i < 5; ++i) {
      char event[128];
      std::snprintf(event, sizeof event, "%s %s into the %s at t = %.2f s (%.1f mm deep)", i ? ";" : ":",
                    c.found.events[i].link.c_str(), CollisionObjectName(c.found.events[i].object), c.t_s[i],
                    c.found.events[i].depth_m * 1e3);
      text += event;
    }
    j["collisions"] =
        text + (c.found.events.size() > 5 ? " ... (NAME_collisions.ply, NAME_path_summary.json)" : "");
  }
  return j;
}

}  // namespace surfcap
