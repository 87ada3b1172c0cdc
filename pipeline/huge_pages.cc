#include "pipeline/huge_pages.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace surfcap {

void RestartWithHugePagesIfUseful(char** argv) {
  const char* wanted = std::getenv("SURFCAP_HUGE_PAGES");
  if (wanted && std::strcmp(wanted, "0") == 0) return;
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
  std::fflush(nullptr);
  ::execv("/proc/self/exe", argv);
  // Still here: the re-exec failed; run as we are (the tunable in the environment is harmless).
}

}  // namespace surfcap
