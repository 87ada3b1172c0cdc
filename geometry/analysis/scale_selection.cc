#include "geometry/analysis/scale_selection.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace surfcap {

void ScaleSelectionOptions::Check() const {
  if (!(interval_half_width > 0) || !std::isfinite(interval_half_width))
    throw std::invalid_argument("the scale selection's interval half-width must be > 0");
  if (steps < 0 || steps > 16) throw std::invalid_argument("the scale selection's steps must be in 0..16");
  if (!(max_residual_growth >= 1) || !std::isfinite(max_residual_growth))
    throw std::invalid_argument("the scale selection's residual growth must be >= 1");
  if (points_per_fit < 15 || points_per_fit > 128)
    throw std::invalid_argument("the scale selection's points per fit must be in 15..128");
}

int LargestConsistentScale(const std::vector<ScaleEstimate>& ladder, double interval_half_width) {
  double low = -std::numeric_limits<double>::infinity(), high = std::numeric_limits<double>::infinity();
  int last = -1;
  for (const ScaleEstimate& e : ladder) {
    const double half = interval_half_width * e.noise_per_m;
    if (!(half >= 0) || !std::isfinite(half) || !std::isfinite(e.mean_curvature_per_m)) break;
    low = std::max(low, e.mean_curvature_per_m - half);
    high = std::min(high, e.mean_curvature_per_m + half);
    if (low > high && last >= 0) break;
    ++last;
  }
  return last;
}

}  // namespace surfcap
