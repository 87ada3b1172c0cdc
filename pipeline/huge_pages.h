// Fewer page faults: transparent huge pages for surfcap's large arrays, and freed memory reused.
// On Linux with THP in "madvise" mode (Debian's default) glibc's malloc backs its memory with 4 KB
// pages unless the tunable glibc.malloc.hugetlb=1 is set when the process starts (glibc >= 2.35).
// surfcap touches ~1 KB per vertex of fresh memory, and on virtual machines a 4 KB page fault costs
// ~10 us: at 10^6 vertices loading was 3.5x and the fit 1.25x slower without huge pages (README,
// Performance).
#pragma once

#include <string>

namespace surfcap {

/// If THP is in "madvise" mode, the tunable is not set yet and the run does work
/// (HugePagesWorthRestarting), re-executes the running program (RunningProgramPath, same
/// arguments) with glibc.malloc.hugetlb=1 added to GLIBC_TUNABLES. Returns (and changes nothing)
/// when the environment variable SURFCAP_HUGE_PAGES is "0", when THP is "always" or "never", when
/// the tunable is already set, for --help and --version, or when the re-exec fails.
void RestartWithHugePagesIfUseful(int argc, char** argv);

/// Whether a run with these arguments gains from huge pages more than restarting costs: every run
/// that does work. Measured here (whole process, 2 threads, `surfcap analyze` with its defaults):
/// the restart costs ~6 ms (surfcap starts in ~6 ms since assimp and PCL are reader modules,
/// reader_modules.h), and huge pages save ~90 ms on a 16 KB STL (~100 vertices: the glyphs and
/// images are the same size for every part), ~110 ms at 10^3 vertices and ~225 ms at 10^4. False
/// only for -h, --help and --version, and for no arguments at all.
bool HugePagesWorthRestarting(int argc, char** argv);

/// Makes glibc's malloc keep the memory a run frees and hand it out again, instead of returning it
/// to the kernel and faulting fresh pages in for the next array: allocations below 32 MB (glibc's
/// largest threshold) come from the heap, the heap never shrinks during the run, and it grows in
/// 64 MB steps, which transparent huge pages then cover whole. On this project's VMs a 4 KB page
/// fault costs ~11 us and a 2 MB one ~125 us; the run at 10^4 vertices touched ~2000 fresh 4 KB
/// pages after its load (README, Performance). It also starts what malloc hands out next on a 2 MB
/// boundary (the heap's first, partial 2 MB block can only have 4 KB pages; a never-touched plug
/// fills the rest of it). Process-wide: call once at the start of a run.
/// Does nothing when SURFCAP_HUGE_PAGES is "0".
void KeepFreedMemoryForReuse();

/// The running program's own file (the target of /proc/self/exe), to start it again under its
/// own name: a program started as /proc/self/exe is called "exe" by ps and top. "/proc/self/exe"
/// itself if the link cannot be read.
std::string RunningProgramPath();

}  // namespace surfcap
