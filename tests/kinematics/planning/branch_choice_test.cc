#include "kinematics/planning/branch_choice.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <random>
#include <set>
#include <stdexcept>

namespace surfcap {
namespace {

// Tool poses over a box in front of a UR5: some reachable on every branch, some on none.
std::vector<SurfacePointInBase> Poses(int count) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> x(-0.9, 0.9), y(-0.9, 0.1), z(-0.4, 0.4), tilt(-0.6, 0.6);
  std::vector<SurfacePointInBase> poses;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3d n = Eigen::Vector3d(tilt(rng), tilt(rng), 1).normalized();
    poses.push_back({Eigen::Vector3d(x(rng), y(rng), z(rng)), n, Matrix32d::Zero(), Matrix32d::Zero()});
  }
  return poses;
}

// The count against brute force: for each branch, the points where the full Phase B on that branch is
// ok (AnalyzeSurfacePoint, which also verifies the solution by forward kinematics and computes J).
// BranchStatuses skips the Jacobian, so a point exactly at a singularity could differ: none of
// these random points is.
TEST(BranchChoice, CountMatchesFullAnalysisPerBranch) {
  const RobotModel robot = BuiltInRobot("ur5");
  PointKinematicsOptions options;
  options.singular_threshold = 0;  // only reachability and joint limits decide here
  const std::vector<SurfacePointInBase> poses = Poses(400);
  const BranchReach reach =
      CountBranchReach(robot, options, static_cast<int>(poses.size()), [&](int i) { return poses[i]; });
  std::array<int, kBranchCount> expected{};
  for (const SurfacePointInBase& p : poses) {
    for (Branch b = 0; b < kBranchCount; ++b) {
      SurfacePointInBase with_frame = p;
      with_frame.S_v << 1, 0, 0, 1, 0, 0;  // any tangent frame: reachability does not depend on it
      const PointStatus s = AnalyzeSurfacePoint(robot, with_frame, b, options).status;
      expected[b] += s == PointStatus::kOk || s == PointStatus::kSingular;
    }
  }
  EXPECT_EQ(reach.points_reached, expected);
  EXPECT_EQ(reach.points_counted, 400);
  const int best = *std::max_element(expected.begin(), expected.end());
  EXPECT_GT(best, 0);
  EXPECT_LT(best, 400);  // the box reaches out of the workspace
  EXPECT_EQ(reach.points_reached[reach.most_reached], best);
  for (Branch b = 0; b < reach.most_reached; ++b) EXPECT_LT(reach.points_reached[b], best) << "ties go low";
}

TEST(BranchChoice, SameCountOnOneThread) {
  const RobotModel robot = BuiltInRobot("ur5");
  const std::vector<SurfacePointInBase> poses = Poses(300);
  const auto count = [&] {
    return CountBranchReach(robot, {}, static_cast<int>(poses.size()), [&](int i) { return poses[i]; });
  };
  const BranchReach all = count();
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  EXPECT_EQ(count().points_reached, all.points_reached);
}

TEST(BranchChoice, SampleIsFixedUniformAndOrdered) {
  std::vector<int> candidates(10000);
  for (int i = 0; i < 10000; ++i) candidates[i] = 3 * i;
  EXPECT_EQ(BranchCountSample(candidates, 0), candidates);
  EXPECT_EQ(BranchCountSample(candidates, 20000), candidates);
  const std::vector<int> sample = BranchCountSample(candidates, 1000);
  ASSERT_EQ(sample.size(), 1000u);
  EXPECT_EQ(sample, BranchCountSample(candidates, 1000));  // the same every run
  EXPECT_TRUE(std::is_sorted(sample.begin(), sample.end()));
  EXPECT_EQ(std::set<int>(sample.begin(), sample.end()).size(), 1000u);
  int first_half = 0;
  for (int v : sample) first_half += v < 15000;
  EXPECT_NEAR(first_half, 500, 60);  // uniform: ~4 standard deviations
}

TEST(BranchChoice, SettingNamesRoundTrip) {
  for (const std::string name : {"most_reached", "best_per_point", "left-up-noflip", "right-down-flip"}) {
    EXPECT_EQ(BranchSettingName(ParseBranchSetting(name)), name);
  }
  EXPECT_EQ(ParseBranchSetting("left-up-noflip").policy, BranchPolicy::kNamed);
  EXPECT_STREQ(BranchPolicyName(BranchPolicy::kBestPerPoint), "best_per_point");
  EXPECT_THROW(ParseBranchSetting("up"), std::invalid_argument);
}

}  // namespace
}  // namespace surfcap
