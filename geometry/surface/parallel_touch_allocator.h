// An allocator for the per-point arrays (SurfaceAnalysis::points and Phase B's results, hundreds of
// MB; the output stage's value lists, 8 MB each at 10^6 points). Fresh memory costs a page fault per page on
// first touch, and on virtual machines that is slow: measured here, 360 MB/s from one thread, 710 MB/s from
// two, against 20 GB/s for memory already touched; constructing 10^6 SurfacePoints (608 MB) serially took 2.4
// s. This allocator writes large blocks once on all TBB threads before handing them out, so that
// std::vector's serial construction then runs on resident memory.
#pragma once

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstddef>
#include <cstring>
#include <memory>
#include <vector>

namespace surfcap {

template <typename T>
struct ParallelTouchAllocator {
  using value_type = T;
  static constexpr std::size_t kParallelFromBytes = std::size_t(4)
                                                    << 20;  ///< Smaller blocks: as std::allocator.

  ParallelTouchAllocator() = default;
  template <typename U>
  ParallelTouchAllocator(const ParallelTouchAllocator<U>&) {}

  T* allocate(std::size_t n) {
    T* p = std::allocator<T>().allocate(n);
    const std::size_t bytes = n * sizeof(T);
    if (bytes >= kParallelFromBytes) {
      char* raw = reinterpret_cast<char*>(p);
      constexpr std::size_t kChunk = std::size_t(2) << 20;
      tbb::parallel_for(std::size_t(0), (bytes + kChunk - 1) / kChunk, [&](std::size_t i) {
        std::memset(raw + i * kChunk, 0, std::min(kChunk, bytes - i * kChunk));
      });
    }
    return p;
  }
  void deallocate(T* p, std::size_t n) { std::allocator<T>().deallocate(p, n); }

  template <typename U>
  bool operator==(const ParallelTouchAllocator<U>&) const {
    return true;
  }
  template <typename U>
  bool operator!=(const ParallelTouchAllocator<U>&) const {
    return false;
  }
};

/// A std::vector whose large allocations are first touched in parallel.
template <typename T>
using ParallelTouchVector = std::vector<T, ParallelTouchAllocator<T>>;

}  // namespace surfcap
