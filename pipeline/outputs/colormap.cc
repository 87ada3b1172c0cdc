#include "pipeline/outputs/colormap.h"

#include <algorithm>
#include <cmath>

namespace surfcap {
namespace {

// Nine evenly spaced control points of each map (sRGB).
constexpr std::array<std::array<int, 3>, 9> kCoolWarm = {{{59, 76, 192},
                                                          {98, 130, 234},
                                                          {141, 176, 254},
                                                          {184, 208, 249},
                                                          {221, 221, 221},
                                                          {245, 196, 173},
                                                          {244, 154, 123},
                                                          {222, 96, 77},
                                                          {180, 4, 38}}};
constexpr std::array<std::array<int, 3>, 9> kViridis = {{{68, 1, 84},
                                                         {71, 44, 122},
                                                         {59, 81, 139},
                                                         {44, 113, 142},
                                                         {33, 144, 141},
                                                         {39, 173, 129},
                                                         {92, 200, 99},
                                                         {170, 220, 50},
                                                         {253, 231, 37}}};

}  // namespace

const char* ColourMapName(ColourMap m) { return m == ColourMap::kCoolWarm ? "coolwarm" : "viridis"; }

Rgba MapColour(ColourMap m, double t) {
  const auto& table = m == ColourMap::kCoolWarm ? kCoolWarm : kViridis;
  if (!(t >= 0)) t = 0;  // also NaN
  if (t > 1) t = 1;
  const double x = t * 8;
  const int i = std::min(7, static_cast<int>(x));
  const double f = x - i;
  Rgba c{0, 0, 0, 255};
  for (int k = 0; k < 3; ++k) {
    c[k] = static_cast<std::uint8_t>(std::lround(table[i][k] * (1 - f) + table[i + 1][k] * f));
  }
  return c;
}

std::array<double, 2> RobustRange(ColourMap m, std::vector<double> values, double percentile,
                                  double min_half_range) {
  return RobustRange(m, values.data(), values.size(), percentile, min_half_range);
}

std::array<double, 2> RobustRange(ColourMap m, double* values, size_t count, double percentile,
                                  double min_half_range) {
  if (count == 0) return {-1, 1};  // nothing ok: the map is all grey
  auto at = [&](double p) {
    const size_t k = std::min(count - 1, static_cast<size_t>(p * (count - 1) + 0.5));
    std::nth_element(values, values + k, values + count);
    return values[k];
  };
  if (m == ColourMap::kCoolWarm) {
    for (size_t i = 0; i < count; ++i) values[i] = std::abs(values[i]);
    double r = std::max(at(percentile), min_half_range);
    if (!(r > 0)) r = 1;
    return {-r, r};
  }
  double lo = at(1 - percentile), hi = at(percentile);
  if (!(hi > lo)) hi = lo + 1;
  return {lo, hi};
}

}  // namespace surfcap
