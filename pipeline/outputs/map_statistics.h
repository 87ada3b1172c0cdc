// Per-point value lists of the maps and their statistics (min, median, max) for the summary.
#pragma once

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <vector>

#include "geometry/surface/parallel_touch_allocator.h"

namespace surfcap {

/// Per-point value lists (8 MB each at 10^6 points, a dozen of them): first touched in parallel.
using Values = std::vector<double, ParallelTouchAllocator<double>>;

struct Stats {
  double min = 0, median = 0, max = 0;
  int count = 0;
};

/// min, median (the element a full sort would put at size / 2) and max of `v`, which it reorders.
Stats StatsOf(Values& v);

/// The element at rank p (0..1) of `v`, 0 for an empty list.
double Percentile(std::vector<double> v, double p);

/// Counts of the values where ok in `bins` equal bins over [lo, hi] (the top edge in the last bin),
/// and of those below lo and above hi.
struct Histogram {
  std::vector<int> counts;
  int below = 0, above = 0;
};
Histogram HistogramOf(const Values& value, const std::vector<bool>& ok, double lo, double hi, int bins);

/// value(v) at every point v with ok[v], 0 elsewhere; in parallel.
template <typename Value>
Values MapValues(const std::vector<bool>& ok, const Value& value) {
  Values out(ok.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, ok.size(), 1 << 14),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t v = r.begin(); v != r.end(); ++v)
                        out[v] = ok[v] ? value(static_cast<int>(v)) : 0.0;
                    });
  return out;
}

/// value(v) at the points v with ok[v], in index order; gathered in parallel (blocks counted, then
/// filled from their offsets).
template <typename Value>
Values OkValues(const std::vector<bool>& ok, const Value& value) {
  constexpr size_t kBlock = 1 << 15;
  const size_t n = ok.size(), blocks = (n + kBlock - 1) / kBlock;
  std::vector<size_t> start(blocks + 1, 0);
  tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
    for (size_t v = b * kBlock; v < std::min(n, (b + 1) * kBlock); ++v) start[b + 1] += ok[v];
  });
  for (size_t b = 0; b < blocks; ++b) start[b + 1] += start[b];
  Values out(start[blocks]);
  tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
    size_t at = start[b];
    for (size_t v = b * kBlock; v < std::min(n, (b + 1) * kBlock); ++v) {
      if (ok[v]) out[at++] = value(static_cast<int>(v));
    }
  });
  return out;
}

/// The statistics of value(v) over the points v with ok[v].
template <typename Value>
Stats OkStats(const std::vector<bool>& ok, const Value& value) {
  Values values = OkValues(ok, value);
  return StatsOf(values);
}

}  // namespace surfcap
