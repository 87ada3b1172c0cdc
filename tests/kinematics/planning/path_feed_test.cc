// The feed along a path from first principles: finite differences of the IK solutions at consecutive
// points of a path on WP1's exact surface, times the reported feed limit, put the limiting joint at its
// speed limit and no joint above its own; the path's totals, events and bad options.
#include "kinematics/planning/path_feed.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>

#include "geometry/surface/workpiece.h"
#include "kinematics/arms/forward_kinematics.h"

namespace surfcap {
namespace {

// A wavy line across WP1 (part frame = base axes, shifted to the paper's placement), `n` points.
std::vector<PathPointInBase> WavyPath(int n, double y0 = 0.0) {
  const Eigen::Vector3d part_origin_in_base(0, -0.525, -0.097 + 0.0);
  std::vector<PathPointInBase> path;
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / (n - 1);
    const SurfaceFrame s = WorkpieceSurfaceFrame(Workpiece::kWp1, -0.09 + 0.18 * t, y0 + 0.03 * std::sin(6 * t));
    path.push_back({{s.position_m + part_origin_in_base, s.normal, s.S_v, s.S_w}, false});
  }
  return path;
}

// Central differences on a path with 0.1 mm between points: truncation ~ (h k)^2 < 1e-8 for WP1's
// curvatures (< 10 1/m), the discrete transport of the tool's x axis differs from the continuous one
// by O(h^2 k^2) as well; 1e-3 relative (the tolerance) leaves a wide margin.
TEST(PathFeed, FiniteDifferencesPutTheLimitingJointAtItsLimit) {
  const RobotModel ur5 = BuiltInRobot("ur5");
  const std::vector<PathPointInBase> path = WavyPath(1801);
  PathFeedOptions options;
  const Branch branch = MostReachedPathBranch(ur5, path, options.point);
  ASSERT_GE(branch, 0);
  const PathFeed r = AnalyzePathFeed(ur5, path, branch, options);
  ASSERT_EQ(r.ok_points, 1801);
  int checked = 0;
  for (size_t i = 1; i + 1 < path.size(); i += 25) {
    const PathPointFeed& p = r.points[i];
    const double ds = r.points[i + 1].s_m - r.points[i - 1].s_m;
    const Joints rate = (r.points[i + 1].q - r.points[i - 1].q) / ds * p.feed_limit_m_s;  // rad/s
    double worst = 0;
    for (int j = 0; j < 6; ++j) {
      const double use = std::abs(rate[j]) / ur5.max_speed_rad_s[j];
      EXPECT_LE(use, 1 + 1e-3) << "point " << i << " joint " << j + 1;
      worst = std::max(worst, use);
    }
    EXPECT_NEAR(std::abs(rate[p.limiting_joint]) / ur5.max_speed_rad_s[p.limiting_joint], 1, 1e-3) << i;
    EXPECT_NEAR(worst, 1, 1e-3) << i;
    // The 2-norm figure: the same joint rates scaled to norm 1 rad/s.
    EXPECT_NEAR(rate.norm() / p.feed_limit_m_s * p.feed_2norm_m_s, 1, 1e-3) << i;
    ++checked;
  }
  EXPECT_GT(checked, 60);
  // Totals: a profile is never slower than the constant minimum feed, and both cover the whole length.
  EXPECT_NEAR(r.length_m, r.points.back().s_m, 1e-12);
  EXPECT_GT(r.time_profile_s, 0);
  EXPECT_LE(r.time_profile_s, r.time_constant_s * (1 + 1e-12));
  EXPECT_TRUE(r.feasible);
  EXPECT_TRUE(r.events.empty());
}

// Given tool axes: the normals themselves give the same joints as the surface normal and feeds from
// the joints' steps within 1e-3 of J_C#'s (0.1 mm between points, as above); axes tilted 5 deg about
// the path tangent put the tool (forward kinematics) on them to 1e-9 rad, with other joints and feeds.
TEST(PathFeed, GivenToolAxesAreTakenAndTheirFeedsComeFromTheJoints) {
  const RobotModel ur5 = BuiltInRobot("ur5");
  const std::vector<PathPointInBase> path = WavyPath(1801);
  PathFeedOptions options;
  const Branch branch = MostReachedPathBranch(ur5, path, options.point);
  ASSERT_GE(branch, 0);
  const PathFeed normal = AnalyzePathFeed(ur5, path, branch, options);
  std::vector<PathPointInBase> given = path;
  for (PathPointInBase& p : given) p.tool_axis_in_base = p.surface.normal;
  const PathFeed same = AnalyzePathFeed(ur5, given, branch, options);
  ASSERT_EQ(same.ok_points, 1801);
  double worst_q = 0, worst_feed = 0;
  for (size_t i = 0; i < path.size(); ++i) {
    worst_q = std::max(worst_q, (same.points[i].q - normal.points[i].q).cwiseAbs().maxCoeff());
    if (i > 0 && i + 1 < path.size())  // (one-sided differences at the ends)
      worst_feed =
          std::max(worst_feed, std::abs(same.points[i].feed_limit_m_s / normal.points[i].feed_limit_m_s - 1));
  }
  EXPECT_LT(worst_q, 1e-12);
  EXPECT_LT(worst_feed, 1e-3);
  // Tilted 5 deg about each point's tangent (a side tilt).
  for (size_t i = 0; i < given.size(); ++i) {
    given[i].tool_axis_in_base =
        Eigen::AngleAxisd(5 * M_PI / 180, normal.points[i].tangent_in_base) * path[i].surface.normal;
  }
  const PathFeed tilted = AnalyzePathFeed(ur5, given, branch, options);
  ASSERT_EQ(tilted.ok_points, 1801);
  double worst_axis = 0, moved = 0;
  for (size_t i = 0; i < given.size(); ++i) {
    const Eigen::Vector3d z = TcpPose(ur5, tilted.points[i].q).linear().col(2);
    worst_axis = std::max(worst_axis, std::atan2(z.cross(-given[i].tool_axis_in_base).norm(),
                                                 -z.dot(given[i].tool_axis_in_base)));
    moved = std::max(moved, (tilted.points[i].q - normal.points[i].q).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_axis, 1e-9);
  EXPECT_GT(moved, 0.01);  // a 5 deg tilt moves the wrist
  // Its feeds: the limiting joint at its limit by the joints' own central differences.
  for (size_t i = 1; i + 1 < given.size(); i += 100) {
    const PathPointFeed& p = tilted.points[i];
    const Joints rate = (tilted.points[i + 1].q - tilted.points[i - 1].q) /
                        (tilted.points[i + 1].s_m - tilted.points[i - 1].s_m) * p.feed_limit_m_s;
    EXPECT_NEAR(std::abs(rate[p.limiting_joint]) / ur5.max_speed_rad_s[p.limiting_joint], 1, 1e-12) << i;
  }
}

TEST(PathFeed, CommandedFeedCapsTheProfileAndIsCheckedEverywhere) {
  const RobotModel ur5 = BuiltInRobot("ur5");
  const std::vector<PathPointInBase> path = WavyPath(201);
  PathFeedOptions options;
  const Branch branch = MostReachedPathBranch(ur5, path, options.point);
  const PathFeed free = AnalyzePathFeed(ur5, path, branch, options);
  double lowest = 1e9, highest = 0;
  for (const PathPointFeed& p : free.points) lowest = std::min(lowest, p.feed_limit_m_s), highest = std::max(highest, p.feed_limit_m_s);
  options.commanded_feed_m_s = 0.5 * (lowest + highest);  // held on part of the path only
  const PathFeed capped = AnalyzePathFeed(ur5, path, branch, options);
  EXPECT_FALSE(capped.feasible);
  EXPECT_GE(capped.time_profile_s, free.time_profile_s);
  EXPECT_NEAR(capped.min_feed_m_s, lowest, 1e-12);
  for (const PathPointFeed& p : capped.points) {
    const double feed = std::min(options.commanded_feed_m_s, p.feed_limit_m_s);
    for (int j = 0; j < 6; ++j) EXPECT_LE(std::abs(p.qdot_rad_s[j]), ur5.max_speed_rad_s[j] * (1 + 1e-12));
    EXPECT_NEAR(std::abs(p.qdot_rad_s[p.limiting_joint]) / ur5.max_speed_rad_s[p.limiting_joint],
                feed / p.feed_limit_m_s, 1e-12);
  }
  options.commanded_feed_m_s = 0.9 * lowest;  // held everywhere
  const PathFeed held = AnalyzePathFeed(ur5, path, branch, options);
  EXPECT_TRUE(held.feasible);
  EXPECT_NEAR(held.time_profile_s, held.length_m / options.commanded_feed_m_s, 1e-9 * held.time_profile_s);
}

TEST(PathFeed, UnreachableRunsAndLinksAreReported) {
  const RobotModel ur5 = BuiltInRobot("ur5");
  std::vector<PathPointInBase> path = WavyPath(101);
  for (int i = 40; i < 50; ++i) path[i].surface.position_m += Eigen::Vector3d(0, -3, 0);  // far out of reach
  path[70].gap_before = true;
  PathFeedOptions options;
  const PathFeed r = AnalyzePathFeed(ur5, path, MostReachedPathBranch(ur5, path, options.point), options);
  EXPECT_EQ(r.ok_points, 91);
  EXPECT_FALSE(r.feasible);
  EXPECT_EQ(r.links, 1);
  ASSERT_FALSE(r.events.empty());
  EXPECT_EQ(r.events[0].kind, PathEventKind::kUnreachable);
  EXPECT_EQ(r.events[0].index, 40);
  // The link is neither machined nor timed.
  EXPECT_NEAR(r.length_m, r.points.back().s_m - (r.points[70].s_m - r.points[69].s_m), 1e-12);
}

TEST(PathFeed, SameOnOneThread) {
  const RobotModel ur5 = BuiltInRobot("ur5");
  const std::vector<PathPointInBase> path = WavyPath(301);
  const PathFeedOptions options;
  const PathFeed many = AnalyzePathFeed(ur5, path, 0, options);
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  const PathFeed single = AnalyzePathFeed(ur5, path, 0, options);
  for (size_t i = 0; i < path.size(); ++i) EXPECT_EQ(many.points[i].feed_limit_m_s, single.points[i].feed_limit_m_s);
}

TEST(PathFeed, BadOptionsAreRefused) {
  PathFeedOptions o;
  o.commanded_feed_m_s = -1;
  EXPECT_THROW(o.Check(), std::invalid_argument);
  o = {};
  o.max_joint_step_rad = 0;
  EXPECT_THROW(o.Check(), std::invalid_argument);
}

}  // namespace
}  // namespace surfcap

namespace surfcap {
namespace {

// Joint 6 of a UR arm turns +-360 deg: a path along which its IK angle passes +-180 deg is followed
// without a jump (the angles are unwrapped within the limits), and the rates stay right.
TEST(PathFeed, NoJumpWhereAJointAnglePassesHalfATurn) {
  const RobotModel ur5 = BuiltInRobot("ur5");
  const std::vector<PathPointInBase> path = WavyPath(801);
  PathFeedOptions options;
  const Branch branch = MostReachedPathBranch(ur5, path, options.point);
  // Roll the tool so that joint 6 starts 0.01 rad short of +-pi, on the side the path moves it across.
  const PathFeed plain = AnalyzePathFeed(ur5, path, branch, options);
  const double q6_start = plain.points.front().q[5], q6_end = plain.points.back().q[5];
  ASSERT_GT(std::abs(q6_end - q6_start), 0.05) << "the path must turn joint 6";
  const double target = q6_end > q6_start ? M_PI - 0.01 : -M_PI + 0.01;
  for (double sign : {1.0, -1.0}) {
    options.point.tool_roll_rad = sign * (target - q6_start);
    const PathFeed r = AnalyzePathFeed(ur5, path, branch, options);
    if (std::abs(std::remainder(r.points.front().q[5] - target, 2 * M_PI)) > 1e-6) continue;
    ASSERT_EQ(r.ok_points, 801);
    EXPECT_TRUE(r.events.empty()) << PathEventName(r.events.front().kind) << " at " << r.events.front().index;
    bool crossed = false;
    for (size_t i = 1; i < r.points.size(); ++i) {
      EXPECT_LT((r.points[i].q - r.points[i - 1].q).cwiseAbs().maxCoeff(), 0.05) << i;
      crossed = crossed || std::abs(r.points[i].q[5]) > M_PI;
    }
    EXPECT_TRUE(crossed) << "joint 6 should have passed half a turn";
    return;
  }
  FAIL() << "no tool roll put joint 6 where the test needs it";
}

}  // namespace
}  // namespace surfcap
