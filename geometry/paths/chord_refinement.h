// A path sampled by a chord tolerance, as CAM systems sample theirs: points are inserted on the surface
// between neighbours until the straight segment between any two stays within the tolerance of the
// surface at its middle (where a chord over a surface of constant normal curvature k sags most,
// k L^2 / 8 for a chord of length L). Where the surface is flat nothing is inserted.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "geometry/paths/surface_path.h"

namespace surfcap {

struct ChordOptions {
  double tolerance_m = 1e-5;  ///< The largest distance of a chord's middle from the surface (> 0).
  int max_halvings = 8;       ///< Per segment given (a 2 mm segment down to 8 um).
};

/// The surface point belonging to each query point (nullopt: off the surface), e.g. its projection
/// along the normal; called once per halving with every chord middle still to check.
using SurfaceProjection =
    std::function<std::vector<std::optional<PathPoint>>(const std::vector<Eigen::Vector3d>& points_m)>;

/// `points` with points inserted between each two (not across gap_before) until every chord's middle
/// is within the tolerance of onto_surface's point for it, or max_halvings is reached. The points
/// given stay, in order. Throws std::invalid_argument on bad options.
std::vector<PathPoint> RefineChords(std::vector<PathPoint> points, const SurfaceProjection& onto_surface,
                                    const ChordOptions& options);

}  // namespace surfcap
