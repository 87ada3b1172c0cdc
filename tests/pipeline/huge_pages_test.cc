#include "pipeline/huge_pages.h"

#include <gtest/gtest.h>
#include <malloc.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "test_files.h"

namespace surfcap {
namespace {

// After KeepFreedMemoryForReuse an 8 MB block comes from the heap (glibc's default would mmap it
// and unmap it on free), and once freed it stays there for the next one: no new memory is mapped
// for the second block and the heap has not shrunk.
TEST(HugePages, FreedMemoryStaysForReuse) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer replaces glibc's malloc";
#else
  ::unsetenv("SURFCAP_HUGE_PAGES");
  KeepFreedMemoryForReuse();
  const size_t kBytes = size_t{8} << 20;
  const struct mallinfo2 before = mallinfo2();
  char* first = static_cast<char*>(std::malloc(kBytes));
  ASSERT_NE(first, nullptr);
  std::memset(first, 1, kBytes);
  const struct mallinfo2 holding = mallinfo2();
  EXPECT_EQ(holding.hblkhd, before.hblkhd) << "the block was mmapped, not taken from the heap";
  std::free(first);
  const struct mallinfo2 freed = mallinfo2();
  EXPECT_GE(freed.arena, holding.arena) << "the heap shrank";
  EXPECT_GE(freed.fordblks, kBytes) << "the freed block was returned to the kernel";
  char* second = static_cast<char*>(std::malloc(kBytes));
  ASSERT_NE(second, nullptr);
  const struct mallinfo2 again = mallinfo2();
  EXPECT_EQ(again.arena, freed.arena) << "the heap grew for a block it already had free";
  EXPECT_EQ(again.hblkhd, before.hblkhd);
  std::free(second);
#endif
}

bool Worth(std::vector<std::string> args) {
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  return HugePagesWorthRestarting(static_cast<int>(args.size()), argv.data());
}

// The restart (~50 ms) is for runs on files of 8 MB or more, and for the bench; not for a small
// part, a folder, a missing file or --version.
// After KeepFreedMemoryForReuse nothing new comes from the heap's first, partial 2 MB block.
TEST(HugePages, NothingNewFromTheHeapsPartialFirstBlock) {
#if defined(__SANITIZE_ADDRESS__)
  GTEST_SKIP() << "AddressSanitizer replaces glibc's malloc";
#else
  std::uintptr_t heap_start = 0;
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    if (line.find("[heap]") != std::string::npos) heap_start = std::stoull(line.substr(0, line.find('-')), nullptr, 16);
  }
  ASSERT_NE(heap_start, 0u);
  const std::uintptr_t first_boundary = (heap_start + (2 << 20) - 1) & ~std::uintptr_t((2 << 20) - 1);
  ::unsetenv("SURFCAP_HUGE_PAGES");
  KeepFreedMemoryForReuse();
  std::vector<void*> blocks;
  for (int i = 0; i < 8; ++i) {
    blocks.push_back(std::malloc(size_t{256} << 10));  // larger than anything the tests freed so far
    // (the first may start a few bytes before the boundary: the plug ends 32 bytes short of it)
    EXPECT_GE(reinterpret_cast<std::uintptr_t>(blocks.back()) + 64, first_boundary) << i;
  }
  for (void* b : blocks) std::free(b);
#endif
}

TEST(HugePages, RestartForEveryRunThatDoesWork) {
  test::TempDir dir;
  const std::string small = dir.File("small.stl");
  std::ofstream(small) << "solid x\nendsolid x\n";
  EXPECT_TRUE(Worth({"surfcap", "analyze", small, "-o", dir.path()}));
  EXPECT_TRUE(Worth({"surfcap", "curvature", "-q", small}));
  EXPECT_TRUE(Worth({"surfcap", "bench", "--sizes", "10000"}));
  EXPECT_TRUE(Worth({"surfcap", "workpiece", "wp2", "-o", dir.File("w.stl")}));
  EXPECT_FALSE(Worth({"surfcap"}));
  EXPECT_FALSE(Worth({"surfcap", "--version"}));
  EXPECT_FALSE(Worth({"surfcap", "analyze", "--help"}));
  EXPECT_FALSE(Worth({"surfcap", "bench", "-h"}));
}

// The path under which surfcap restarts itself: this test program's own file, not /proc/self/exe.
TEST(HugePages, RunningProgramPathIsTheProgramsFile) {
  const std::string path = RunningProgramPath();
  ASSERT_EQ(path.front(), '/');
  EXPECT_EQ(path.find("/proc/"), std::string::npos) << path;
  EXPECT_EQ(path.substr(path.rfind('/') + 1), "pipeline_tests");
  struct stat st {};
  EXPECT_EQ(::stat(path.c_str(), &st), 0);
}

}  // namespace
}  // namespace surfcap
