// A child process that reports through a pipe: the isolated parser (isolated_parse.h) and the
// bench's runs (pipeline/bench/benchmark.h) both start theirs here.
#pragma once

#include <sys/resource.h>
#include <sys/types.h>

#include <functional>
#include <string>

namespace surfcap {

/// A running child and the read end of the pipe it writes to.
struct PipedChild {
  pid_t pid = -1;
  int fd = -1;
};

/// Forks a child that runs `in_child(write_fd)`; `in_child` should end the child (_exit or exec):
/// if it returns, the child exits with 127. Throws SurfcapError(kExitInternal) if the pipe or the
/// fork fails.
PipedChild ForkWithPipe(const std::function<void(int write_fd)>& in_child);

/// How a child ended.
struct ChildOutcome {
  std::string output;  ///< Everything it wrote to the pipe.
  int status = 0;      ///< As waitpid reports it.
  struct rusage usage {};
};

/// Reads everything the child writes until it closes the pipe, then waits for it; both retry when a
/// signal interrupts them (EINTR).
ChildOutcome FinishChild(const PipedChild& child);

}  // namespace surfcap
