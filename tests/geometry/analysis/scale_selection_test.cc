#include "geometry/analysis/scale_selection.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace surfcap {
namespace {

TEST(LargestConsistentScale, EmptyAndSingle) {
  EXPECT_EQ(LargestConsistentScale({}, 2), -1);
  EXPECT_EQ(LargestConsistentScale({{5, 1}}, 2), 0);
  EXPECT_EQ(LargestConsistentScale({{5, 0}}, 2), 0);  // an exact first estimate is still the first
}

// Noise shrinking by 2 per step around H = 10 until a bias of 1 appears at step 4: intervals of
// half-width 2 s_j stay consistent up to step 3 and the biased one misses them.
TEST(LargestConsistentScale, StopsBeforeTheFirstBiasedEstimate) {
  const std::vector<ScaleEstimate> ladder{{10.3, 0.4}, {9.9, 0.2}, {10.05, 0.1}, {10.0, 0.05}, {11.0, 0.025}};
  EXPECT_EQ(LargestConsistentScale(ladder, 2), 3);
  // Wide enough intervals accept the bias.
  EXPECT_EQ(LargestConsistentScale(ladder, 40), 4);
}

// A biased estimate between consistent ones ends the ladder: later ones are not looked at.
TEST(LargestConsistentScale, TheFirstMissEndsTheLadder) {
  EXPECT_EQ(LargestConsistentScale({{0, 1}, {5, 1}, {0, 1}}, 2), 0);
}

TEST(LargestConsistentScale, BadNoiseEndsTheLadder) {
  EXPECT_EQ(LargestConsistentScale({{0, 1}, {0, -1}, {0, 1}}, 2), 0);
  EXPECT_EQ(LargestConsistentScale({{0, 1}, {0, NAN}}, 2), 0);
  EXPECT_EQ(LargestConsistentScale({{NAN, 1}}, 2), -1);
}

// The documented default: on unbiased ladders of 7 estimates whose noise halves per step (as
// sqrt(2) steps of the radius do to a jet's noise), gamma = 2 keeps all 7 consistent in 84 % of
// 20,000 draws.
TEST(LargestConsistentScale, NoiseOnlyLaddersMostlyReachTheTop) {
  std::mt19937 rng(7);
  std::normal_distribution<double> normal(0, 1);
  int full = 0;
  const int draws = 20000;
  for (int d = 0; d < draws; ++d) {
    std::vector<ScaleEstimate> ladder;
    double s = 1;
    for (int j = 0; j < 7; ++j, s /= 2) ladder.push_back({3 + s * normal(rng), s});
    if (LargestConsistentScale(ladder, 2) == 6) ++full;
  }
  EXPECT_GE(full, 0.80 * draws);
  EXPECT_LE(full, 0.88 * draws);
}

TEST(ScaleSelectionOptions, Check) {
  ScaleSelectionOptions o;
  EXPECT_NO_THROW(o.Check());
  o.interval_half_width = 0;
  EXPECT_THROW(o.Check(), std::invalid_argument);
  o = {};
  o.points_per_fit = 10;
  EXPECT_THROW(o.Check(), std::invalid_argument);
}

}  // namespace
}  // namespace surfcap
