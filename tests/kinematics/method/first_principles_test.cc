// J_C# from first principles: move the TCP a small step along the exact surface, turn the tool by
// the smallest rotation that keeps it normal (no spin about the normal, as the paper assumes),
// solve IK on the same branch and compare the joint-space difference quotient with J_C# v.
#include <gtest/gtest.h>

#include <Eigen/SVD>

#include "geometry/surface/workpiece.h"
#include "kinematics/method/constrained_jacobian.h"
#include "kinematics/arms/inverse_kinematics.h"
#include "kinematics/method/tool_pose.h"

namespace surfcap {
namespace {

Eigen::Isometry3d PoseAt(Workpiece w, double x, double y, const Eigen::Matrix3d& base_from_tool0,
                         const Eigen::Vector3d& n0, const Eigen::Vector3d& part_origin_in_base_m) {
  const SurfaceFrame s = WorkpieceSurfaceFrame(w, x, y);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = s.position_m + part_origin_in_base_m;
  // The smallest rotation taking the old tool axis -n0 to the new one -n.
  pose.linear() = Eigen::Quaterniond::FromTwoVectors(-n0, -s.normal).toRotationMatrix() * base_from_tool0;
  return pose;
}

Joints SameBranch(const RobotModel& robot, const Eigen::Isometry3d& pose, Branch branch, const Joints& near) {
  for (const IkSolution& s : InverseKinematics(robot, pose)) {
    if (s.branch != branch) continue;
    Joints q = s.q;
    for (int i = 0; i < 6; ++i) q[i] = near[i] + std::remainder(q[i] - near[i], 2 * M_PI);
    return q;
  }
  ADD_FAILURE() << "branch " << BranchName(branch) << " lost";
  return near;
}

// Central differences with h = 1e-5 m: truncation ~ (h k)^2 ~ 1e-7 for k up to 30 1/m, IK rounding
// ~ 1e-15 / h = 1e-10; the bound 1e-4 relative (the issue's) leaves a wide margin. Returns the number
// of (point, branch, direction) cases checked.
int CheckFirstPrinciples(const RobotModel& robot, const Eigen::Vector3d& part_origin_in_base_m) {
  const double h = 1e-5;
  int checked = 0;
  double worst = 0;
  for (Workpiece w : {Workpiece::kWp1, Workpiece::kWp2}) {
    for (const Eigen::Vector2d& xy_mm :
         {Eigen::Vector2d(0, 0), Eigen::Vector2d(30, -40), Eigen::Vector2d(-60, 20), Eigen::Vector2d(80, 60),
          Eigen::Vector2d(-90, -100)}) {
      const double x = xy_mm.x() * 1e-3, y = xy_mm.y() * 1e-3;
      const SurfaceFrame s = WorkpieceSurfaceFrame(w, x, y);
      const Eigen::Isometry3d pose0 = ToolPoseAtSurfacePoint(s.position_m + part_origin_in_base_m, s.normal);
      for (const IkSolution& sol : InverseKinematics(robot, pose0)) {
        if (sol.status != IkStatus::kOk) continue;
        const Matrix6d J = GeometricJacobian(robot, sol.q);
        if (Eigen::JacobiSVD<Matrix6d>(J).singularValues()[5] < 0.02) continue;
        const Matrix63d JC = AugmentedInverseJacobian(J, s.S_v, s.S_w);
        for (int k = 0; k < 4; ++k) {
          const double phi = k * M_PI / 4 + 0.1;
          const Eigen::Vector3d u = std::cos(phi) * s.d1 + std::sin(phi) * s.d2;
          const Eigen::Vector2d step =
              h * s.S_v_pinv * u;  // parameter step whose image is h u to first order
          const Joints qp = SameBranch(
              robot, PoseAt(w, x + step.x(), y + step.y(), pose0.linear(), s.normal, part_origin_in_base_m),
              sol.branch, sol.q);
          const Joints qm = SameBranch(
              robot, PoseAt(w, x - step.x(), y - step.y(), pose0.linear(), s.normal, part_origin_in_base_m),
              sol.branch, sol.q);
          const Eigen::Matrix<double, 6, 1> fd = (qp - qm) / (2 * h);
          const Eigen::Matrix<double, 6, 1> predicted = JC * (s.S_v * step / h);
          const double err = (fd - predicted).norm() / predicted.norm();
          worst = std::max(worst, err);
          EXPECT_LT(err, 1e-4) << WorkpieceName(w) << " at " << xy_mm.transpose() << " branch "
                               << BranchName(sol.branch);
          ++checked;
        }
      }
    }
  }
  {
    char b[32];
    std::snprintf(b, sizeof b, "%.3g", worst);
    ::testing::Test::RecordProperty(robot.name + "_worst_relative_error", b);
  }
  return checked;
}

TEST(FirstPrinciples, JointRatesMatchAugmentedInverseJacobian) {
  EXPECT_GT(CheckFirstPrinciples(BuiltInRobot("ur5"), {0, -0.525, -0.097}), 40);  // the paper's placement
}

// The same for OPW arms (closed form of opw_kinematics.h), the parts in front of them at working height.
TEST(FirstPrinciples, JointRatesMatchForOpwArms) {
  EXPECT_GT(CheckFirstPrinciples(BuiltInRobot("irb2400_10"), {0.9, 0.1, 0.3}), 40);
  EXPECT_GT(CheckFirstPrinciples(BuiltInRobot("kr6_r700_sixx"), {0.45, 0.05, 0.0}), 40);
}

}  // namespace
}  // namespace surfcap
