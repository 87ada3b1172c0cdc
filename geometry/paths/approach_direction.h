// --approach auto: the side of the part the tool should come from, found from the part itself (issue
// 15: a part that stands upright was 95 % not_selected without a word).
#pragma once

#include <Eigen/Core>
#include <optional>

#include "geometry/surface/surface_samples.h"

namespace surfcap {

/// The dominant outward direction of the surface: on a mesh, the area-weighted mean face normal of
/// its largest smooth sheet (faces joined across edges sharper than `sharp_edge_angle_deg` are apart,
/// as in the analysis); where that sheet's normals nearly cancel (mean below 0.3: a closed smooth
/// part such as a sphere), the part-frame axis direction (+-x, +-y, +-z) that sees the most of its
/// area. A cloud: the mean of its normals. Nothing for a cloud without normals or an empty input.
std::optional<Eigen::Vector3d> DominantApproach(const SurfaceSamples& samples, double sharp_edge_angle_deg);

}  // namespace surfcap
