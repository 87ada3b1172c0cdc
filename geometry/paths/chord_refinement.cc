#include "geometry/paths/chord_refinement.h"

#include <cmath>
#include <stdexcept>

namespace surfcap {

std::vector<PathPoint> RefineChords(std::vector<PathPoint> points, const SurfaceProjection& onto_surface,
                                    const ChordOptions& options) {
  if (!(options.tolerance_m > 0) || !std::isfinite(options.tolerance_m))
    throw std::invalid_argument("the chord tolerance must be > 0");
  if (options.max_halvings < 0) throw std::invalid_argument("the chord halvings must be >= 0");
  // open[i]: the chord from points[i] to points[i + 1] is still to check.
  std::vector<char> open(points.size(), 0);
  for (size_t i = 0; i + 1 < points.size(); ++i) open[i] = !points[i + 1].gap_before;
  for (int pass = 0; pass < options.max_halvings; ++pass) {
    std::vector<Eigen::Vector3d> middles;
    for (size_t i = 0; i + 1 < points.size(); ++i) {
      if (open[i]) middles.push_back(0.5 * (points[i].position_m + points[i + 1].position_m));
    }
    if (middles.empty()) break;
    const std::vector<std::optional<PathPoint>> on = onto_surface(middles);
    if (on.size() != middles.size()) throw std::logic_error("the surface projection gave a wrong count");
    std::vector<PathPoint> refined;
    std::vector<char> still;
    size_t m = 0;
    for (size_t i = 0; i < points.size(); ++i) {
      refined.push_back(points[i]);
      if (!open[i]) {
        still.push_back(0);
        continue;
      }
      const std::optional<PathPoint>& p = on[m];
      const bool sags = p && (p->position_m - middles[m]).norm() > options.tolerance_m;
      ++m;
      still.push_back(sags);
      if (!sags) continue;
      PathPoint inserted = *p;
      inserted.gap_before = false;
      refined.push_back(inserted);
      still.push_back(1);
    }
    points = std::move(refined);
    open = std::move(still);
  }
  return points;
}

}  // namespace surfcap
