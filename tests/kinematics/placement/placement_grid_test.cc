// The objective over an x-y grid: each node is EvaluatePlacement at that position (the other
// parameters held), in row order from y's low end, whatever the thread count.
#include "kinematics/placement/placement_grid.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "geometry/surface/workpiece.h"

namespace surfcap {
namespace {

std::vector<SurfacePointInPart> Wp1Top(int n) {
  std::vector<SurfacePointInPart> points;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const SurfaceFrame s =
          WorkpieceSurfaceFrame(Workpiece::kWp1, -0.1 + 0.2 * i / (n - 1), -0.1 + 0.2 * j / (n - 1));
      points.push_back({s.position_m, s.normal, s.S_v, s.S_w});
    }
  }
  return points;
}

TEST(ScoreOverXy, NodesAreEvaluationsInRowOrder) {
  const std::vector<SurfacePointInPart> points = Wp1Top(5);
  const Eigen::Vector3d lo(-0.1, -0.1, 0), hi(0.1, 0.1, 0.05);
  const RobotModel ur5 = BuiltInRobot("ur5");
  PlacementParameters at;
  at.yaw_rad = 0.3;
  at.tool_roll_rad = 0.2;
  const PlacementEvaluationOptions options;
  const PlacementGrid g = ScoreOverXy(ur5, points, lo, hi, at, {-0.4, 0.2}, {-0.7, -0.3}, 4, 3, options);
  ASSERT_EQ(g.scores.size(), 12u);
  EXPECT_DOUBLE_EQ(g.x(0), -0.4);
  EXPECT_DOUBLE_EQ(g.x(3), 0.2);
  EXPECT_DOUBLE_EQ(g.y(2), -0.3);
  for (int iy = 0; iy < 3; ++iy) {
    for (int ix = 0; ix < 4; ++ix) {
      PlacementParameters p = at;
      p.bottom_centre_in_base_m.x() = g.x(ix);
      p.bottom_centre_in_base_m.y() = g.y(iy);
      const PlacementScore e = EvaluatePlacement(ur5, points, lo, hi, p, options);
      const PlacementScore& s = g.scores[iy * 4 + ix];
      EXPECT_EQ(s.objective, e.objective) << ix << " " << iy;
      EXPECT_EQ(s.coverage, e.coverage);
      EXPECT_EQ(s.branch, e.branch);
    }
  }
  // Some nodes reach the part and some do not: the grid is not uniform by accident.
  int feasible = 0;
  for (const PlacementScore& s : g.scores) feasible += s.feasible;
  EXPECT_GT(feasible, 0);
  EXPECT_LT(feasible, 12);
}

TEST(ScoreOverXy, SameOnOneThread) {
  const std::vector<SurfacePointInPart> points = Wp1Top(4);
  const Eigen::Vector3d lo(-0.1, -0.1, 0), hi(0.1, 0.1, 0.05);
  const RobotModel ur5 = BuiltInRobot("ur5");
  const PlacementEvaluationOptions options;
  const PlacementGrid many = ScoreOverXy(ur5, points, lo, hi, {}, {-0.5, 0.5}, {-0.8, 0.2}, 7, 7, options);
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  const PlacementGrid single = ScoreOverXy(ur5, points, lo, hi, {}, {-0.5, 0.5}, {-0.8, 0.2}, 7, 7, options);
  for (size_t i = 0; i < many.scores.size(); ++i) EXPECT_EQ(many.scores[i].objective, single.scores[i].objective);
}

}  // namespace
}  // namespace surfcap
