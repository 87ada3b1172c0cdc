// Whether points lie on two lines, one of them through a given point: what the corners of a strip of
// a faceted cylinder or cone are (each facet lies between two rulings), which are coplanar however
// curved the surface. A plane tessellated by its boundary has corners on no two lines.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace surfcap {

/// True if `points` lie on a line through `p` and one other line (any direction; parallel for a
/// cylinder's rulings, meeting for a cone's), every point within tolerance_m of one of them. Always true
/// for two points or fewer.
bool OnTwoLines(const Eigen::Vector3d& p, const std::vector<Eigen::Vector3d>& points, double tolerance_m);

}  // namespace surfcap
