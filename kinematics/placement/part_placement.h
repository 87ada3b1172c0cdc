// Where the workpiece sits in the robot's base frame: base_from_part, from the user's placement.
#pragma once

#include <Eigen/Geometry>
#include <variant>

namespace surfcap {

/// The centre of the bottom face of the part's bounding box (part frame) at a point of the base
/// frame, the part rotated by `base_from_part_rotation`. The paper's setup: (0, -525, -97) mm, axes
/// parallel to the base's.
struct BottomCentrePlacement {
  Eigen::Vector3d bottom_centre_in_base_m = Eigen::Vector3d(0, -0.525, -0.097);
  Eigen::Matrix3d base_from_part_rotation = Eigen::Matrix3d::Identity();
};

/// The part frame's origin and axes given directly.
struct OriginPlacement {
  Eigen::Isometry3d base_from_part = Eigen::Isometry3d::Identity();
};

using PartPlacement = std::variant<BottomCentrePlacement, OriginPlacement>;

/// Fixed axes x, y, z (roll, pitch, yaw), degrees: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d RotationFromRpyDeg(const Eigen::Vector3d& rpy_deg);
/// The inverse: (roll, pitch, yaw) in degrees, pitch in [-90, 90].
Eigen::Vector3d RpyDegFromRotation(const Eigen::Matrix3d& R);

/// base_from_part for a part whose bounding box (part frame, m) is [lo, hi].
Eigen::Isometry3d BaseFromPart(const PartPlacement& placement, const Eigen::Vector3d& lo,
                               const Eigen::Vector3d& hi);

/// The placement's rotation, base_from_part's linear part.
Eigen::Matrix3d PlacementRotation(const PartPlacement& placement);

/// The same placement with another rotation (the bottom centre, or the origin, stays where it is).
PartPlacement WithRotation(PartPlacement placement, const Eigen::Matrix3d& base_from_part_rotation);

}  // namespace surfcap
