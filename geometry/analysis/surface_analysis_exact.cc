// Phase A, the exact CAD path: on CAD input with --curvature exact each vertex takes its CAD face's
// exact normal, principal directions and curvatures (SurfaceSamples::exact, evaluated by the CAD
// reader) instead of a fit. Reads the Setup; writes the one point.

#include "geometry/analysis/surface_analysis_impl.h"

namespace surfcap::analysis_internal {

// The record of vertex v from the CAD surface's exact values (a vertex where the surface has no
// normal or curvature is kNonFiniteInput).
void ExactPoint(const Setup& setup, int v, SurfacePoint& point) {
  const ExactCurvature& e = setup.samples.exact[v];
  if (!e.defined) {
    point.status = SurfaceStatus::kNonFiniteInput;
    return;
  }
  if (setup.options.selection == Selection::kApproachCone && e.normal.dot(setup.approach) < setup.cos_cone)
    return;
  SetOkFrame(e.normal, e.d1, e.d2, e.k1_per_m, e.k2_per_m, point);
}

}  // namespace surfcap::analysis_internal
