// `mpirun -np N surfcap place ...`: the placement search's tasks (kinematics/placement/placement_search.h) split
// over N processes, on one machine or many (Open MPI; plain MPI calls from the main thread only).
//
// Every rank loads the part, runs Phase A and the same search; each task (a global candidate, a local
// start, a node of the picture's grid) runs on one rank only, round robin (task t on rank t mod N, on
// that rank's threads), and the results are all-gathered, so every rank continues with all of them and
// takes the same decisions. Rank 0 alone prints, runs the analysis at the optimum and writes the files:
// they are byte-identical to a single process's.
//
// MPI starts only when the process was launched by mpirun (OMPI_COMM_WORLD_SIZE, PMI_SIZE or
// PMIX_RANK in the environment); otherwise nothing here touches MPI. Built with MPI when CMake finds it
// (SURFCAP_HAVE_MPI); a build without it refuses to run under an mpirun of more than one process.
#pragma once

#include "geometry/surface/item_share.h"
#include "kinematics/placement/placement_search.h"

namespace surfcap {

struct MpiWorld {
  int rank = 0, size = 1;
  /// Ranks on this machine: each rank's default thread count is the machine's cores divided by it.
  int local_size = 1;
  bool active = false;  ///< MPI was started (launched by mpirun).
};

/// True when this build can run under mpirun.
bool MpiBuilt();

/// The process count mpirun announces in the environment (OMPI_COMM_WORLD_SIZE, PMI_SIZE, PMIX_SIZE),
/// 0 when not launched by mpirun.
int LaunchedWorldSize();

/// This process's rank as mpirun announces it in the environment (0 when not launched by mpirun),
/// readable before MPI starts: the ranks but 0 keep quiet about a bad command line they all share.
int LaunchedRank();

/// Starts MPI if the process was launched by mpirun and keeps it until the session is destroyed
/// (MPI_Finalize). Throws SurfcapError(kExitUsage) when launched by an mpirun of N > 1 processes and
/// built without MPI.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  const MpiWorld& world() const { return world_; }
  /// The tasks split over the ranks (RunTasksOnThreads when there is one process).
  CandidateTasks Tasks() const;
  /// Per-point loops split over the ranks in contiguous blocks (rank r computes block r of
  /// ItemShare::BlockBegin), the blocks then all-gathered: every rank ends with every item. Empty when
  /// there is one process.
  ItemShare Share() const;

 private:
  MpiWorld world_;
};

}  // namespace surfcap
