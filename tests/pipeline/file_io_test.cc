#include "pipeline/io/file_io.h"

#include <gtest/gtest.h>

#include <stdexcept>
#include <thread>

#include "pipeline/io/errors.h"
#include "test_files.h"

namespace surfcap {
namespace {

// Files opened in one order and written from several threads at once, in another: the contents are
// whole, paths() keeps the opening order, and nothing but the outputs is left in the folder.
TEST(OutputSet, ConcurrentWritesLandWhole) {
  test::TempDir dir;
  const std::string out = dir.File("out");
  std::vector<std::string> expected;
  {
    OutputSet files(out, "");
    std::vector<int> index;
    for (int f = 0; f < 6; ++f) {
      index.push_back(files.Open(out + "/f" + std::to_string(f)));
      expected.push_back(std::string(100000 + 7 * f, static_cast<char>('a' + f)));
    }
    EXPECT_EQ(test::CountTemporaries(out), 6);
    EXPECT_EQ(test::CountEntries(out), 0);  // unnamed: nothing to see, nothing a SIGKILL could leave
    std::vector<std::thread> threads;
    for (int f = 5; f >= 0; --f) {
      threads.emplace_back([&, f] {
        // In pieces of 1000 bytes, each written before the next is made.
        std::string piece;
        size_t done = 0;
        files.Write(index[f], [&]() -> const std::string* {
          if (done >= expected[f].size()) return nullptr;
          piece = expected[f].substr(done, 1000);
          done += piece.size();
          return &piece;
        });
      });
    }
    for (auto& t : threads) t.join();
    for (int f = 0; f < 6; ++f) EXPECT_FALSE(test::Exists(out + "/f" + std::to_string(f)));  // not yet
    files.Commit();
    ASSERT_EQ(files.paths().size(), 6u);
    for (int f = 0; f < 6; ++f) EXPECT_EQ(files.paths()[f], out + "/f" + std::to_string(f));
  }
  EXPECT_EQ(test::CountEntries(out), 6);
  for (int f = 0; f < 6; ++f) EXPECT_EQ(test::ReadFile(out + "/f" + std::to_string(f)), expected[f]);
}

// A producer that throws: its temporary goes at once, the others when the set goes without a Commit.
TEST(OutputSet, FailuresLeaveNothing) {
  test::TempDir dir;
  {
    OutputSet files(dir.path(), "");
    files.Add(dir.File("good"), std::string("content"));
    const int bad = files.Open(dir.File("bad"));
    EXPECT_EQ(test::CountTemporaries(dir.path()), 2);
    EXPECT_THROW(
        files.Write(bad, [&]() -> const std::string* { throw std::runtime_error("encoder failed"); }),
        std::runtime_error);
    EXPECT_EQ(test::CountTemporaries(dir.path()), 1);
    EXPECT_THROW(files.Commit(), std::logic_error);  // "bad" was never written
    EXPECT_FALSE(test::Exists(dir.File("good")));
  }
  EXPECT_EQ(test::CountEntries(dir.path()), 0);
  EXPECT_EQ(test::CountTemporaries(dir.path()), 0);
  {
    OutputSet files(dir.path(), "");
    const int a = files.Open(dir.File("a"));
    files.Open(dir.File("unwritten"));
    files.Write(a, std::string("x"));
    EXPECT_THROW(files.Write(a, std::string("again")), std::logic_error);
  }
  EXPECT_EQ(test::CountEntries(dir.path()), 0);
}

// A second run's outputs replace the first's (the old file is unlinked, then the new one renamed
// into place), and an old file that is not among the outputs is left alone.
TEST(OutputSet, ReplacesThePreviousRunsFiles) {
  test::TempDir dir;
  test::WriteFile(dir.File("a.ply"), "old a, longer than the new one");
  test::WriteFile(dir.File("other"), "not ours");
  {
    OutputSet files(dir.path(), "");
    files.Add(dir.File("a.ply"), std::string("new a"));
    files.Add(dir.File("b.ply"), std::string("new b"));
    EXPECT_EQ(test::ReadFile(dir.File("a.ply")), "old a, longer than the new one");  // until the commit
    files.Commit();
  }
  EXPECT_EQ(test::ReadFile(dir.File("a.ply")), "new a");
  EXPECT_EQ(test::ReadFile(dir.File("b.ply")), "new b");
  EXPECT_EQ(test::ReadFile(dir.File("other")), "not ours");
  EXPECT_EQ(test::CountEntries(dir.path()), 3);
}

TEST(OutputSet, RefusesToOverwriteTheInput) {
  test::TempDir dir;
  test::WriteFile(dir.File("part.stl"), "solid");
  OutputSet files(dir.path(), dir.File("part.stl"));
  try {
    files.Open(dir.File("part.stl"));
    FAIL() << "no error";
  } catch (const SurfcapError& e) {
    EXPECT_EQ(e.code(), kExitIo);
    EXPECT_NE(std::string(e.what()).find("would overwrite the input"), std::string::npos);
  }
  EXPECT_EQ(test::ReadFile(dir.File("part.stl")), "solid");
}

// Where the reader modules are looked for first: this test program's own file, not /proc/self/exe.
TEST(FileIo, RunningProgramPathIsTheProgramsFile) {
  const std::string path = RunningProgramPath();
  ASSERT_EQ(path.front(), '/');
  EXPECT_EQ(path.find("/proc/"), std::string::npos) << path;
  EXPECT_EQ(path.substr(path.rfind('/') + 1), "pipeline_tests");
  EXPECT_TRUE(test::Exists(path));
}

}  // namespace
}  // namespace surfcap
