// `mpirun -np 2 surfcap place`: the search's tasks split over two processes give byte-identical files
// to one process's (pipeline/parallel/mpi_tasks.h); a bad bound or another command under mpirun is
// refused with one message. Needs a build with MPI and mpirun; skipped otherwise.
#include <gtest/gtest.h>

#include <regex>
#include <sstream>

#include "test_files.h"

namespace surfcap {
namespace {

const std::string kSurfcap = SURFCAP_BINARY;
const std::string kMpirun = SURFCAP_MPIRUN;

std::vector<std::string> FilesIn(const std::string& dir) {
  const test::CommandResult ls = test::Run("ls -A '" + dir + "'");
  std::vector<std::string> names;
  std::istringstream in(ls.out);
  for (std::string name; std::getline(in, name);) names.push_back(name);
  return names;
}

// The summary without its timings (the stages' seconds and the rates differ from run to run).
std::string WithoutTimings(const std::string& summary) {
  return std::regex_replace(summary,
                            std::regex("\"(seconds|[a-z_]*_per_s(econd)?)\": *(\\{[^}]*\\}|[-0-9.e+]+)"),
                            "\"$1\": -");
}

TEST(Mpi, TwoRanksWriteTheSameFilesAsOneProcess) {
#ifndef SURFCAP_HAVE_MPI
  GTEST_SKIP() << "built without MPI";
#endif
  if (kMpirun.empty()) GTEST_SKIP() << "no mpirun";
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp1 --spacing 10 -o " + dir.File("wp1.stl")).exit_code, 0);
  // The same command line in two folders (the summary and the report name the command and the files).
  const std::string args = " place " + dir.File("wp1.stl") +
                           " --samples 40 --local-evaluations 20 --picture-cells 5 --no-table -o out";
  // Under ASan: Open MPI's allocations kept past MPI_Finalize come through frames the fast unwinder
  // cannot walk; the full unwinder attributes them to its libraries (tests/lsan-suppressions.txt).
  const std::string mpirun = "ASAN_OPTIONS=\"$ASAN_OPTIONS:fast_unwind_on_malloc=0\" " + kMpirun +
                             " --allow-run-as-root --oversubscribe -np 2 ";
  ASSERT_EQ(test::Run("mkdir " + dir.File("one") + " " + dir.File("two")).exit_code, 0);
  const auto one = test::Run("cd " + dir.File("one") + " && " + kSurfcap + args);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const auto two = test::Run("cd " + dir.File("two") + " && " + mpirun + kSurfcap + args);
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_NE(two.err.find("2 MPI processes"), std::string::npos) << two.err;
  EXPECT_EQ(two.out.find("best placement"), two.out.rfind("best placement")) << "rank 1 printed too";
  const std::vector<std::string> files = FilesIn(dir.File("one/out"));
  EXPECT_GE(files.size(), 12u);
  EXPECT_EQ(FilesIn(dir.File("two/out")), files);
  for (const std::string& name : files) {
    std::string a = test::ReadFile(dir.File("one/out/" + name)), b = test::ReadFile(dir.File("two/out/" + name));
    if (name.find("_summary.json") != std::string::npos) {
      a = WithoutTimings(a);
      b = WithoutTimings(b);
    }
    EXPECT_TRUE(a == b) << name << " differs";
  }
  // A bad bound: every rank stops with exit 2, one message.
  const auto bad =
      test::Run("cd " + dir.File("two") + " && " + mpirun + kSurfcap + " place ../wp1.stl --x 5,1 -o bad");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_EQ(bad.err.find("bounds are empty"), bad.err.rfind("bounds are empty")) << bad.err;
  EXPECT_NE(bad.err.find("bounds are empty"), std::string::npos) << bad.err;
  EXPECT_FALSE(test::Exists(dir.File("two/bad")));
  // Another command under mpirun would run N times into the same files: refused, once.
  const auto analyze =
      test::Run("cd " + dir.File("two") + " && " + mpirun + kSurfcap + " analyze ../wp1.stl -o analysed");
  EXPECT_NE(analyze.exit_code, 0);
  EXPECT_NE(analyze.err.find("analyze does not use MPI"), std::string::npos) << analyze.err;
  EXPECT_EQ(analyze.err.find("does not use MPI"), analyze.err.rfind("does not use MPI")) << analyze.err;
  EXPECT_FALSE(test::Exists(dir.File("two/analysed")));
}

}  // namespace
}  // namespace surfcap
