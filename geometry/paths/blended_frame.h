// The surface at a point between analysed samples, smooth along a path: each nearby sample's
// osculating quadric (its second-order Monge form: p + u d1 + v d2 + (k1 u^2 + k2 v^2) / 2 n) is
// evaluated above the point, and the positions, normals and shape operators (k1 d1 d1^T + k2 d2 d2^T,
// which does not depend on the signs or the order of d1 and d2) are averaged with weights
// (1 - (d / R)^2)^2 of the distance d, which fall smoothly to 0 at the radius R. A path point then
// takes a normal and a curvature that change continuously with its position (the nearest sample's frame
// jumps from one sample to the next: on WP2's 2 mm mesh the joints' second derivatives along a raster
// were dominated by those jumps). Samples whose normal is more than `max_normal_angle_deg` from the
// nearest one's (across a crease) are left out.
#pragma once

#include <optional>
#include <vector>

#include "geometry/surface/surface_frame.h"

namespace surfcap {

struct BlendOptions {
  double radius_m = 0;                ///< R (> 0): typically 2 sample spacings.
  double max_normal_angle_deg = 20;   ///< Samples turned further from the nearest are not blended.
};

/// The blended frame at `p` from `frames[near[k]]` (`nearest` among them: the sample nearest p), or
/// none where no sample lies within the radius.
std::optional<SurfaceFrame> BlendedFrame(const Eigen::Vector3d& p, const std::vector<SurfaceFrame>& frames,
                                         const std::vector<int>& near, int nearest, const BlendOptions& options);

}  // namespace surfcap
