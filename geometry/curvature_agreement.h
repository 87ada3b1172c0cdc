// How far one surface analysis is from another on the same samples: the jet fit against the exact
// CAD values (every CAD run reports it, so that each CAD file validates the fit).
#pragma once

#include "geometry/surface_analysis.h"

namespace surfcap {

struct CurvatureAgreement {
  int points = 0;                  ///< Compared: ok in both.
  int failed = 0;                  ///< Ok in the reference but not in the analysis (the fit failed there).
  double max_abs_H_per_m = 0;      ///< max |H| of the reference over them: the scale of the errors.
  double H_median = 0, H_p95 = 0;  ///< |H - H_reference| / max|H_reference|.
  double normal_median_deg = 0, normal_p95_deg = 0;  ///< Angle between the normals.
};

/// `analysis` against `reference` (same samples) at the points ok in both.
CurvatureAgreement CompareCurvature(const SurfaceAnalysis& analysis, const SurfaceAnalysis& reference);

}  // namespace surfcap
