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

#include "geometry/fit/native_jet_fit.h"
#include "geometry/paths/surface_path.h"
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

/// The same with each sample's surface above p read off its own jet (`jets[i]`, SampleJet) where it
/// has one that is ok, else its quadric: the jets follow the surface to fourth order, so the normal
/// between samples is as good as the fits' at them (on WP2's 2 mm grid, blending within 1.5 spacings:
/// normals p95 0.13 deg off the exact surface from quadrics, 0.0067 deg from jets; heights max 1.25 um
/// and 0.11 um; tests/geometry/paths/blended_frame_test.cc).
std::optional<SurfaceFrame> BlendedJetFrame(const Eigen::Vector3d& p, const std::vector<SurfaceFrame>& frames,
                                            const std::vector<const JetPolynomial*>& jets, const std::vector<int>& near,
                                            int nearest, const BlendOptions& options);

/// A jet of degree 4 for sample i fitted on the samples within radius_m of it whose normals are within
/// 35 deg of its own (the sample first, then by distance, at most 48), oriented by its normal.
JetPolynomial SampleJet(const std::vector<Eigen::Vector3d>& positions_m, const std::vector<Eigen::Vector3d>& normals,
                        const NearestSurfacePoint& index, int i, double radius_m);

}  // namespace surfcap
