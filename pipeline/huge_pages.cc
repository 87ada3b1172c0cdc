#include "pipeline/huge_pages.h"

#include <malloc.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace surfcap {
namespace {

bool TuningOff() {
  const char* wanted = std::getenv("SURFCAP_HUGE_PAGES");
  return wanted && std::strcmp(wanted, "0") == 0;
}

// Fills the rest of the heap's first 2 MB block with a plug that is never touched, so that what
// malloc hands out next starts on a 2 MB boundary. The heap starts at a random 4 KB boundary: its
// first block is partial and can only be backed by 4 KB pages, and at 10^4 vertices 1-2.5 MB of
// the run's arrays were carved from it (~5 ms of faults; README, Performance). Costs at most 2 MB
// of address space, no memory. Needs the mmap threshold above 2 MB (set just before).
void StartHeapOnHugePageBoundary() {
  static bool done = false;  // once: a second plug would waste up to 2 MB of a block in use
  if (done) return;
  done = true;
  constexpr std::uintptr_t kBlock = std::uintptr_t{2} << 20;
  // A block this size comes from the top of the heap (below the mmap threshold, larger than any
  // chunk freed so far): where it starts is where the heap's untouched space starts.
  void* probe = std::malloc(kBlock);
  const std::uintptr_t at = reinterpret_cast<std::uintptr_t>(probe);
  if (!probe || at >= reinterpret_cast<std::uintptr_t>(::sbrk(0))) {  // mmapped, not from the heap
    std::free(probe);
    return;
  }
  const std::uintptr_t boundary = (at + kBlock - 1) & ~(kBlock - 1);
  if (boundary - at <= 64) {
    std::free(probe);
    return;
  }
  // Shrunk in place (glibc splits the chunk and returns its tail to the free top), the probe becomes
  // the plug: kept for the whole run (reachable, so no leak checker reports it), never touched, and
  // 32 bytes short of the boundary, so that the next chunk's header lands just before it.
  static void* plug = nullptr;
  plug = std::realloc(probe, boundary - at - 32);
  if (!plug) std::free(probe);
}

}  // namespace

bool HugePagesWorthRestarting(int argc, char** argv) {
  if (argc < 2) return false;
  for (int i = 1; i < argc; ++i) {
    for (const char* quick : {"-h", "--help", "--version"}) {
      if (std::strcmp(argv[i], quick) == 0) return false;
    }
  }
  return true;
}

void RestartWithHugePagesIfUseful(int argc, char** argv) {
  if (TuningOff() || !HugePagesWorthRestarting(argc, argv)) return;
  const char* tunables = std::getenv("GLIBC_TUNABLES");
  if (tunables && std::strstr(tunables, "glibc.malloc.hugetlb")) return;  // set: by us or by the user
  char mode[128] = {0};
  if (std::FILE* f = std::fopen("/sys/kernel/mm/transparent_hugepage/enabled", "r")) {
    if (!std::fgets(mode, sizeof mode, f)) mode[0] = 0;
    std::fclose(f);
  }
  if (!std::strstr(mode, "[madvise]")) return;  // "always": nothing to gain; "never" or unknown: no THP
  const std::string value =
      tunables && *tunables ? std::string(tunables) + ":glibc.malloc.hugetlb=1" : "glibc.malloc.hugetlb=1";
  if (::setenv("GLIBC_TUNABLES", value.c_str(), 1) != 0) return;
  const std::string program = RunningProgramPath();
  std::fflush(nullptr);
  ::execv(program.c_str(), argv);
  // Still here: the re-exec failed; run as we are (the tunable in the environment is harmless).
}

std::string RunningProgramPath() {
  char path[4096];
  const ssize_t n = ::readlink("/proc/self/exe", path, sizeof path);
  if (n <= 0 || n >= static_cast<ssize_t>(sizeof path)) return "/proc/self/exe";
  return std::string(path, static_cast<size_t>(n));
}

void KeepFreedMemoryForReuse() {
  if (TuningOff()) return;
  // mallopt returns 0 for a value glibc refuses; each setting is independent, and without one the
  // run is only slower, so a refusal is not an error.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);  // the largest glibc accepts (HEAP_MAX_SIZE / 2)
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  mallopt(M_TOP_PAD, 64 << 20);
  StartHeapOnHugePageBoundary();
}

}  // namespace surfcap
