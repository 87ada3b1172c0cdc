// Transparent huge pages for surfcap's large arrays. On Linux with THP in "madvise" mode (Debian's
// default) glibc's malloc backs its memory with 4 KB pages unless the tunable glibc.malloc.hugetlb=1
// is set when the process starts (glibc >= 2.35). surfcap touches ~1 KB per vertex of fresh memory,
// and on virtual machines a 4 KB page fault costs ~10 us: at 10^6 vertices loading was 3.5x and the
// fit 1.25x slower without huge pages (README, Performance).
#pragma once

namespace surfcap {

/// If THP is in "madvise" mode and the tunable is not set yet, re-executes the running program
/// (/proc/self/exe, same arguments) with glibc.malloc.hugetlb=1 added to GLIBC_TUNABLES. Returns
/// (and changes nothing) when the environment variable SURFCAP_HUGE_PAGES is "0", when THP is
/// "always" or "never", when the tunable is already set, or when the re-exec fails.
void RestartWithHugePagesIfUseful(char** argv);

}  // namespace surfcap
