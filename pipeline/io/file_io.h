// Reading inputs whole and writing outputs atomically (temporary file in the same folder, then
// rename), so that a failed or interrupted run never leaves a half-written file behind.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <vector>

namespace surfcap {

/// The whole file. Throws SurfcapError(kExitBadInput) naming the file if it is missing, a
/// directory or unreadable.
std::string ReadWholeFile(const std::string& path);

/// The file's first `max_bytes` (all of it when shorter), and its size in `file_bytes`. Throws as
/// ReadWholeFile.
std::string ReadFileHead(const std::string& path, std::size_t max_bytes, std::int64_t& file_bytes);

/// Writes `content` to `path` through a temporary (OutputSet's) given its name at the end. Throws
/// SurfcapError(kExitIo) on failure, leaving neither file.
void AtomicWriteFile(const std::string& path, const std::string& content);

/// Creates the output folder (and parents) if needed; throws SurfcapError(kExitIo).
void EnsureDirectory(const std::string& dir);

/// Removes every temporary file still being written; async-signal-safe (for SIGINT/SIGTERM).
void RemovePendingTemporaries() noexcept;

/// Installs SIGINT/SIGTERM handlers that remove pending temporaries and exit with 130.
void InstallInterruptCleanup();

/// The same file, as far as the file system can tell (device and inode).
bool SameFile(const std::string& a, const std::string& b);

/// The running program's own file (the target of /proc/self/exe); "/proc/self/exe" itself if the
/// link cannot be read.
std::string RunningProgramPath();

/// Removes the given files, ignoring errors (used to undo a run's outputs after a failure).
void RemoveFiles(const std::vector<std::string>& paths) noexcept;

/// A run's outputs, all or nothing: each file is written as soon as its content exists to a
/// temporary file in its folder (so that large outputs do not pile up in memory), Commit() names them
/// all. The temporaries are unnamed (O_TMPFILE, linked at Commit through /proc/self/fd) where the file
/// system allows: they vanish with the process however it ends, SIGKILL included (mpirun kills its
/// ranks 40 ms after passing Ctrl-C on as SIGTERM). Elsewhere they are named "path.tmp-<pid>-<n>" and
/// renamed. Without a Commit (an exception, Ctrl-C) every temporary is removed, and a failed Commit
/// removes what it had named. An output that would overwrite `input` is refused.
///
/// Open() fixes a file's place in paths() and creates its temporary; Write() fills it, and may be
/// called from several threads at once for different files (two files written side by side copy
/// into the page cache twice as fast as one: the kernel serialises writes to one file).
class OutputSet {
 public:
  OutputSet(std::string dir, std::string input) : dir_(std::move(dir)), input_(std::move(input)) {}
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  /// Open() then Write(). Throws SurfcapError(kExitIo).
  void Add(const std::string& path, const std::string& content);
  void Add(const std::string& path, const std::function<const std::string*()>& next);
  /// Creates `path`'s temporary; returns the index for Write(). Throws SurfcapError(kExitIo).
  int Open(const std::string& path);
  /// Writes the content produced piece by piece (a table too large to hold in memory): `next`
  /// returns the next piece, or nullptr when there is no more; each piece is written before the next
  /// is asked for (so it need only live until then). Once per index. A failure, or an exception from
  /// `next`, removes the temporary and propagates (SurfcapError(kExitIo) for the file system's).
  void Write(int index, const std::function<const std::string*()>& next);
  void Write(int index, const std::string& content);
  void Commit();  ///< Throws SurfcapError(kExitIo), and std::logic_error if a file was not written.
  const std::vector<std::string>& paths() const { return paths_; }

 private:
  // A temporary is unnamed where the file system allows (O_TMPFILE: it vanishes with the process however
  // the process ends, SIGKILL included, and is linked to its name at Commit), else named `tmp` and
  // removed by the destructor or the interrupt handler.
  struct Pending {
    std::string tmp;  // empty for an unnamed temporary
    int fd = -1;      // open until written (an unnamed one's until committed)
    int slot = -1;    // a named one: in the signal handler's list while the temporary exists
    bool written = false;
  };
  std::string dir_, input_;
  std::vector<std::string> paths_;
  std::deque<Pending> pending_;  // a deque: Write() holds a reference while Open() appends
  std::mutex mutex_;             // guards paths_ and pending_'s shape (not an element being written)
  bool committed_ = false;
};

}  // namespace surfcap
