// The placement search: its optimum against a brute-force grid on a small problem, invariance of every
// score under moving the part in its own file and under turning robot and part together, thread-count
// independence, and bounds checking.
#include "kinematics/placement/placement_search.h"

#include "kinematics/placement/placement_grid.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "geometry/surface/workpiece.h"

namespace surfcap {
namespace {

// WP1's top on an n x n grid (part frame, m), and its bounding box.
std::vector<SurfacePointInPart> Wp1Points(int n, Eigen::Vector3d& lo, Eigen::Vector3d& hi,
                                          const Eigen::Vector3d& shift = Eigen::Vector3d::Zero()) {
  std::vector<SurfacePointInPart> points;
  lo = Eigen::Vector3d::Constant(1e9);
  hi = -lo;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const SurfaceFrame s =
          WorkpieceSurfaceFrame(Workpiece::kWp1, -0.1 + 0.2 * i / (n - 1), -0.1 + 0.2 * j / (n - 1));
      points.push_back({s.position_m + shift, s.normal, s.S_v, s.S_w});
      lo = lo.cwiseMin(s.position_m + shift);
      hi = hi.cwiseMax(s.position_m + shift);
    }
  }
  return points;
}

PlacementBounds XyBounds() {
  PlacementBounds b;
  b.x_m = {-0.3, 0.3};
  b.y_m = {-0.75, -0.35};
  b.z_m = {-0.097, -0.097};
  return b;
}

// UR5, min_feed with every point reachable, over x-y: the search's best is within 1 % of the best of
// a 41 x 41 brute-force grid (which costs 1681 evaluations; the search ~ 64 + 3 x 60).
TEST(PlacementSearch, WithinOnePercentOfBruteForce) {
  Eigen::Vector3d lo, hi;
  const std::vector<SurfacePointInPart> points = Wp1Points(7, lo, hi);
  const RobotModel ur5 = BuiltInRobot("ur5");
  const PlacementEvaluationOptions evaluation;
  double brute = -1e9;
  PlacementParameters at;
  at.bottom_centre_in_base_m.z() = -0.097;
  const PlacementGrid grid = ScoreOverXy(ur5, points, lo, hi, at, {-0.3, 0.3}, {-0.75, -0.35}, 41, 41, evaluation);
  for (const PlacementScore& s : grid.scores) brute = std::max(brute, PlacementRank(s, evaluation));
  ASSERT_GT(brute, 0);  // some placement reaches every point
  PlacementSearchOptions options;
  options.global_samples = 64;
  options.local_evaluations = 60;
  const PlacementSearchResult r = SearchPlacement(ur5, points, lo, hi, XyBounds(), evaluation, options);
  ASSERT_GE(r.best, 0);
  const PlacementScore& best = r.candidates[r.best].score;
  EXPECT_TRUE(best.feasible);
  EXPECT_GE(best.objective, 0.99 * brute) << "search " << best.objective << " brute force " << brute;
  RecordProperty("brute_force_min_feed", std::to_string(brute));
  RecordProperty("search_min_feed", std::to_string(best.objective));
  RecordProperty("evaluations", std::to_string(r.candidates.size()));
}

// The part moved in its own file: the bottom-centre placement puts it at the same place, so every score
// is the same (to rounding).
TEST(PlacementSearch, ScoresDoNotDependOnThePartsFileOrigin) {
  Eigen::Vector3d lo, hi, lo2, hi2;
  const std::vector<SurfacePointInPart> a = Wp1Points(5, lo, hi);
  const std::vector<SurfacePointInPart> b = Wp1Points(5, lo2, hi2, Eigen::Vector3d(1.5, -2, 0.3));
  const RobotModel irb = BuiltInRobot("irb2400_10");
  PlacementEvaluationOptions evaluation;
  evaluation.min_coverage = 0.5;
  PlacementParameters p;
  p.bottom_centre_in_base_m = Eigen::Vector3d(0.9, 0.1, 0.3);
  p.yaw_rad = 0.4;
  p.tool_roll_rad = -0.3;
  const PlacementScore sa = EvaluatePlacement(irb, a, lo, hi, p, evaluation);
  const PlacementScore sb = EvaluatePlacement(irb, b, lo2, hi2, p, evaluation);
  EXPECT_GT(sa.coverage, 0.5);
  EXPECT_EQ(sa.coverage, sb.coverage);
  EXPECT_EQ(sa.branch, sb.branch);
  EXPECT_NEAR(sa.min_feed_m_s, sb.min_feed_m_s, 1e-9 * sa.min_feed_m_s);
  EXPECT_NEAR(sa.mean_capability_m_s, sb.mean_capability_m_s, 1e-9 * sa.mean_capability_m_s);
}

// The whole cell turned about the base's z axis (the part's position and yaw, and the tool's roll
// reference, turned together; the UR5's joint 1 turns through the angle within its +-360 deg): joint
// rates are those of the unturned cell, so every score is the same (to rounding).
TEST(PlacementSearch, ScoresDoNotChangeWhenRobotAndPartTurnTogether) {
  Eigen::Vector3d lo, hi;
  const std::vector<SurfacePointInPart> points = Wp1Points(7, lo, hi);
  const RobotModel ur5 = BuiltInRobot("ur5");
  PlacementEvaluationOptions evaluation;
  evaluation.min_coverage = 0.5;
  PlacementParameters p;
  p.bottom_centre_in_base_m = Eigen::Vector3d(0.15, -0.5, -0.05);
  p.yaw_rad = 0.3;
  const PlacementScore reference = EvaluatePlacement(ur5, points, lo, hi, p, evaluation);
  EXPECT_GT(reference.coverage, 0.5);
  for (double turn : {-2.5, -0.7, 0.4, 1.9, 3.0}) {
    const Eigen::AngleAxisd Rz(turn, Eigen::Vector3d::UnitZ());
    PlacementParameters q = p;
    q.bottom_centre_in_base_m = Rz * p.bottom_centre_in_base_m;
    q.yaw_rad = p.yaw_rad + turn;
    PlacementEvaluationOptions turned = evaluation;
    turned.point.roll_reference_in_base = Rz * evaluation.point.roll_reference_in_base;
    const PlacementScore s = EvaluatePlacement(ur5, points, lo, hi, q, turned);
    EXPECT_EQ(s.coverage, reference.coverage) << turn;
    EXPECT_EQ(s.branch, reference.branch) << turn;
    EXPECT_NEAR(s.min_feed_m_s, reference.min_feed_m_s, 1e-9 * reference.min_feed_m_s) << turn;
    EXPECT_NEAR(s.mean_capability_m_s, reference.mean_capability_m_s, 1e-9 * reference.mean_capability_m_s)
        << turn;
  }
}

TEST(PlacementSearch, SameResultOnOneThread) {
  Eigen::Vector3d lo, hi;
  const std::vector<SurfacePointInPart> points = Wp1Points(4, lo, hi);
  const RobotModel ur5 = BuiltInRobot("ur5");
  PlacementSearchOptions options;
  options.global_samples = 32;
  options.local_evaluations = 20;
  PlacementBounds bounds = XyBounds();
  bounds.yaw_rad = {-0.5, 0.5};
  const PlacementSearchResult all = SearchPlacement(ur5, points, lo, hi, bounds, {}, options);
  PlacementSearchResult one;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = SearchPlacement(ur5, points, lo, hi, bounds, {}, options);
  }
  ASSERT_EQ(all.candidates.size(), one.candidates.size());
  EXPECT_EQ(all.best, one.best);
  for (size_t i = 0; i < all.candidates.size(); ++i) {
    EXPECT_EQ(all.candidates[i].parameters.bottom_centre_in_base_m,
              one.candidates[i].parameters.bottom_centre_in_base_m);
    EXPECT_EQ(all.candidates[i].score.objective, one.candidates[i].score.objective);
  }
}

// Nothing can reach: the result is the best infeasible candidate, flagged, not a crash.
TEST(PlacementSearch, NoFeasiblePlacementIsReportedAsSuch) {
  Eigen::Vector3d lo, hi;
  const std::vector<SurfacePointInPart> points = Wp1Points(3, lo, hi);
  PlacementBounds far;
  far.x_m = {3, 4};
  far.y_m = {3, 4};
  PlacementSearchOptions options;
  options.global_samples = 8;
  options.local_evaluations = 5;
  const PlacementSearchResult r = SearchPlacement(BuiltInRobot("ur5"), points, lo, hi, far, {}, options);
  ASSERT_GE(r.best, 0);
  EXPECT_FALSE(r.candidates[r.best].score.feasible);
  EXPECT_EQ(r.candidates[r.best].score.coverage, 0);
}

TEST(PlacementSearch, BadBoundsAreRefused) {
  PlacementBounds b = XyBounds();
  b.x_m = {1, 0};
  EXPECT_THROW(b.Check(), std::invalid_argument);
  b = XyBounds();
  b.yaw_rad = {-4, 4};
  EXPECT_THROW(b.Check(), std::invalid_argument);
  b = XyBounds();
  b.z_m = {NAN, 0};
  EXPECT_THROW(b.Check(), std::invalid_argument);
  EXPECT_NO_THROW(XyBounds().Check());
}

}  // namespace
}  // namespace surfcap
