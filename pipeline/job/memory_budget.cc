#include "pipeline/job/memory_budget.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace surfcap {
namespace {

constexpr double kMB = 1e6;

struct Cost {
  double fixed_bytes, bytes_per_point;
  double At(long long points) const { return fixed_bytes + bytes_per_point * static_cast<double>(points); }
};

Cost WholeCost(const MemoryJob& job) {
  if (job.mesh) return job.robot ? Cost{215 * kMB, 720} : Cost{95 * kMB, 500};
  return job.robot ? Cost{225 * kMB, 700} : Cost{110 * kMB, 420};
}

Cost HeldCost(const MemoryJob& job) { return job.robot ? Cost{190 * kMB, 650} : Cost{90 * kMB, 345}; }

constexpr double kTileBytesPerLoadedPoint = 440;

// The largest core whose tile, halo included, loads at most `loaded` points (the inverse of LoadedPoints).
long long CoreForLoaded(double loaded, double halo_in_spacings) {
  const double side = std::sqrt(std::max(loaded, 0.0)) - 2 * halo_in_spacings;
  return side > 0 ? static_cast<long long>(side * side) : 0;
}

}  // namespace

double WholeRunBytes(const MemoryJob& job) { return WholeCost(job).At(job.points); }

double TiledRunHeldBytes(const MemoryJob& job) {
  return job.mesh ? WholeRunBytes(job) : HeldCost(job).At(job.points);
}

double HeldBytesPerPoint(const MemoryJob& job) {
  return (job.mesh ? WholeCost(job) : HeldCost(job)).bytes_per_point;
}

double WholeBytesPerPoint(const MemoryJob& job) { return WholeCost(job).bytes_per_point; }

double TileBytes(long long loaded) { return kTileBytesPerLoadedPoint * static_cast<double>(loaded); }

double LoadedPoints(long long core, double halo_in_spacings) {
  const double side = std::sqrt(static_cast<double>(std::max(core, 0LL))) + 2 * halo_in_spacings;
  return side * side;
}

MemoryPlan PlanMemory(double cap_bytes, const MemoryJob& job, double halo_in_spacings) {
  MemoryPlan plan;
  plan.estimate_bytes = WholeRunBytes(job);
  if (job.mesh || plan.estimate_bytes <= cap_bytes || job.points <= kSmallestTilePoints) {
    plan.within_cap = plan.estimate_bytes <= cap_bytes;
    return plan;
  }
  const double held = TiledRunHeldBytes(job);
  const double loaded = (cap_bytes - held) / kTileBytesPerLoadedPoint;
  long long core = std::min(CoreForLoaded(loaded, halo_in_spacings), job.points);
  if (held + TileBytes(static_cast<long long>(LoadedPoints(kSmallestTilePoints, halo_in_spacings))) <=
      cap_bytes)
    core = std::max(core, kSmallestTilePoints);  // the inverse's rounding
  if (core >= kSmallestTilePoints) {
    plan.tile_points = core;
  } else {
    const double tenth = kFallbackShare * held / kTileBytesPerLoadedPoint;
    plan.tile_points =
        std::min(std::max(CoreForLoaded(tenth, halo_in_spacings), kSmallestTilePoints), job.points);
    plan.within_cap = false;
  }
  const double tile_loaded =
      std::min(LoadedPoints(plan.tile_points, halo_in_spacings), static_cast<double>(job.points));
  plan.estimate_bytes = held + TileBytes(static_cast<long long>(tile_loaded));
  return plan;
}

double PeakResidentBytes() {
  rusage usage{};
  return ::getrusage(RUSAGE_SELF, &usage) == 0 ? 1024.0 * static_cast<double>(usage.ru_maxrss) : 0;
}

double PeakChildResidentBytes() {
  rusage usage{};
  return ::getrusage(RUSAGE_CHILDREN, &usage) == 0 ? 1024.0 * static_cast<double>(usage.ru_maxrss) : 0;
}

double PhysicalMemoryBytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGESIZE);
  return pages > 0 && page > 0 ? static_cast<double>(pages) * static_cast<double>(page) : 0;
}

}  // namespace surfcap
