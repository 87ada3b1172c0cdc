// Reading inputs whole and writing outputs atomically (temporary file in the same folder, then
// rename), so that a failed or interrupted run never leaves a half-written file behind.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace surfcap {

/// The whole file. Throws SurfcapError(kExitBadInput) naming the file if it is missing, a
/// directory or unreadable.
std::string ReadWholeFile(const std::string& path);

/// Writes `content` to `path` through "path.tmp-<pid>" and rename(2). Throws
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

/// Removes the given files, ignoring errors (used to undo a run's outputs after a failure).
void RemoveFiles(const std::vector<std::string>& paths) noexcept;

/// A run's outputs, all or nothing: Add() writes each file's content at once to a temporary file
/// beside it (so that large outputs do not pile up in memory), Commit() renames them all. Without a
/// Commit (an exception, Ctrl-C) every temporary is removed, and a failed Commit removes what it had
/// renamed. An output that would overwrite `input` is refused.
class OutputSet {
 public:
  OutputSet(std::string dir, std::string input) : dir_(std::move(dir)), input_(std::move(input)) {}
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  void Add(const std::string& path, const std::string& content);  ///< Throws SurfcapError(kExitIo).
  /// The same, for content produced piece by piece (a table too large to hold in memory): `next`
  /// returns the next piece, or nullptr when there is no more; each piece is written before the next
  /// is asked for (so it need only live until then). An exception from `next` removes the temporary
  /// and propagates.
  void Add(const std::string& path, const std::function<const std::string*()>& next);
  void Commit();  ///< Throws SurfcapError(kExitIo).
  const std::vector<std::string>& paths() const { return paths_; }

 private:
  std::string dir_, input_;
  std::vector<std::string> paths_, temporaries_;
  std::vector<int> slots_;
  bool committed_ = false;
};

}  // namespace surfcap
