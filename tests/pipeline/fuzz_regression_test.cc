// Every input the fuzzers found that crashed (SIGSEGV, abort) or hung assimp or PCL, kept in
// tests/corpus/fuzz/: surfcap refuses each with a one-line message and exit code 3, and survives; and
// assimp, still used for OBJ and OFF, run on the PLY ones in isolation, ends each in a clean error.
#include <dirent.h>
#include <gtest/gtest.h>

#include "pipeline/io/errors.h"
#include "pipeline/io/file_io.h"
#include "pipeline/io/input_validation.h"
#include "pipeline/io/isolated_parse.h"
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
      if (name.rfind("pcl-segv", 0) == 0) {
        EXPECT_NE(what.find("crashed on it (signal 11"), std::string::npos) << what;
      }
      // The assimp-* files are PLY, which surfcap's own reader now reads: it refuses them itself.
      EXPECT_TRUE(name.rfind("assimp", 0) != 0 || what.find("PLY") != std::string::npos) << what;
    }
  }
  ::closedir(dir);
  EXPECT_GE(files, 7);
}

// What each assimp-* file does to assimp itself, run as surfcap runs it for OBJ and OFF (in a child
// process, ParseIsolated): a crash, an abort or a hang, each a clean one-line error.
TEST(FuzzRegression, AssimpsCrashesAreCaughtByTheIsolation) {
  DIR* dir = ::opendir(kCorpus.c_str());
  ASSERT_NE(dir, nullptr);
  int files = 0;
  while (const dirent* entry = ::readdir(dir)) {
    const std::string name = entry->d_name;
    if (name.rfind("assimp", 0) != 0) continue;
    ++files;
    const std::string path = kCorpus + "/" + name;
    const std::string data = ReadWholeFile(path);
    try {
      const InputInfo info = ValidateInput(path, data);
      ParseIsolated(path, data.size(), "assimp", [&] { return LoadMeshWithAssimp(path, data, info, 1e-3); });
      ADD_FAILURE() << name << " was accepted";
    } catch (const SurfcapError& e) {
      EXPECT_EQ(e.code(), kExitBadInput) << name;
      const std::string what = e.what();
      EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      // assimp reads out of bounds on these: whether that faults depends on the memory layout of the
      // parser's process, so either outcome is the clean refusal.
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
  EXPECT_GE(files, 4);
}

}  // namespace
}  // namespace surfcap
