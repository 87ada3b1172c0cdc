// The tool pose at a surface point: tool z along -n (the tool approaches the surface), tool x the
// projection of a reference direction onto the tangent plane (the roll about the tool axis).
#pragma once

#include <Eigen/Geometry>

namespace surfcap {

/// base_from_tcp for a TCP at `position_in_base_m` with outward unit normal `normal_in_base`.
/// Tool x = the projection of `roll_reference_in_base` onto the tangent plane, normalised; if the
/// reference is (nearly) parallel to n, base y is projected instead (then base x).
Eigen::Isometry3d ToolPoseAtSurfacePoint(
    const Eigen::Vector3d& position_in_base_m, const Eigen::Vector3d& normal_in_base,
    const Eigen::Vector3d& roll_reference_in_base = Eigen::Vector3d::UnitX());

}  // namespace surfcap
