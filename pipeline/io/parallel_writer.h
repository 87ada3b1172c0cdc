// Writes a run's output files on TBB's threads, a few at a time: two files written side by side fill
// the page cache twice as fast as one (the kernel serialises writes to one file), each through a
// small buffer of its own. Their order in the OutputSet is the order they were asked for, whatever
// the thread count. What a writer reads must stay unchanged until Flush().
#pragma once

#include <tbb/task_group.h>

#include <functional>
#include <string>
#include <vector>

#include "pipeline/io/file_io.h"
#include "pipeline/io/ply_writer.h"

namespace surfcap {

class ParallelWriter {
 public:
  ParallelWriter(OutputSet& files, int max_pending);
  ~ParallelWriter();  ///< Waits for every task: none may run on meshes that are going away.
  ParallelWriter(const ParallelWriter&) = delete;
  ParallelWriter& operator=(const ParallelWriter&) = delete;

  /// `mesh` as a binary PLY at `path`.
  void Ply(const std::string& path, const PlyMesh& mesh);
  /// What `make` returns, at `path`.
  void File(const std::string& path, std::function<std::string()> make);
  /// Waits for every pending file (rethrowing what a writer threw).
  void Flush();

 private:
  // Writes output `index` of `files`, using `buffer` (its memory kept from file to file) as it likes.
  using Job = std::function<void(OutputSet& files, int index, std::string& buffer)>;
  void Run(const std::string& path, Job job);
  OutputSet& files_;
  int max_pending_, running_ = 0;
  std::vector<std::string> buffers_;  // one per file in flight, reused
  tbb::task_group tasks_;
};

}  // namespace surfcap
