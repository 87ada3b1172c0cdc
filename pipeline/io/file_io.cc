#include "pipeline/io/file_io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "pipeline/io/errors.h"

namespace surfcap {
namespace {

// Up to 64 temporaries in flight; fixed storage so that the signal handler needs no allocation.
constexpr int kSlots = 64;
char g_pending[kSlots][4096];
std::atomic<bool> g_used[kSlots];

int Claim(const std::string& path) {
  if (path.size() >= sizeof(g_pending[0])) return -1;
  for (int i = 0; i < kSlots; ++i) {
    bool expected = false;
    if (g_used[i].compare_exchange_strong(expected, true)) {
      std::memcpy(g_pending[i], path.c_str(), path.size() + 1);
      return i;
    }
  }
  return -1;
}

void Release(int slot) {
  if (slot >= 0) g_used[slot] = false;
}

void OnSignal(int) {
  RemovePendingTemporaries();
  _exit(kExitInterrupted);
}

}  // namespace

namespace {

// The file opened for reading, its size in st.
std::FILE* OpenToRead(const std::string& path, struct stat& st) {
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(path, std::string("cannot open: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw InputError(path, "is a directory, not a file");
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) throw InputError(path, std::string("cannot open: ") + std::strerror(errno));
  return f;
}

}  // namespace

std::string ReadFileHead(const std::string& path, std::size_t max_bytes, std::int64_t& file_bytes) {
  struct stat st;
  std::FILE* f = OpenToRead(path, st);
  file_bytes = static_cast<std::int64_t>(st.st_size);
  std::string head(std::min<std::size_t>(max_bytes, static_cast<std::size_t>(st.st_size)), '\0');
  const std::size_t got = std::fread(head.data(), 1, head.size(), f);
  const bool failed = std::ferror(f);
  std::fclose(f);
  if (failed) throw InputError(path, "read error");
  head.resize(got);
  return head;
}

std::string ReadWholeFile(const std::string& path) {
  struct stat st;
  std::FILE* f = OpenToRead(path, st);
  // Read straight into a string of the file's size (no growth, no copies); a file that grows while
  // it is read is still read to its end.
  std::string data(static_cast<size_t>(st.st_size), '\0');
  size_t got = 0, n;
  while (got < data.size() && (n = std::fread(&data[got], 1, data.size() - got, f)) > 0) got += n;
  data.resize(got);
  char buffer[1 << 16];
  while ((n = std::fread(buffer, 1, sizeof buffer, f)) > 0) data.append(buffer, n);
  const bool failed = std::ferror(f);
  std::fclose(f);
  if (failed) throw InputError(path, "read error");
  return data;
}

void AtomicWriteFile(const std::string& path, const std::string& content) {
  OutputSet one("", "");
  one.Add(path, content);
  one.Commit();
}

void EnsureDirectory(const std::string& dir) {
  if (dir.empty()) return;
  namespace fs = std::filesystem;
  std::error_code error;
  if (fs::is_directory(dir, error)) return;
  // The first part of the path that exists but is not a folder is what to name.
  for (fs::path partial = fs::path(dir); !partial.empty(); partial = partial.parent_path()) {
    if (fs::exists(partial, error) && !fs::is_directory(partial, error)) {
      throw IoError(partial.string(), "exists and is not a directory");
    }
    if (partial == partial.parent_path()) break;
  }
  if (!fs::create_directories(dir, error) && !fs::is_directory(dir)) {
    throw IoError(dir, "cannot create directory: " + error.message());
  }
}

void RemovePendingTemporaries() noexcept {
  for (int i = 0; i < kSlots; ++i) {
    if (g_used[i]) ::unlink(g_pending[i]);
  }
}

void InstallInterruptCleanup() {
  struct sigaction sa;
  std::memset(&sa, 0, sizeof sa);
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  ::sigaction(SIGINT, &sa, nullptr);
  ::sigaction(SIGTERM, &sa, nullptr);
}

bool SameFile(const std::string& a, const std::string& b) {
  std::error_code error;
  return std::filesystem::equivalent(a, b, error);  // false when either does not exist
}

std::string RunningProgramPath() {
  std::error_code error;
  const std::filesystem::path program = std::filesystem::read_symlink("/proc/self/exe", error);
  return error || program.empty() ? "/proc/self/exe" : program.string();
}

void RemoveFiles(const std::vector<std::string>& paths) noexcept {
  for (const std::string& p : paths) ::unlink(p.c_str());
}

namespace {

// Writes everything `next` produces to fd and closes it (unless !close_after: an unnamed temporary, closed
// once linked); on any failure closes fd, removes tmp (if named), throws.
void WriteFd(int fd, const std::string& path, const std::string& tmp,
             const std::function<const std::string*()>& next, bool close_after) {
  try {
    while (const std::string* piece = next()) {
      size_t done = 0;
      while (done < piece->size()) {
        const ssize_t w = ::write(fd, piece->data() + done, piece->size() - done);
        if (w < 0) {
          if (errno == EINTR) continue;
          throw IoError(path, std::string("write failed: ") + std::strerror(errno));
        }
        done += static_cast<size_t>(w);
      }
    }
  } catch (...) {
    ::close(fd);
    if (!tmp.empty()) ::unlink(tmp.c_str());
    throw;
  }
  if (close_after && ::close(fd) != 0) {
    const std::string why = std::strerror(errno);
    if (!tmp.empty()) ::unlink(tmp.c_str());
    throw IoError(path, "write failed: " + why);
  }
}

}  // namespace

void OutputSet::Add(const std::string& path, const std::string& content) { Write(Open(path), content); }

void OutputSet::Add(const std::string& path, const std::function<const std::string*()>& next) {
  Write(Open(path), next);
}

int OutputSet::Open(const std::string& path) {
  if (SameFile(path, input_))
    throw IoError(path, "would overwrite the input file; choose another -o or --name");
  std::lock_guard<std::mutex> lock(mutex_);
  if (paths_.empty()) EnsureDirectory(dir_);
  Pending p;
  const std::filesystem::path folder = std::filesystem::path(path).parent_path();
  p.fd = ::open(folder.empty() ? "." : folder.c_str(), O_TMPFILE | O_WRONLY, 0644);
  if (p.fd < 0) {  // a file system without unnamed files: a named temporary
    p.tmp = path + ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(paths_.size());
    p.slot = Claim(p.tmp);
    p.fd = ::open(p.tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }
  if (p.fd < 0) {
    Release(p.slot);
    throw IoError(path, std::string("cannot create: ") + std::strerror(errno));
  }
  paths_.push_back(path);
  pending_.push_back(std::move(p));
  return static_cast<int>(paths_.size()) - 1;
}

void OutputSet::Write(int index, const std::string& content) {
  bool given = false;
  Write(index, [&]() -> const std::string* {
    if (given) return nullptr;
    given = true;
    return &content;
  });
}

void OutputSet::Write(int index, const std::function<const std::string*()>& next) {
  Pending* p;
  std::string path;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (index < 0 || index >= static_cast<int>(pending_.size()) || pending_[index].fd < 0 ||
        pending_[index].written)
      throw std::logic_error("OutputSet::Write: output " + std::to_string(index) + " is not open");
    p = &pending_[index];
    path = paths_[index];
  }
  const int fd = p->fd;
  const bool unnamed = p->tmp.empty();
  if (!unnamed) p->fd = -1;
  try {
    WriteFd(fd, path, p->tmp, next, /*close_after=*/!unnamed);  // on failure: closes, removes, throws
  } catch (...) {
    p->fd = -1;
    Release(p->slot);
    p->slot = -1;
    throw;
  }
  p->written = true;
}

namespace {

// Gives the unnamed temporary open as `fd` the name `path` (through /proc, which needs no privilege).
bool LinkUnnamed(int fd, const std::string& path) {
  const std::string self = "/proc/self/fd/" + std::to_string(fd);
  return ::linkat(AT_FDCWD, self.c_str(), AT_FDCWD, path.c_str(), AT_SYMLINK_FOLLOW) == 0;
}

}  // namespace

void OutputSet::Commit() {
  std::lock_guard<std::mutex> lock(mutex_);
  for (size_t i = 0; i < paths_.size(); ++i) {
    if (!pending_[i].written) throw std::logic_error("OutputSet::Commit: " + paths_[i] + " was not written");
  }
  std::vector<std::string> renamed;
  for (size_t i = 0; i < paths_.size(); ++i) {
    // The previous run's file goes first: renaming over it makes ext4 (auto_da_alloc) allocate and
    // start writing the new file's blocks inside the rename. Measured here, the whole commit took
    // 4-8 ms at 10^4 vertices and 13-23 ms at 10^5 that way, 0.6-0.9 and 2.1-2.6 ms this way (the
    // kernel writes the blocks later, as for files written into a fresh folder). The price: for a
    // moment the path does not exist, and a power cut soon after a run may leave an output empty.
    // A failed unlink (no such file yet) is no error.
    ::unlink(paths_[i].c_str());
    Pending& p = pending_[i];
    const bool unnamed = p.tmp.empty();
    if (unnamed ? !LinkUnnamed(p.fd, paths_[i]) : ::rename(p.tmp.c_str(), paths_[i].c_str()) != 0) {
      const std::string why = std::strerror(errno);
      RemoveFiles(renamed);
      throw IoError(paths_[i],
                    std::string(unnamed ? "cannot link into place: " : "cannot rename into place: ") + why);
    }
    if (unnamed) {
      const bool closed = ::close(p.fd) == 0;
      p.fd = -1;
      if (!closed) {  // a write the kernel could not complete after all
        const std::string why = std::strerror(errno);
        renamed.push_back(paths_[i]);
        RemoveFiles(renamed);
        throw IoError(paths_[i], "write failed: " + why);
      }
    }
    renamed.push_back(paths_[i]);
    Release(pending_[i].slot);
    pending_[i].slot = -1;
  }
  committed_ = true;
}

OutputSet::~OutputSet() {
  for (Pending& p : pending_) {
    if (p.fd >= 0) ::close(p.fd);  // an unnamed temporary not committed vanishes with it
    if (!p.tmp.empty() && (p.slot >= 0 || !committed_)) ::unlink(p.tmp.c_str());
    Release(p.slot);
  }
}

}  // namespace surfcap
