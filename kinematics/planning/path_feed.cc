#include "kinematics/planning/path_feed.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kinematics/method/tool_pose.h"

namespace surfcap {

void PathFeedOptions::Check() const {
  point.Check();
  if (!(commanded_feed_m_s >= 0) || !std::isfinite(commanded_feed_m_s))
    throw std::invalid_argument("the commanded feed must be >= 0 m/s");
  if (!(max_joint_step_rad > 0)) throw std::invalid_argument("the joint jump threshold must be > 0");
  if (!(near_singular_factor >= 1)) throw std::invalid_argument("the near-singular factor must be >= 1");
}

const char* PathEventName(PathEventKind kind) {
  switch (kind) {
    case PathEventKind::kJointJump: return "joint_jump";
    case PathEventKind::kOutsideJointLimits: return "outside_joint_limits";
    case PathEventKind::kUnreachable: return "unreachable";
    case PathEventKind::kSingular: return "singular";
    case PathEventKind::kNearSingular: return "near_singular";
  }
  return "unknown";
}

namespace {

double Commanded(const PathPointInBase& p, const PathFeedOptions& options) {
  return p.commanded_feed_m_s > 0 ? p.commanded_feed_m_s : options.commanded_feed_m_s;
}

// Arc length and the unit tangent at every point: the chord through its neighbours in the same run
// (links split runs), projected onto the tangent plane.
void ArcLengthAndTangents(const std::vector<PathPointInBase>& path, std::vector<PathPointFeed>& out) {
  const int n = static_cast<int>(path.size());
  for (int i = 1; i < n; ++i)
    out[i].s_m = out[i - 1].s_m + (path[i].surface.position_m - path[i - 1].surface.position_m).norm();
  for (int i = 0; i < n; ++i) {
    const int prev = i > 0 && !path[i].gap_before ? i - 1 : i;
    const int next = i + 1 < n && !path[i + 1].gap_before ? i + 1 : i;
    const Eigen::Vector3d& normal = path[i].surface.normal;
    Eigen::Vector3d chord = path[next].surface.position_m - path[prev].surface.position_m;
    chord -= chord.dot(normal) * normal;
    out[i].tangent_in_base = chord.norm() > 0 ? chord.normalized() : Eigen::Vector3d::Zero();
  }
}

// The tool's x axis at every point: the roll reference's at the first point, then carried by the
// smallest rotation from each normal to the next (no spin about the tool axis).
std::vector<Eigen::Vector3d> TransportedToolX(const std::vector<PathPointInBase>& path,
                                              const PointKinematicsOptions& options) {
  std::vector<Eigen::Vector3d> x(path.size());
  if (path.empty()) return x;
  Eigen::Isometry3d first = ToolPoseAtSurfacePoint(path[0].surface.position_m, path[0].surface.normal,
                                                   options.roll_reference_in_base);
  x[0] = (first.linear() * Eigen::AngleAxisd(options.tool_roll_rad, Eigen::Vector3d::UnitZ())).col(0);
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector3d& n = path[i].surface.normal;
    Eigen::Vector3d v = Eigen::Quaterniond::FromTwoVectors(path[i - 1].surface.normal, n) * x[i - 1];
    v -= v.dot(n) * n;  // against drift
    x[i] = v.normalized();
  }
  return x;
}

// The feeds that joint rates per unit feed (rad/s per m/s) allow.
void FeedFromRates(const RobotModel& robot, const Joints& rate, double commanded, PathPointFeed& p) {
  double worst = 0;
  for (int j = 0; j < 6; ++j) {
    const double r = std::abs(rate[j]) / robot.max_speed_rad_s[j];
    if (r > worst) worst = r, p.limiting_joint = j;
  }
  if (!(worst > 0) || !(rate.norm() > 0)) {
    p.status = PointStatus::kSingular;  // no tangent (a repeated point) or a degenerate J_C#
    p.limiting_joint = -1;
    return;
  }
  p.feed_limit_m_s = 1 / worst;
  p.feed_2norm_m_s = 1 / rate.norm();
  const double feed = commanded > 0 ? std::min(commanded, p.feed_limit_m_s) : p.feed_limit_m_s;
  p.qdot_rad_s = rate * feed;
}

bool HasGivenAxis(const PathPointInBase& p) { return p.tool_axis_in_base.squaredNorm() > 0; }

// The path with each given tool axis in place of the normal (the tool's poses), in `storage`; the
// path itself where it gives none.
const std::vector<PathPointInBase>& Posed(const std::vector<PathPointInBase>& path,
                                          std::vector<PathPointInBase>& storage) {
  if (std::none_of(path.begin(), path.end(), HasGivenAxis)) return path;
  storage = path;
  for (PathPointInBase& p : storage) {
    if (HasGivenAxis(p)) p.surface.normal = p.tool_axis_in_base.normalized();
  }
  return storage;
}

// Points with a given tool axis: joint rates per unit feed from the joints of their ok neighbours in
// the run (central differences in s; one-sided at a run's ends), after unwrapping.
void FeedFromJointSteps(const RobotModel& robot, const std::vector<PathPointInBase>& path,
                        const PathFeedOptions& options, PathFeed& r) {
  const int n = static_cast<int>(path.size());
  const auto ok = [&](int i) { return i >= 0 && i < n && r.points[i].status == PointStatus::kOk; };
  for (int i = 0; i < n; ++i) {
    PathPointFeed& p = r.points[i];
    if (!HasGivenAxis(path[i]) || p.status != PointStatus::kOk) continue;
    const int prev = i > 0 && !path[i].gap_before && ok(i - 1) ? i - 1 : i;
    const int next = i + 1 < n && !path[i + 1].gap_before && ok(i + 1) ? i + 1 : i;
    const double ds = r.points[next].s_m - r.points[prev].s_m;
    if (!(ds > 0)) {
      p.status = PointStatus::kSingular;  // no neighbour to move to: no rate along the path
      continue;
    }
    FeedFromRates(robot, (r.points[next].q - r.points[prev].q) / ds, Commanded(path[i], options), p);
  }
}

// Each ok point's joints moved by whole turns to the values nearest the previous ok point's that the
// joint limits allow: IK reports angles in one canonical range, but a joint with a range over one turn
// (UR arms: +-360 deg) passes through the range's ends without a jump. J_C# does not change.
void UnwrapJoints(const RobotModel& robot, const std::vector<PathPointInBase>& path, PathFeed& r) {
  const Joints* previous = nullptr;
  for (size_t i = 0; i < r.points.size(); ++i) {
    PathPointFeed& p = r.points[i];
    if (p.status != PointStatus::kOk) continue;
    if (previous && !path[i].gap_before) {
      for (int j = 0; j < 6; ++j) {
        const double nearest = (*previous)[j] + std::remainder(p.q[j] - (*previous)[j], 2 * M_PI);
        for (double candidate : {nearest, nearest - 2 * M_PI, nearest + 2 * M_PI}) {
          if (candidate >= robot.lower_limit_rad[j] && candidate <= robot.upper_limit_rad[j]) {
            p.q[j] = candidate;
            break;
          }
        }
      }
    }
    previous = &p.q;
  }
}

// Joint jumps between consecutive ok points, and the first point of each run of one status.
void FindEvents(const std::vector<PathPointInBase>& path, const PathFeedOptions& options, PathFeed& r) {
  const double near = options.near_singular_factor * options.point.singular_threshold;
  PointStatus previous = PointStatus::kOk;
  bool was_near = false;
  for (size_t i = 0; i < r.points.size(); ++i) {
    const PathPointFeed& p = r.points[i];
    if (p.status != PointStatus::kOk && p.status != previous) {
      const PathEventKind kind = p.status == PointStatus::kOutsideJointLimits ? PathEventKind::kOutsideJointLimits
                                 : p.status == PointStatus::kSingular         ? PathEventKind::kSingular
                                                                              : PathEventKind::kUnreachable;
      r.events.push_back({kind, static_cast<int>(i), -1, p.sigma_min_J});
    }
    const bool is_near = p.status == PointStatus::kOk && p.sigma_min_J < near;
    if (is_near && !was_near) r.events.push_back({PathEventKind::kNearSingular, static_cast<int>(i), -1, p.sigma_min_J});
    was_near = is_near;
    if (i > 0 && !path[i].gap_before && p.status == PointStatus::kOk && r.points[i - 1].status == PointStatus::kOk) {
      const Joints step = (p.q - r.points[i - 1].q).cwiseAbs();
      int joint = 0;
      const double jump = step.maxCoeff(&joint);
      if (jump > options.max_joint_step_rad) r.events.push_back({PathEventKind::kJointJump, static_cast<int>(i), joint, jump});
    }
    previous = p.status;
  }
}

void Totals(const std::vector<PathPointInBase>& path, const PathFeedOptions& options, PathFeed& r) {
  const auto feed = [&](size_t i) {
    const double commanded = Commanded(path[i], options);
    const double limit = r.points[i].feed_limit_m_s;
    return commanded > 0 ? std::min(commanded, limit) : limit;
  };
  r.min_feed_m_s = 0;
  bool first = true, held = true;
  for (size_t i = 0; i < r.points.size(); ++i) {
    const PathPointFeed& p = r.points[i];
    r.links += i > 0 && path[i].gap_before;
    if (p.status != PointStatus::kOk) continue;
    ++r.ok_points;
    r.min_feed_m_s = first ? feed(i) : std::min(r.min_feed_m_s, feed(i));
    first = false;
    held = held && !(Commanded(path[i], options) > p.feed_limit_m_s);
  }
  for (size_t i = 1; i < r.points.size(); ++i) {
    if (path[i].gap_before) continue;
    const double ds = r.points[i].s_m - r.points[i - 1].s_m;
    r.length_m += ds;
    if (r.points[i].status == PointStatus::kOk && r.points[i - 1].status == PointStatus::kOk)
      r.time_profile_s += ds / std::min(feed(i), feed(i - 1));
  }
  r.time_constant_s = r.min_feed_m_s > 0 ? r.length_m / r.min_feed_m_s : 0;
  r.feasible = !r.points.empty() && r.ok_points == static_cast<int>(r.points.size()) && held;
}

}  // namespace

PathFeed AnalyzePathFeed(const RobotModel& robot, const std::vector<PathPointInBase>& path, Branch branch,
                         const PathFeedOptions& options) {
  PathFeed r;
  r.branch = branch;
  r.points.resize(path.size());
  ArcLengthAndTangents(path, r.points);
  std::vector<PathPointInBase> storage;
  const std::vector<PathPointInBase>& posed = Posed(path, storage);
  const std::vector<Eigen::Vector3d> tool_x = TransportedToolX(posed, options.point);
  tbb::parallel_for(size_t(0), path.size(), [&](size_t i) {
    PointKinematicsOptions at = options.point;
    at.roll_reference_in_base = tool_x[i];
    at.tool_roll_rad = 0;
    const PointKinematics k = AnalyzeSurfacePoint(robot, posed[i].surface, branch, at);
    PathPointFeed& p = r.points[i];
    p.status = branch >= 0 ? k.status : PointStatus::kUnreachable;
    p.q = k.q;
    p.sigma_min_J = k.sigma_min_J;
    if (p.status == PointStatus::kOk && !HasGivenAxis(path[i]))
      FeedFromRates(robot, k.JC * p.tangent_in_base, Commanded(path[i], options), p);
  });
  UnwrapJoints(robot, path, r);
  FeedFromJointSteps(robot, path, options, r);
  FindEvents(path, options, r);
  Totals(path, options, r);
  return r;
}

Branch MostReachedPathBranch(const RobotModel& robot, const std::vector<PathPointInBase>& path,
                             const PointKinematicsOptions& options) {
  std::array<int, kBranchCount> reached{};
  std::vector<PathPointInBase> storage;
  for (const PathPointInBase& p : Posed(path, storage)) {
    const auto statuses = BranchStatuses(robot, p.surface, options);
    for (int b = 0; b < kBranchCount; ++b) reached[b] += statuses[b] == PointStatus::kOk;
  }
  const int best = static_cast<int>(std::max_element(reached.begin(), reached.end()) - reached.begin());
  return reached[best] > 0 ? best : -1;
}

}  // namespace surfcap
