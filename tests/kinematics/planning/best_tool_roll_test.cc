// The best tool roll at a point: against a 1-degree brute-force sweep, never worse than the fixed roll,
// consistent with AnalyzeSurfacePoint at the roll it returns, and 0 for a tool on the flange axis (where
// rolling turns joint 6 alone and no feed changes).
#include "kinematics/planning/best_tool_roll.h"

#include <gtest/gtest.h>

#include "geometry/surface/workpiece.h"

namespace surfcap {
namespace {

std::vector<SurfacePointInBase> Wp1PointsInBase() {
  std::vector<SurfacePointInBase> points;
  for (double x : {-0.09, -0.03, 0.04, 0.08}) {
    for (double y : {-0.08, 0.0, 0.06}) {
      const SurfaceFrame s = WorkpieceSurfaceFrame(Workpiece::kWp1, x, y);
      points.push_back({s.position_m + Eigen::Vector3d(0, -0.525, -0.097), s.normal, s.S_v, s.S_w});
    }
  }
  return points;
}

TEST(BestToolRoll, AgainstOneDegreeSweepWithAnOffsetTool) {
  RobotModel ur5 = BuiltInRobot("ur5");
  ur5.flange_from_tcp = Eigen::Translation3d(0.06, 0, 0.25) * Eigen::Isometry3d::Identity();
  const PointKinematicsOptions options;
  double gained = 0;
  for (const SurfacePointInBase& p : Wp1PointsInBase()) {
    const BestRoll best = AnalyzeSurfacePointAtBestRoll(ur5, p, 0, options);
    ASSERT_EQ(best.kinematics.status, PointStatus::kOk);
    double brute = 0;
    PointKinematicsOptions at = options;
    for (int deg = -180; deg < 180; ++deg) {
      at.tool_roll_rad = deg * M_PI / 180;
      const PointKinematics k = AnalyzeSurfacePoint(ur5, p, 0, at);
      if (k.status == PointStatus::kOk) brute = std::max(brute, k.capability.feed_min_m_s);
    }
    EXPECT_GE(best.kinematics.capability.feed_min_m_s, 0.999 * brute);
    EXPECT_GE(best.kinematics.capability.feed_min_m_s, best.fixed.capability.feed_min_m_s);
    at.tool_roll_rad = best.tool_roll_rad;
    EXPECT_NEAR(AnalyzeSurfacePoint(ur5, p, 0, at).capability.feed_min_m_s,
                best.kinematics.capability.feed_min_m_s, 1e-12);
    gained = std::max(gained, best.kinematics.capability.feed_min_m_s / best.fixed.capability.feed_min_m_s);
  }
  EXPECT_GT(gained, 1.05);  // the roll matters with an offset TCP
}

TEST(BestToolRoll, ToolOnTheFlangeAxisKeepsRollZero) {
  const RobotModel ur5 = BuiltInRobot("ur5");  // 284.5 mm along flange z
  for (const SurfacePointInBase& p : Wp1PointsInBase()) {
    const BestRoll best = AnalyzeSurfacePointAtBestRoll(ur5, p, 0, {});
    EXPECT_EQ(best.tool_roll_rad, 0);
    EXPECT_NEAR(best.kinematics.capability.feed_min_m_s, best.fixed.capability.feed_min_m_s,
                1e-9 * best.fixed.capability.feed_min_m_s);
  }
}

}  // namespace
}  // namespace surfcap
