// Choosing a fit's neighbourhood size from the data (issue 16): the intersection of confidence
// intervals rule (Goldenshluger & Nemirovski 1997; Katkovnik 1999).
//
// A jet fitted on a larger patch averages more points, so the noise in its curvature shrinks (as
// 1 / (r^2 sqrt(n)) for rounding or scan noise), while the truncation of the jet grows with the
// patch. Fits on a ladder of growing patches give estimates H_j with noise standard deviations s_j.
// As long as the truncation is small against the noise, the intervals H_j +- gamma s_j all contain
// the true value and so have a common point; the first patch whose interval misses the common part
// of the smaller ones' has become biased. The rule keeps the largest patch before it.
#pragma once

#include <vector>

namespace surfcap {

/// One fit on the ladder.
struct ScaleEstimate {
  double mean_curvature_per_m = 0;  ///< H of the fit, 1/m.
  double noise_per_m = 0;           ///< Standard deviation of H from the points' noise alone, 1/m.
};

struct ScaleSelectionOptions {
  /// Half-width of each interval in noise standard deviations (gamma). Larger: larger patches, less
  /// noise and more truncation. 2 keeps a noise-only ladder of 7 fits consistent 84 % of the time
  /// (tests/geometry/scale_selection_test.cc); a stop short of the top costs a little noise, not bias.
  double interval_half_width = 2;
  /// Fits on the ladder beyond the first; the patch radius grows by sqrt(2) per step, so 6 steps
  /// reach 8 times the first patch.
  int steps = 6;
  /// The ladder also stops where a fit's residual (per degree of freedom) exceeds the first fit's by
  /// this factor: the jet no longer follows the surface within the noise. This catches truncation
  /// that inflates the first fit's residual, and so the noise estimated from it, on coarse meshes.
  double max_residual_growth = 1.5;
  /// Each patch of the ladder is subsampled evenly (by distance rank) to this many points.
  int points_per_fit = 48;
  void Check() const;  ///< Throws std::invalid_argument naming the bad field.
};

/// Index of the largest j whose intervals H_i +- gamma s_i, i <= j, have a common point (0 when
/// only the first is given, -1 for an empty ladder). Negative or non-finite noise is a bad estimate:
/// the ladder stops before it.
int LargestConsistentScale(const std::vector<ScaleEstimate>& ladder, double interval_half_width);

}  // namespace surfcap
