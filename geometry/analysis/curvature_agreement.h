// How far one surface analysis is from another on the same samples: the jet fit against the exact
// CAD values (every CAD run reports it, so that each CAD file validates the fit); and how far any
// tool's per-vertex H (surfcap's NAME_curvature.ply, MeshLab's discrete curvature) is from a reference
// workpiece's exact H, the figure `tools/compare_meshlab.sh` compares the two tools by.
#pragma once

#include "geometry/analysis/surface_analysis.h"
#include "geometry/surface/workpiece.h"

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

struct WorkpieceCurvatureError {
  int points = 0;                  ///< Interior top vertices compared.
  int missing = 0;                 ///< Interior top vertices whose value is not finite (not compared).
  double max_abs_H_per_m = 0;      ///< max |H_exact| over them: the scale of the errors.
  double H_median = 0, H_p95 = 0;  ///< |H - H_exact| / max|H_exact|.
};

/// H_per_m[v] against the exact H at the vertices on the top of `w` (within 1 um of z = f(x, y), part
/// frame, m) at least `margin_m` inside its 250 x 250 mm border.
WorkpieceCurvatureError CompareWithWorkpiece(Workpiece w, const std::vector<Eigen::Vector3d>& positions_m,
                                             const std::vector<double>& H_per_m, double margin_m);

}  // namespace surfcap
