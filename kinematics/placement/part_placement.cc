#include "kinematics/placement/part_placement.h"

#include <algorithm>
#include <cmath>

namespace surfcap {

Eigen::Matrix3d RotationFromRpyDeg(const Eigen::Vector3d& rpy_deg) {
  constexpr double kDeg = M_PI / 180;
  return (Eigen::AngleAxisd(rpy_deg.z() * kDeg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy_deg.y() * kDeg, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy_deg.x() * kDeg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d RpyDegFromRotation(const Eigen::Matrix3d& R) {
  constexpr double kDeg = M_PI / 180;
  const double pitch = std::asin(std::max(-1.0, std::min(1.0, -R(2, 0))));
  const double roll = std::atan2(R(2, 1), R(2, 2)), yaw = std::atan2(R(1, 0), R(0, 0));
  return Eigen::Vector3d(roll, pitch, yaw) / kDeg;
}

Eigen::Isometry3d BaseFromPart(const PartPlacement& placement, const Eigen::Vector3d& lo,
                               const Eigen::Vector3d& hi) {
  if (const auto* origin = std::get_if<OriginPlacement>(&placement)) return origin->base_from_part;
  const auto& by_centre = std::get<BottomCentrePlacement>(placement);
  Eigen::Isometry3d base_from_part = Eigen::Isometry3d::Identity();
  base_from_part.linear() = by_centre.base_from_part_rotation;
  const Eigen::Vector3d bottom_centre_in_part(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), lo.z());
  base_from_part.translation() =
      by_centre.bottom_centre_in_base_m - by_centre.base_from_part_rotation * bottom_centre_in_part;
  return base_from_part;
}

Eigen::Matrix3d PlacementRotation(const PartPlacement& placement) {
  if (const auto* origin = std::get_if<OriginPlacement>(&placement)) return origin->base_from_part.linear();
  return std::get<BottomCentrePlacement>(placement).base_from_part_rotation;
}

PartPlacement WithRotation(PartPlacement placement, const Eigen::Matrix3d& base_from_part_rotation) {
  if (auto* origin = std::get_if<OriginPlacement>(&placement)) {
    origin->base_from_part.linear() = base_from_part_rotation;
  } else {
    std::get<BottomCentrePlacement>(placement).base_from_part_rotation = base_from_part_rotation;
  }
  return placement;
}

}  // namespace surfcap
