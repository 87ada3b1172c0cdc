#include "kinematics/arms/workspace_reach.h"

#include <gtest/gtest.h>

#include <random>

#include "kinematics/arms/forward_kinematics.h"

namespace surfcap {
namespace {

// The sampled-and-refined reach is never exceeded by 20,000 random joint vectors (brute force), is
// attained (the best random one comes within 2 %), lies under the chain's length bound, and grows by
// at most the tool's length with a tool on the flange axis.
TEST(WorkspaceReach, MaxTcpReachAgainstBruteForce) {
  for (const char* name : {"ur5", "ur10e", "ur3"}) {
    RobotModel robot = BuiltInRobot(name);
    robot.flange_from_tcp = Eigen::Isometry3d::Identity();
    const double reach = MaxTcpReach(robot);
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(-M_PI, M_PI);
    double best_random = 0;
    for (int i = 0; i < 20000; ++i) {
      Joints q;
      for (int j = 0; j < 6; ++j) q[j] = angle(rng);
      best_random = std::max(best_random, TcpPose(robot, q).translation().norm());
    }
    EXPECT_GE(reach + 1e-9, best_random) << name;
    EXPECT_LT(reach - best_random, 0.02 * reach) << name;  // random search comes within 2 %
    double chain = 0;
    for (int j = 0; j < 6; ++j) chain += std::abs(robot.a_m[j]) + std::abs(robot.d_m[j]);
    EXPECT_LE(reach, chain + 1e-12) << name;
    robot.flange_from_tcp = Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.2845));
    // The flange axis is not radial where the flange reaches farthest: the tool adds less than its length.
    const double with_tool = MaxTcpReach(robot);
    EXPECT_GT(with_tool, reach + 0.8 * 0.2845) << name;
    EXPECT_LE(with_tool, reach + 0.2845 + 1e-12) << name;
  }
}

TEST(WorkspaceReach, ReportSaysHowMuchCloser) {
  RobotModel robot = BuiltInRobot("ur5");
  const ReachReport r = ReportReach(robot, {Eigen::Vector3d(0, -3, 0), Eigen::Vector3d(0, -3.2, 0)});
  EXPECT_NEAR(r.nearest_m, 3, 1e-12);
  EXPECT_NEAR(r.farthest_m, 3.2, 1e-12);
  EXPECT_NEAR(r.move_closer_m(), 3 - r.reach_m, 1e-12);
  EXPECT_EQ(ReportReach(robot, {Eigen::Vector3d(0, -0.5, 0)}).move_closer_m(), 0);
}

}  // namespace
}  // namespace surfcap
