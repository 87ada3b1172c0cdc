// ScoreSurfacePoint (the placement search's cheap path) against AnalyzeSurfacePoint: the same status,
// feed_min and capability at every point, on every branch, including points out of reach, outside the
// joint limits and near singularities.
#include "kinematics/method/surface_point_kinematics.h"

#include <gtest/gtest.h>

#include <random>

#include "kinematics/arms/robot_model.h"
#include "kinematics/method/smallest_singular_value.h"
#include "tests/kinematics/random_poses.h"

namespace surfcap {
namespace {

TEST(ScoreSurfacePoint, EqualsAnalyzeSurfacePointOnEveryBranch) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coordinate(-0.9, 0.9);
  std::normal_distribution<double> gauss(0, 1);
  const RobotModel robots[] = {BuiltInRobot("ur5"), BuiltInRobot("kr6_r700_sixx")};  // the KUKA: joint limits
  PointKinematicsOptions options;
  options.singular_threshold = 0.05;  // more singular points than the default's
  std::array<int, kPointStatusCount> seen{};
  for (int i = 0; i < 4000; ++i) {
    const RobotModel& robot = robots[i % 2];
    const Eigen::Vector3d d1(gauss(rng), gauss(rng), 0.3 * gauss(rng)), d2(gauss(rng), gauss(rng), gauss(rng));
    const SurfaceFrame f = SurfaceFrameFromDerivatives(
        Eigen::Vector3d(coordinate(rng), coordinate(rng), coordinate(rng)), d1, d2,
        Eigen::Vector3d(30 * gauss(rng), 30 * gauss(rng), 30 * gauss(rng)),
        Eigen::Vector3d(30 * gauss(rng), 30 * gauss(rng), 30 * gauss(rng)),
        Eigen::Vector3d(30 * gauss(rng), 30 * gauss(rng), 30 * gauss(rng)));
    const SurfacePointInBase p{f.position_m, f.normal, f.S_v, f.S_w};
    options.tool_roll_rad = 0.3 * gauss(rng);
    for (Branch b = 0; b < kBranchCount; ++b) {
      const PointKinematics full = AnalyzeSurfacePoint(robot, p, b, options);
      const PointScore quick = ScoreSurfacePoint(robot, p, b, options);
      ++seen[static_cast<int>(full.status)];
      // sigma_min within rounding of the threshold is the one place where the two may disagree.
      if (std::abs(full.sigma_min_J - options.singular_threshold) < 1e-9) continue;
      ASSERT_EQ(quick.status, full.status) << "point " << i << " branch " << b;
      if (full.status != PointStatus::kOk) continue;
      EXPECT_EQ(quick.feed_min_m_s, full.capability.feed_min_m_s);
      EXPECT_EQ(quick.capability_m_s, full.capability.capability_m_s);
    }
  }
  for (PointStatus s : {PointStatus::kOk, PointStatus::kUnreachable, PointStatus::kOutsideJointLimits,
                        PointStatus::kSingular})
    EXPECT_GT(seen[static_cast<int>(s)], 20) << PointStatusName(s);  // every kind of point was met
}

TEST(SmallestSingularValueAtLeast, AgreesWithTheValue) {
  const RobotModel ur5 = BuiltInRobot("ur5");
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (int i = 0; i < 20000; ++i) {
    Joints q;
    for (int j = 0; j < 6; ++j) q[j] = angle(rng);
    if (i % 4 == 0) q[4] = 1e-3 * angle(rng);  // near the wrist singularity
    const Matrix6d J = GeometricJacobian(ur5, q);
    const double sigma = SmallestSingularValue(J);
    for (double t : {0.0, 0.001, 0.01, 0.05, 0.1}) {
      if (std::abs(sigma - t) < 1e-10) continue;
      EXPECT_EQ(SmallestSingularValueAtLeast(J, t), sigma >= t) << "sigma " << sigma << ", threshold " << t;
    }
  }
}

}  // namespace
}  // namespace surfcap
