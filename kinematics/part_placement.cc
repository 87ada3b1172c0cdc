#include "kinematics/part_placement.h"

namespace surfcap {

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
