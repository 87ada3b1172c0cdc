#include "kinematics/planning/timed_path.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "kinematics/arms/inverse_kinematics.h"

namespace surfcap {

void TimedPathOptions::Check() const {
  if (!(clearance_m > 0) || !std::isfinite(clearance_m)) throw std::invalid_argument("the clearance must be > 0");
  if (!(max_tcp_accel_m_s2 >= 0) || !std::isfinite(max_tcp_accel_m_s2))
    throw std::invalid_argument("the TCP acceleration cap must be >= 0 (0: none)");
  if (!(commanded_feed_m_s >= 0) || !std::isfinite(commanded_feed_m_s))
    throw std::invalid_argument("the commanded feed must be >= 0 (0: none)");
}

namespace {

// Points closer than this along the path (m) are one grid point of the timing.
constexpr double kCoincident_m = 1e-9;

// The machined runs: maximal stretches of consecutive ok points with no gap inside.
std::vector<MachinedRun> FindRuns(const std::vector<PathPointInBase>& path, const PathFeed& feed) {
  // A joint jump (path_feed.h: a joint turning more than the jump threshold from one point to the next)
  // cannot be followed along the path: the run ends at rest there and a link (retract, joint move,
  // approach) takes the arm to the other side. (Timed as a run, its joint-space corner held the feed to
  // ~1e-9 m/s: 8e7 s for 27 points of WP2 at 4 mm with the part over the UR5's shoulder.)
  std::vector<char> jump_before(feed.points.size(), 0);
  for (const PathEvent& e : feed.events) {
    if (e.kind == PathEventKind::kJointJump && e.index >= 0 && e.index < static_cast<int>(jump_before.size()))
      jump_before[e.index] = 1;
  }
  std::vector<MachinedRun> runs;
  bool open = false;
  for (size_t i = 0; i < feed.points.size(); ++i) {
    const PathPointFeed& p = feed.points[i];
    if (p.status != PointStatus::kOk) {
      open = false;
      continue;
    }
    if (!open || path[i].gap_before || jump_before[i]) runs.emplace_back();
    open = true;
    MachinedRun& run = runs.back();
    if (!run.s_m.empty() && p.s_m - run.s_m.back() <= kCoincident_m) continue;  // merged into the previous
    run.points.push_back(static_cast<int>(i));
    run.s_m.push_back(p.s_m);
    run.q.push_back(p.q);
  }
  return runs;
}

void TimeRun(const std::vector<PathPointInBase>& path, const MotionLimits& limits, const TimedPathOptions& options,
             MachinedRun& run) {
  if (run.points.size() < 2) {  // one point: no motion
    run.timing.speed_m_s = {0};
    run.timing.t_s = {0};
    run.timing.active = {ActiveLimit::kRest};
    run.timing.active_joint = {-1};
    run.timing.dq_ds = run.timing.d2q_ds2 = {Joints::Zero()};
    run.timing.s_m = run.s_m;
    run.timing.q = run.q;
    run.timing.point_at = {0};
    return;
  }
  std::vector<double> cap;
  for (int i : run.points) cap.push_back(path[i].commanded_feed_m_s > 0 ? path[i].commanded_feed_m_s : options.commanded_feed_m_s);
  MotionLimits l = limits;
  l.max_tcp_accel_m_s2 = options.max_tcp_accel_m_s2;
  run.timing = TimeOptimalRun(run.s_m, run.q, cap, l);
}

// q moved by whole turns, joint by joint, to the representative nearest `near` within the limits.
Joints Nearest(const RobotModel& robot, Joints q, const Joints& near) {
  for (int j = 0; j < 6; ++j) {
    const double nearest = near[j] + std::remainder(q[j] - near[j], 2 * M_PI);
    for (double candidate : {nearest, nearest - 2 * M_PI, nearest + 2 * M_PI}) {
      if (candidate >= robot.lower_limit_rad[j] && candidate <= robot.upper_limit_rad[j]) {
        q[j] = candidate;
        break;
      }
    }
  }
  return q;
}

// The joints with the TCP moved by the clearance along the outward normal, on the path's branch.
std::optional<Joints> Retracted(const RobotModel& robot, Branch branch, const Joints& q, const Eigen::Vector3d& normal,
                                double clearance_m) {
  const Eigen::Isometry3d at = Eigen::Translation3d(clearance_m * normal) * TcpPose(robot, q);
  const std::optional<IkSolution> s = InverseKinematicsOnBranch(robot, at, branch);
  if (!s || s->status != IkStatus::kOk) return std::nullopt;
  return Nearest(robot, s->q, q);
}

PathLink Link(const RobotModel& robot, const std::vector<PathPointInBase>& path, const PathFeed& feed,
              const MotionLimits& limits, const TimedPathOptions& options, int from, int to) {
  PathLink link;
  link.from_point = from;
  link.to_point = to;
  for (int i = from + 1; i < to; ++i) link.across_unmachinable |= feed.points[i].status != PointStatus::kOk;
  const Joints& q_from = feed.points[from].q;
  const Joints& q_to = feed.points[to].q;
  const std::optional<Joints> up = Retracted(robot, feed.branch, q_from, path[from].surface.normal, options.clearance_m);
  const std::optional<Joints> down = Retracted(robot, feed.branch, q_to, path[to].surface.normal, options.clearance_m);
  link.retracted = up && down;
  if (link.retracted) {
    link.legs = {PlanJointMove(q_from, *up, limits), PlanJointMove(*up, *down, limits), PlanJointMove(*down, q_to, limits)};
  } else {
    link.legs = {PlanJointMove(q_from, q_to, limits)};
  }
  for (const JointMove& leg : link.legs) link.time_s += leg.time_s;
  return link;
}

// Per path point: time, feed and what binds, from the runs (coincident points share their first's).
void PerPoint(const PathFeed& feed, TimedPath& t) {
  const size_t n = feed.points.size();
  t.t_s.assign(n, -1);
  t.feed_m_s.assign(n, 0);
  t.active.assign(n, ActiveLimit::kRest);
  t.active_joint.assign(n, -1);
  for (const MachinedRun& run : t.runs) {
    for (size_t k = 0; k < run.points.size(); ++k) {
      const int last = k + 1 < run.points.size() ? run.points[k + 1] : run.points[k] + 1;
      for (int i = run.points[k]; i < last && i < static_cast<int>(n); ++i) {
        if (feed.points[i].status != PointStatus::kOk) break;
        const int g = run.timing.point_at[k];
        t.t_s[i] = run.start_s + run.timing.t_s[g];
        t.feed_m_s[i] = run.timing.speed_m_s[g];
        t.active[i] = run.timing.active[g];
        t.active_joint[i] = run.timing.active_joint[g];
      }
    }
  }
}

}  // namespace

MotionLimits MotionLimitsOf(const RobotModel& robot) {
  MotionLimits l;
  for (int j = 0; j < 6; ++j) {
    l.max_speed_rad_s[j] = robot.max_speed_rad_s[j];
    l.max_accel_rad_s2[j] = robot.max_accel_rad_s2[j];
  }
  return l;
}

TimedPath TimePath(const RobotModel& robot, const std::vector<PathPointInBase>& path, const PathFeed& feed,
                   const MotionLimits& limits, const TimedPathOptions& options) {
  limits.Check();
  options.Check();
  if (path.size() != feed.points.size()) throw std::invalid_argument("the path and its feeds differ in length");
  TimedPath t;
  t.limits = limits;
  t.limits.max_tcp_accel_m_s2 = options.max_tcp_accel_m_s2;
  t.runs = FindRuns(path, feed);
  tbb::parallel_for(size_t(0), t.runs.size(), [&](size_t r) { TimeRun(path, limits, options, t.runs[r]); });
  double clock = 0;
  for (size_t r = 0; r < t.runs.size(); ++r) {
    if (r > 0) {
      t.links.push_back(Link(robot, path, feed, limits, options, t.runs[r - 1].points.back(), t.runs[r].points.front()));
      t.links.back().start_s = clock;
      clock += t.links.back().time_s;
      t.link_time_s += t.links.back().time_s;
    }
    t.runs[r].start_s = clock;
    clock += t.runs[r].timing.time_s;
    t.machining_time_s += t.runs[r].timing.time_s;
    t.feasible = t.feasible && t.runs[r].timing.feasible;
  }
  t.cycle_time_s = clock;
  t.feasible = t.feasible && !t.runs.empty();
  PerPoint(feed, t);
  return t;
}

namespace {

TrajectorySample OnRun(const RobotModel& robot, const MachinedRun& run, double t_s) {
  TrajectorySample out;
  const RunSample r = SampleRun(run.timing, t_s - run.start_s);
  out.s_m = r.s_m;
  out.q = r.q, out.qd = r.qd, out.qdd = r.qdd;
  out.feed_m_s = r.speed_m_s;
  out.active = r.active;
  out.active_joint = r.active_joint;
  out.tcp_in_base_m = TcpPose(robot, r.q).translation();
  return out;
}

TrajectorySample OnLink(const RobotModel& robot, const PathLink& link, const PathFeed& feed, double t_s) {
  TrajectorySample out;
  out.link = true;
  double local = t_s - link.start_s;
  const double fraction = link.time_s > 0 ? std::clamp(local / link.time_s, 0.0, 1.0) : 0.0;
  out.s_m = feed.points[link.from_point].s_m + fraction * (feed.points[link.to_point].s_m - feed.points[link.from_point].s_m);
  for (size_t k = 0; k < link.legs.size(); ++k) {
    if (local <= link.legs[k].time_s || k + 1 == link.legs.size()) {
      SampleJointMove(link.legs[k], local, out.q, out.qd, out.qdd);
      break;
    }
    local -= link.legs[k].time_s;
  }
  out.tcp_in_base_m = TcpPose(robot, out.q).translation();
  out.feed_m_s = (GeometricJacobian(robot, out.q).topRows<3>() * out.qd).norm();
  return out;
}

}  // namespace

std::vector<TrajectorySample> SampleTimedPath(const RobotModel& robot, const TimedPath& timed, const PathFeed& feed,
                                              double period_s) {
  if (!(period_s > 0)) throw std::invalid_argument("the sampling period must be > 0");
  std::vector<TrajectorySample> samples;
  if (timed.runs.empty()) return samples;
  const double steps = std::floor(timed.cycle_time_s / period_s);
  if (!(steps <= kMaxTrajectorySamples)) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "the trajectory would hold %.3g samples (cycle %.6g s every %.6g s), over %.3g", steps,
                  timed.cycle_time_s, period_s, kMaxTrajectorySamples);
    throw std::length_error(text);
  }
  const long count = static_cast<long>(steps);
  size_t run = 0, link = 0;  // the run and the link at or after the current time
  for (long k = 0; k <= count + 1; ++k) {
    const double t = k <= count ? k * period_s : timed.cycle_time_s;
    if (k == count + 1 && !samples.empty() && samples.back().t_s >= t) break;  // the end is on the grid
    while (run + 1 < timed.runs.size() && t >= timed.runs[run + 1].start_s) ++run;
    while (link + 1 < timed.links.size() && t >= timed.links[link + 1].start_s) ++link;
    const MachinedRun& r = timed.runs[run];
    const bool on_run = t >= r.start_s && t <= r.start_s + r.timing.time_s;
    TrajectorySample s = on_run || timed.links.empty() ? OnRun(robot, r, t) : OnLink(robot, timed.links[link], feed, t);
    s.t_s = t;
    samples.push_back(s);
  }
  return samples;
}

}  // namespace surfcap
