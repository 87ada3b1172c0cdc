// Processes sharing a loop (ItemShare, as under mpirun) simulated in one, for the tests.
#pragma once

#include <algorithm>
#include <functional>
#include <vector>

#include "geometry/surface/item_share.h"

namespace surfcap::test {

/// `parts` processes simulated in one: each part's block is filled on a copy of the items as they were
/// before the loop (so a block cannot see what another part computed), then the blocks are put
/// together, as MPI's exchange does (pipeline/parallel/mpi_tasks.cc).
inline ItemShare SimulatedProcesses(int parts) {
  ItemShare share;
  share.parts = parts;
  share.run = [parts](long n, std::size_t item_bytes, void* items,
                      const std::function<void(long, long)>& fill) {
    char* bytes = static_cast<char*>(items);
    const std::vector<char> before(bytes, bytes + n * item_bytes);
    std::vector<char> after(before.size());
    for (int part = 0; part < parts; ++part) {
      std::copy(before.begin(), before.end(), bytes);
      const long begin = ItemShare::BlockBegin(n, part, parts),
                 end = ItemShare::BlockBegin(n, part + 1, parts);
      fill(begin, end);
      std::copy(bytes + begin * item_bytes, bytes + end * item_bytes, after.begin() + begin * item_bytes);
    }
    std::copy(after.begin(), after.end(), bytes);
  };
  return share;
}

}  // namespace surfcap::test
