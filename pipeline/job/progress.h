// Progress on stderr for long runs: "surfcap: fitting  42%" on one line, redrawn at most 100 times.
#pragma once

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>

namespace surfcap {

class Progress {
 public:
  Progress(std::string stage, bool quiet) : stage_(std::move(stage)), quiet_(quiet), tty_(::isatty(2)) {}
  ~Progress() { Done(); }
  void Update(long done, long total) {
    if (quiet_ || total <= 0) return;
    int percent = static_cast<int>(100.0 * done / total);
    if (!tty_) percent -= percent % 25;  // a log file gets a line every 25%
    if (percent <= last_) return;        // workers finish out of order: never go back
    last_ = percent;
    std::fprintf(stderr, tty_ ? "\rsurfcap: %-12s %3d%% (%ld/%ld)" : "surfcap: %-12s %3d%% (%ld/%ld)\n",
                 stage_.c_str(), percent, done, total);
    std::fflush(stderr);
  }
  void Done() {
    if (quiet_ || last_ < 0 || finished_ || !tty_) return;
    finished_ = true;
    std::fprintf(stderr, "\n");
  }

 private:
  std::string stage_;
  bool quiet_;
  bool tty_;
  int last_ = -1;
  bool finished_ = false;
};

}  // namespace surfcap
