#include "pipeline/io/fork_with_pipe.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>

#include "pipeline/io/errors.h"

namespace surfcap {

PipedChild ForkWithPipe(const std::function<void(int write_fd)>& in_child) {
  int fd[2];
  if (::pipe(fd) != 0) throw SurfcapError(kExitInternal, "cannot create a pipe for a child process");
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fd[0]);
    ::close(fd[1]);
    throw SurfcapError(kExitInternal, "cannot fork a child process");
  }
  if (pid == 0) {
    ::close(fd[0]);
    in_child(fd[1]);
    _exit(127);
  }
  ::close(fd[1]);
  return {pid, fd[0]};
}

ChildOutcome FinishChild(const PipedChild& child) {
  ChildOutcome out;
  char buffer[1 << 16];
  for (;;) {
    const ssize_t n = ::read(child.fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    out.output.append(buffer, static_cast<size_t>(n));
  }
  ::close(child.fd);
  while (::wait4(child.pid, &out.status, 0, &out.usage) < 0 && errno == EINTR) {
  }
  return out;
}

}  // namespace surfcap
