// The median spacing of a point set without a search tree: the same value as PointIndex::MedianSpacing
// (bit for bit), from one sort of the points along their longest axis. The tiled analysis measures the
// whole cloud with it, where a kd-tree over every point cost 0.2 s of 10^6.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace surfcap {

/// The median, over every `step`-th point (step = max(1, n / sample): PointIndex::MedianSpacing's
/// subsample), of the distance to its nearest other point; 0 for fewer than 2 points. All finite.
double MedianSpacingBySort(const std::vector<Eigen::Vector3d>& points_m, int sample = 2000);

}  // namespace surfcap
