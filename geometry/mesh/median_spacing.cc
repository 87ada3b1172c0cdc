#include "geometry/mesh/median_spacing.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace surfcap {

namespace {

// The squared distance from p to q as PointIndex::MedianSpacing computes it (q - p, then x^2 + y^2 + z^2).
double SquaredDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& q) {
  const double dx = q.x() - p.x(), dy = q.y() - p.y(), dz = q.z() - p.z();
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace

double MedianSpacingBySort(const std::vector<Eigen::Vector3d>& points_m, int sample) {
  const int n = static_cast<int>(points_m.size());
  if (n < 2) return 0;
  Eigen::Vector3d low = points_m[0], high = points_m[0];
  for (const Eigen::Vector3d& p : points_m) {
    low = low.cwiseMin(p);
    high = high.cwiseMax(p);
  }
  int axis = 0;
  (high - low).maxCoeff(&axis);
  // The points in order along the axis; a sample's nearest lies within its best distance so far along it.
  std::vector<std::pair<double, int>> order(n);
  for (int i = 0; i < n; ++i) order[i] = {points_m[i][axis], i};
  tbb::parallel_sort(order.begin(), order.end());
  std::vector<int> rank(n);
  for (int k = 0; k < n; ++k) rank[order[k].second] = k;
  const int step = std::max(1, n / sample);
  std::vector<int> samples;
  for (int i = 0; i < n; i += step) samples.push_back(i);
  std::vector<double> d2(samples.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, samples.size(), 16),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t s = r.begin(); s != r.end(); ++s) {
                        const int i = samples[s];
                        const Eigen::Vector3d& p = points_m[i];
                        double best = std::numeric_limits<double>::infinity();
                        for (int k = rank[i] + 1; k < n; ++k) {  // upwards along the axis
                          const double along = order[k].first - p[axis];
                          if (along * along > best) break;
                          best = std::min(best, SquaredDistance(p, points_m[order[k].second]));
                        }
                        for (int k = rank[i] - 1; k >= 0; --k) {  // and downwards
                          const double along = p[axis] - order[k].first;
                          if (along * along > best) break;
                          best = std::min(best, SquaredDistance(p, points_m[order[k].second]));
                        }
                        d2[s] = best;
                      }
                    });
  std::nth_element(d2.begin(), d2.begin() + d2.size() / 2, d2.end());
  return std::sqrt(d2[d2.size() / 2]);
}

}  // namespace surfcap
