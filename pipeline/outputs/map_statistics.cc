#include "pipeline/outputs/map_statistics.h"

namespace surfcap {

Stats StatsOf(Values& v) {
  Stats s;
  s.count = static_cast<int>(v.size());
  if (v.empty()) return s;
  // The element a full sort would put at size / 2, in O(n) (the summary has ten of these at 10^6 points).
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  s.median = v[v.size() / 2];
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  s.min = *lo;
  s.max = *hi;
  return s;
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

Histogram HistogramOf(const Values& value, const std::vector<bool>& ok, double lo, double hi, int bins) {
  Histogram h;
  h.counts.assign(std::max(bins, 1), 0);
  const double width = (hi - lo) / h.counts.size();
  for (size_t v = 0; v < value.size(); ++v) {
    if (!ok[v]) continue;
    if (value[v] < lo) {
      ++h.below;
    } else if (value[v] > hi) {
      ++h.above;
    } else {
      const size_t bin = width > 0 ? static_cast<size_t>((value[v] - lo) / width) : 0;
      ++h.counts[std::min(bin, h.counts.size() - 1)];
    }
  }
  return h;
}

}  // namespace surfcap
