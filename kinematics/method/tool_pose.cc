#include "kinematics/method/tool_pose.h"

namespace surfcap {

Eigen::Isometry3d ToolPoseAtSurfacePoint(const Eigen::Vector3d& position_in_base_m,
                                         const Eigen::Vector3d& normal_in_base,
                                         const Eigen::Vector3d& roll_reference_in_base) {
  const Eigen::Vector3d z = -normal_in_base.normalized();
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& ref :
       {Eigen::Vector3d(roll_reference_in_base), Eigen::Vector3d(Eigen::Vector3d::UnitY()),
        Eigen::Vector3d(Eigen::Vector3d::UnitX())}) {
    const Eigen::Vector3d r = ref.normalized();
    x = r - r.dot(z) * z;
    if (x.norm() > 1e-6) break;
  }
  x.normalize();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear().col(0) = x;
  pose.linear().col(1) = z.cross(x);
  pose.linear().col(2) = z;
  pose.translation() = position_in_base_m;
  return pose;
}

}  // namespace surfcap
