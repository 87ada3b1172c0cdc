// The memory plan behind --memory (pipeline/job/memory_budget.h): the whole run where it fits, else the
// largest tiles that fit, else tiles that add a tenth to what is held and a "not within the cap".
#include "pipeline/job/memory_budget.h"

#include <gtest/gtest.h>

#include <cmath>

namespace surfcap {
namespace {

constexpr double kGB = 1e9;

TEST(MemoryBudget, TheWholeRunWhereItFits) {
  const MemoryJob cloud{1000000, false, false};
  const MemoryPlan plan = PlanMemory(WholeRunBytes(cloud) + 1, cloud);
  EXPECT_EQ(plan.tile_points, 0);
  EXPECT_TRUE(plan.within_cap);
  EXPECT_DOUBLE_EQ(plan.estimate_bytes, WholeRunBytes(cloud));
  // Phase B holds more than Phase A, and a mesh more than a cloud.
  EXPECT_GT(WholeRunBytes({1000000, false, true}), WholeRunBytes(cloud));
  EXPECT_GT(WholeRunBytes({1000000, true, false}), WholeRunBytes(cloud));
}

// Between what a tiled run holds (plus its smallest tile) and the whole run: the largest tile that fits.
TEST(MemoryBudget, TheLargestTilesThatFit) {
  for (const MemoryJob job : {MemoryJob{3000000, false, false}, MemoryJob{100000000, false, true}}) {
    const double held = TiledRunHeldBytes(job);
    const double smallest = held + TileBytes(static_cast<long long>(LoadedPoints(kSmallestTilePoints, 64)));
    ASSERT_LT(smallest, WholeRunBytes(job));
    for (const double cap : {smallest + 1, 0.5 * (smallest + WholeRunBytes(job)), WholeRunBytes(job) - 1}) {
      const MemoryPlan plan = PlanMemory(cap, job);
      EXPECT_TRUE(plan.within_cap) << cap;
      EXPECT_GE(plan.tile_points, kSmallestTilePoints) << cap;
      EXPECT_LE(plan.estimate_bytes, cap) << cap;
      EXPECT_NEAR(plan.estimate_bytes,
                  held + TileBytes(static_cast<long long>(LoadedPoints(plan.tile_points, 64))), 1)
          << cap;
      // The largest: 1 % more points would not fit.
      const long long more = plan.tile_points + plan.tile_points / 100 + 1;
      EXPECT_GT(held + TileBytes(static_cast<long long>(LoadedPoints(more, 64))), cap) << cap;
    }
  }
}

// A cap below what is held whole cannot be met: tiles adding about a tenth, and the run is told so.
TEST(MemoryBudget, ACapThatCannotBeMet) {
  const MemoryJob job{100000000, false, false};  // 10^8 points: ~35 GB held whole today
  const MemoryPlan plan = PlanMemory(8 * kGB, job);
  EXPECT_FALSE(plan.within_cap);
  EXPECT_GT(plan.estimate_bytes, 30 * kGB);
  const double tile = plan.estimate_bytes - TiledRunHeldBytes(job);
  EXPECT_NEAR(tile / TiledRunHeldBytes(job), kFallbackShare, 0.01);
  // A small cloud: tiles of the smallest size.
  const MemoryPlan small = PlanMemory(0.05 * kGB, {63001, false, false});
  EXPECT_FALSE(small.within_cap);
  EXPECT_EQ(small.tile_points, kSmallestTilePoints);
  // A mesh is analysed whole, a cloud of at most the smallest tile too.
  for (const MemoryJob whole :
       {MemoryJob{1000000, true, true}, MemoryJob{kSmallestTilePoints, false, false}}) {
    const MemoryPlan p = PlanMemory(0.01 * kGB, whole);
    EXPECT_EQ(p.tile_points, 0);
    EXPECT_FALSE(p.within_cap);
  }
}

TEST(MemoryBudget, HalosOfASquareCore) {
  EXPECT_DOUBLE_EQ(LoadedPoints(0, 64), 128.0 * 128);
  EXPECT_DOUBLE_EQ(LoadedPoints(100 * 100, 64), 228.0 * 228);
  EXPECT_DOUBLE_EQ(LoadedPoints(250000, 0), 250000);
}

TEST(MemoryBudget, ThePeaksAreMeasured) {
  EXPECT_GT(PeakResidentBytes(), 1e6);  // a test binary holds more than a megabyte
  EXPECT_GE(PeakChildResidentBytes(), 0);
  EXPECT_GT(PhysicalMemoryBytes(), PeakResidentBytes());
}

}  // namespace
}  // namespace surfcap
