// Colour maps baked into the output PLYs (MeshLab shows per-vertex colour and one scalar).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "pipeline/io/ply_writer.h"

namespace surfcap {

constexpr Rgba kNeutralGrey = {128, 128, 128, 255};  ///< Points whose status is not ok.

enum class ColourMap {
  kCoolWarm,  ///< Moreland's diverging blue-white-red: for signed values symmetric about 0.
  kViridis,   ///< Perceptually uniform sequential purple-green-yellow: for magnitudes.
};
const char* ColourMapName(ColourMap m);

/// Colour of t in [0, 1] (clamped).
Rgba MapColour(ColourMap m, double t);

/// The value range to colour: for kCoolWarm [-r, r] with r the `percentile` of |v|, at least
/// `min_half_range` (so that a flat part's rounding noise is not drawn as a pattern); for kViridis
/// [p(1 - percentile), p(percentile)]. Robust to a few extreme points. Values must be finite.
std::array<double, 2> RobustRange(ColourMap m, std::vector<double> values, double percentile = 0.98,
                                  double min_half_range = 0);
/// The same on `count` values at `values`, in place: reorders them and may overwrite them.
std::array<double, 2> RobustRange(ColourMap m, double* values, size_t count, double percentile = 0.98,
                                  double min_half_range = 0);

}  // namespace surfcap
