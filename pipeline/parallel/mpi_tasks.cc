#include "pipeline/parallel/mpi_tasks.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>

#include "pipeline/io/errors.h"

#ifdef SURFCAP_HAVE_MPI
#define OMPI_SKIP_MPICXX 1  // the C API only: Open MPI's (deprecated) C++ bindings need another library
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace surfcap {
namespace {

#ifdef SURFCAP_HAVE_MPI

// One candidate as doubles (exact: every field is a double, an int or a bool).
constexpr int kFields = 14;

void Pack(const EvaluatedCandidate& c, std::vector<double>& out) {
  const PlacementParameters& p = c.parameters;
  const PlacementScore& s = c.score;
  out.insert(out.end(), {p.bottom_centre_in_base_m.x(), p.bottom_centre_in_base_m.y(),
                         p.bottom_centre_in_base_m.z(), p.yaw_rad, p.roll_rad, p.pitch_rad, p.tool_roll_rad,
                         s.objective, s.min_feed_m_s, s.mean_capability_m_s, s.coverage,
                         static_cast<double>(s.branch), s.feasible ? 1.0 : 0.0,
                         static_cast<double>(c.stage)});
}

EvaluatedCandidate Unpack(const double* f) {
  EvaluatedCandidate c;
  c.parameters.bottom_centre_in_base_m = Eigen::Vector3d(f[0], f[1], f[2]);
  c.parameters.yaw_rad = f[3];
  c.parameters.roll_rad = f[4];
  c.parameters.pitch_rad = f[5];
  c.parameters.tool_roll_rad = f[6];
  c.score.objective = f[7];
  c.score.min_feed_m_s = f[8];
  c.score.mean_capability_m_s = f[9];
  c.score.coverage = f[10];
  c.score.branch = static_cast<Branch>(f[11]);
  c.score.feasible = f[12] != 0;
  c.stage = static_cast<int>(f[13]);
  return c;
}

// This rank's tasks (t = rank, rank + size, ...) on its threads, packed: per task its count, then its
// candidates.
std::vector<double> RunOwnTasks(const MpiWorld& world, int n, const CandidateTask& task) {
  std::vector<int> own;
  for (int t = world.rank; t < n; t += world.size) own.push_back(t);
  std::vector<std::vector<EvaluatedCandidate>> done(own.size());
  try {
    tbb::parallel_for(0, static_cast<int>(own.size()), [&](int k) { done[k] = task(own[k]); });
  } catch (const std::exception& e) {
    // The other ranks wait for this one's results: end the whole run rather than leave them waiting.
    std::fprintf(stderr, "surfcap (MPI rank %d): internal error: %s\n", world.rank, e.what());
    MPI_Abort(MPI_COMM_WORLD, kExitInternal);
  }
  std::vector<double> packed;
  for (const std::vector<EvaluatedCandidate>& candidates : done) {
    packed.push_back(static_cast<double>(candidates.size()));
    for (const EvaluatedCandidate& c : candidates) Pack(c, packed);
  }
  return packed;
}

std::vector<std::vector<EvaluatedCandidate>> RunOverRanks(const MpiWorld& world, int n,
                                                          const CandidateTask& task) {
  const std::vector<double> packed = RunOwnTasks(world, n, task);
  const int length = static_cast<int>(packed.size());
  std::vector<int> lengths(world.size), offsets(world.size);
  MPI_Allgather(&length, 1, MPI_INT, lengths.data(), 1, MPI_INT, MPI_COMM_WORLD);
  long total = 0;
  for (int r = 0; r < world.size; ++r) {
    offsets[r] = static_cast<int>(total);
    total += lengths[r];
  }
  std::vector<double> all(static_cast<size_t>(total));
  MPI_Allgatherv(packed.data(), length, MPI_DOUBLE, all.data(), lengths.data(), offsets.data(), MPI_DOUBLE,
                 MPI_COMM_WORLD);
  std::vector<std::vector<EvaluatedCandidate>> out(std::max(n, 0));
  for (int r = 0; r < world.size; ++r) {
    const double* f = all.data() + offsets[r];
    for (int t = r; t < n; t += world.size) {
      const int count = static_cast<int>(*f++);
      for (int k = 0; k < count; ++k, f += kFields) out[t].push_back(Unpack(f));
    }
  }
  return out;
}

// This rank's block of the items, filled by `fill`, then every rank's blocks all-gathered. The items
// travel as one MPI type of item_bytes, so that counts stay ints up to 2^31 items.
void ShareOverRanks(const MpiWorld& world, long n, std::size_t item_bytes, void* items,
                    const std::function<void(long, long)>& fill) {
  const long begin = ItemShare::BlockBegin(n, world.rank, world.size);
  const long end = ItemShare::BlockBegin(n, world.rank + 1, world.size);
  try {
    fill(begin, end);
  } catch (const std::exception& e) {
    // The other ranks wait for this one's block: end the whole run rather than leave them waiting.
    std::fprintf(stderr, "surfcap (MPI rank %d): internal error: %s\n", world.rank, e.what());
    MPI_Abort(MPI_COMM_WORLD, kExitInternal);
  }
  MPI_Datatype item;
  MPI_Type_contiguous(static_cast<int>(item_bytes), MPI_BYTE, &item);
  MPI_Type_commit(&item);
  std::vector<int> counts(world.size), offsets(world.size);
  for (int r = 0; r < world.size; ++r) {
    offsets[r] = static_cast<int>(ItemShare::BlockBegin(n, r, world.size));
    counts[r] = static_cast<int>(ItemShare::BlockBegin(n, r + 1, world.size)) - offsets[r];
  }
  MPI_Allgatherv(MPI_IN_PLACE, 0, item, items, counts.data(), offsets.data(), item, MPI_COMM_WORLD);
  MPI_Type_free(&item);
}

#endif  // SURFCAP_HAVE_MPI

// The first of `names` set in the environment, as an integer; -1 when none is.
int FirstEnvironmentInteger(std::initializer_list<const char*> names) {
  for (const char* name : names) {
    if (const char* value = std::getenv(name)) return std::atoi(value);
  }
  return -1;
}

}  // namespace

int LaunchedWorldSize() {
  const int size = FirstEnvironmentInteger({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"});
  if (size >= 0) return std::max(1, size);
  return std::getenv("PMIX_RANK") ? 1 : 0;
}

int LaunchedRank() {
  return std::max(0, FirstEnvironmentInteger({"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"}));
}

bool MpiBuilt() {
#ifdef SURFCAP_HAVE_MPI
  return true;
#else
  return false;
#endif
}

MpiSession::MpiSession() {
  const int launched = LaunchedWorldSize();
  if (launched == 0) return;
#ifdef SURFCAP_HAVE_MPI
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  world_.active = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &world_.rank);
  MPI_Comm_size(MPI_COMM_WORLD, &world_.size);
  MPI_Comm local;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, world_.rank, MPI_INFO_NULL, &local);
  MPI_Comm_size(local, &world_.local_size);
  MPI_Comm_free(&local);
#else
  if (launched > 1)
    throw SurfcapError(kExitUsage, "launched by mpirun with " + std::to_string(launched) +
                                       " processes, but this surfcap was built without MPI (each would run "
                                       "the whole search): install libopenmpi-dev and rebuild");
#endif
}

MpiSession::~MpiSession() {
#ifdef SURFCAP_HAVE_MPI
  if (world_.active) MPI_Finalize();
#endif
}

CandidateTasks MpiSession::Tasks() const {
#ifdef SURFCAP_HAVE_MPI
  if (world_.size > 1) {
    const MpiWorld world = world_;
    return [world](int n, const CandidateTask& task) { return RunOverRanks(world, n, task); };
  }
#endif
  return RunTasksOnThreads;
}

ItemShare MpiSession::Share() const {
  ItemShare share;
#ifdef SURFCAP_HAVE_MPI
  if (world_.size > 1) {
    const MpiWorld world = world_;
    share.parts = world.size;
    share.run = [world](long n, std::size_t item_bytes, void* items,
                        const std::function<void(long, long)>& fill) {
      if (n > std::numeric_limits<int>::max()) {
        throw std::length_error("more than 2^31 points to share over MPI ranks");
      }
      ShareOverRanks(world, n, item_bytes, items, fill);
    };
  }
#endif
  return share;
}

}  // namespace surfcap
