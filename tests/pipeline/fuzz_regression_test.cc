// Every input the fuzzers found that crashed (SIGSEGV, abort) or hung assimp or PCL, kept in
// tests/corpus/fuzz/: surfcap refuses each with a one-line message and exit code 3, and survives.
#include <dirent.h>
#include <gtest/gtest.h>

#include "pipeline/io/errors.h"
#include "pipeline/io/load_surface.h"
#include "test_files.h"

namespace surfcap {
namespace {

const std::string kCorpus = std::string(SURFCAP_SOURCE_DIR) + "/tests/corpus/fuzz";

TEST(FuzzRegression, EveryFoundCrashIsACleanError) {
  DIR* dir = ::opendir(kCorpus.c_str());
  ASSERT_NE(dir, nullptr);
  int files = 0;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    if (name[0] == '.') continue;
    ++files;
    const std::string path = kCorpus + "/" + name;
    try {
      LoadSurface(path, LengthUnit::kMillimetre);
      ADD_FAILURE() << name << " was accepted";
    } catch (const SurfcapError& e) {
      EXPECT_EQ(e.code(), kExitBadInput) << name;
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      // What each file did to the library it was meant for (its name says).
      if (name.rfind("pcl-segv", 0) == 0) {
        EXPECT_NE(what.find("crashed on it (signal 11"), std::string::npos) << what;
      }
      // assimp reads out of bounds on these: whether that faults depends on the memory layout of the
      // parser's process (assimp-segv-1 crashed it in this test's process, and gives faces that point
      // past the vertices in surfcap's), so either outcome is the clean refusal.
      if (name.rfind("assimp-segv", 0) == 0) {
        EXPECT_TRUE(what.find("crashed on it (signal 11") != std::string::npos ||
                    what.find("a face refers to a vertex that does not exist") != std::string::npos)
            << what;
      }
      if (name.rfind("assimp-abort", 0) == 0) {
        EXPECT_NE(what.find("crashed on it (signal 6"), std::string::npos) << what;
      }
      if (name.rfind("assimp-hang", 0) == 0) {
        EXPECT_NE(what.find("did not finish within"), std::string::npos) << what;
      }
    }
  }
  ::closedir(dir);
  EXPECT_GE(files, 7);
}

}  // namespace
}  // namespace surfcap
