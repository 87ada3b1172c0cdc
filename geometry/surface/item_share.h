// A per-item loop split between processes: each process computes one block of the items and the
// blocks are then exchanged, so that every process ends with all of them, exactly as if it had
// computed them itself. The geometry and the kinematics call it on their per-point loops
// (Phase A's fits, Phase B's kinematics) without knowing what runs the processes; the pipeline
// gives them an MPI one under mpirun (pipeline/parallel/mpi_tasks.h) and, by default, none: one
// process computes everything. The items must be plain data (numbers and fixed-size Eigen types,
// no pointers), which are exchanged as their bytes.
#pragma once

#include <cstddef>
#include <functional>

namespace surfcap {

struct ItemShare {
  /// Computes `fill(begin, end)` on this process's block of [0, n), then fills in the other
  /// processes' blocks of `items` (n of `item_bytes` each, contiguous) from theirs. Empty: one
  /// process, `fill(0, n)`.
  using Run = std::function<void(long n, std::size_t item_bytes, void* items,
                                 const std::function<void(long begin, long end)>& fill)>;
  Run run;
  /// The processes the items are split over (1 without `run`).
  int parts = 1;

  /// Block `part` of [0, n) out of `parts` (as the MPI run splits it): [BlockBegin(n, p), BlockBegin(n, p +
  /// 1)).
  static long BlockBegin(long n, int part, int parts) {
    return static_cast<long>(static_cast<long double>(n) * part / parts);
  }
};

/// `fill(begin, end)` computes items [begin, end) of `items` (n of them); with a share over several
/// processes, each computes its block and every process ends with all n.
template <typename T, typename Fill>
void ShareItems(const ItemShare& share, T* items, long n, const Fill& fill) {
  if (!share.run) {
    fill(0L, n);
    return;
  }
  share.run(n, sizeof(T), items, [&fill](long begin, long end) { fill(begin, end); });
}

}  // namespace surfcap
