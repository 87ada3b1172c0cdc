// `mpirun -np N surfcap place|analyze|curvature`: the work split over N processes gives byte-identical
// files to one process's (pipeline/parallel/mpi_tasks.h: place's search tasks, and the per-point loops
// of Phase A and B through geometry/surface/item_share.h); a bad bound or a command that does not use
// MPI is refused with one message. Needs a build with MPI and mpirun; skipped otherwise.
#include <gtest/gtest.h>

#include <regex>

#include "test_files.h"

namespace surfcap {
namespace {

const std::string kSurfcap = SURFCAP_BINARY;
const std::string kMpirun = SURFCAP_MPIRUN;

// The summary without its timings (the stages' seconds and the rates differ from run to run).
std::string WithoutTimings(const std::string& summary) {
  return std::regex_replace(
      summary, std::regex("\"(seconds|[a-z_]*_per_s(econd)?)\": *(\\{[^}]*\\}|[-0-9.e+]+)"), "\"$1\": -");
}

// Skips a test where surfcap was built without MPI or no mpirun was found.
#ifdef SURFCAP_HAVE_MPI
#define SKIP_WITHOUT_MPIRUN() \
  if (kMpirun.empty()) GTEST_SKIP() << "no mpirun"
#else
#define SKIP_WITHOUT_MPIRUN() GTEST_SKIP() << "built without MPI"
#endif

// Under ASan: Open MPI's allocations kept past MPI_Finalize come through frames the fast unwinder
// cannot walk; the full unwinder attributes them to its libraries (tests/lsan-suppressions.txt).
std::string Mpirun(int processes) {
  return "ASAN_OPTIONS=\"$ASAN_OPTIONS:fast_unwind_on_malloc=0\" " + kMpirun +
         " --allow-run-as-root --oversubscribe -np " + std::to_string(processes) + " ";
}

// Every file of folder `one` is in `two`, the same byte for byte (the summaries without their timings),
// and `two` holds no other.
void ExpectSameFiles(const std::string& one, const std::string& two, size_t at_least) {
  const std::vector<std::string> files = test::FilesIn(one);
  EXPECT_GE(files.size(), at_least);
  EXPECT_EQ(test::FilesIn(two), files);
  for (const std::string& name : files) {
    std::string a = test::ReadFile(one + "/" + name), b = test::ReadFile(two + "/" + name);
    if (name.find("_summary.json") != std::string::npos) {
      a = WithoutTimings(a);
      b = WithoutTimings(b);
    }
    EXPECT_TRUE(a == b) << two << "/" << name << " differs";
  }
}

TEST(Mpi, TwoRanksWriteTheSameFilesAsOneProcess) {
  SKIP_WITHOUT_MPIRUN();
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp1 --spacing 10 -o " + dir.File("wp1.stl")).exit_code, 0);
  // The same command line in two folders (the summary and the report name the command and the files).
  const std::string args = " place " + dir.File("wp1.stl") +
                           " --samples 40 --local-evaluations 20 --picture-cells 5 --no-table -o out";
  const std::string mpirun = Mpirun(2);
  ASSERT_EQ(test::Run("mkdir " + dir.File("one") + " " + dir.File("two")).exit_code, 0);
  const auto one = test::Run("cd " + dir.File("one") + " && " + kSurfcap + args);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const auto two = test::Run("cd " + dir.File("two") + " && " + mpirun + kSurfcap + args);
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_NE(two.err.find("2 MPI processes"), std::string::npos) << two.err;
  EXPECT_EQ(two.out.find("best placement"), two.out.rfind("best placement")) << "rank 1 printed too";
  ExpectSameFiles(dir.File("one/out"), dir.File("two/out"), 12);
  // A bad bound: every rank stops with exit 2, one message.
  const auto bad =
      test::Run("cd " + dir.File("two") + " && " + mpirun + kSurfcap + " place ../wp1.stl --x 5,1 -o bad");
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_EQ(bad.err.find("bounds are empty"), bad.err.rfind("bounds are empty")) << bad.err;
  EXPECT_NE(bad.err.find("bounds are empty"), std::string::npos) << bad.err;
  EXPECT_FALSE(test::Exists(dir.File("two/bad")));
  // A command that does not split its work would run N times into the same files: refused, once.
  const auto workpiece =
      test::Run("cd " + dir.File("two") + " && " + mpirun + kSurfcap + " workpiece wp2 -o wp2.stl");
  EXPECT_EQ(workpiece.exit_code, 2);
  EXPECT_NE(workpiece.err.find("workpiece does not use MPI"), std::string::npos) << workpiece.err;
  EXPECT_EQ(workpiece.err.find("does not use MPI"), workpiece.err.rfind("does not use MPI")) << workpiece.err;
  EXPECT_FALSE(test::Exists(dir.File("two/wp2.stl")));
}

// analyze on a cloud (scale selection's pilots and shared jets, the branch count, the kinematics and the
// best tool roll's feeds are each split), on 1, 2 and 3 processes (3: blocks of unequal sizes): every
// file the same as one process's. Run in folders of the same name, as the files name the command.
TEST(Mpi, AnalyzeOnOneTwoAndThreeRanksWritesTheSameFiles) {
  SKIP_WITHOUT_MPIRUN();
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp2 --cloud --spacing 5 -o " + dir.File("wp2.ply")).exit_code,
            0);
  const std::string args = " analyze ../../wp2.ply --roll best -o out";
  ASSERT_EQ(test::Run("mkdir -p " + dir.File("one/run") + " " + dir.File("1/run") + " " + dir.File("2/run") +
                      " " + dir.File("3/run"))
                .exit_code,
            0);
  const auto one = test::Run("cd " + dir.File("one/run") + " && " + kSurfcap + args);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  for (int n = 1; n <= 3; ++n) {
    const std::string run = dir.File(std::to_string(n) + "/run");
    const auto ranks = test::Run("cd " + run + " && " + Mpirun(n) + kSurfcap + args);
    ASSERT_EQ(ranks.exit_code, 0) << ranks.err;
    EXPECT_EQ(ranks.out.find("points:"), ranks.out.rfind("points:")) << "a rank but 0 printed: " << ranks.out;
    if (n > 1) {
      EXPECT_NE(ranks.err.find(std::to_string(n) + " MPI processes"), std::string::npos) << ranks.err;
    }
    ExpectSameFiles(dir.File("one/run/out"), run + "/out", 14);
  }
}

// curvature on a mesh (its sheets and creases; WP1's block) on 2 processes, and a bad input: one
// message, the documented exit code, nothing written.
TEST(Mpi, CurvatureOnTwoRanksWritesTheSameFilesAndRefusesBadInputOnce) {
  SKIP_WITHOUT_MPIRUN();
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp1 --spacing 5 -o " + dir.File("wp1.stl")).exit_code, 0);
  ASSERT_EQ(test::Run("mkdir " + dir.File("one") + " " + dir.File("two")).exit_code, 0);
  const std::string args = " curvature ../wp1.stl -o out";
  const auto one = test::Run("cd " + dir.File("one") + " && " + kSurfcap + args);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const auto two = test::Run("cd " + dir.File("two") + " && " + Mpirun(2) + kSurfcap + args);
  ASSERT_EQ(two.exit_code, 0) << two.err;
  ExpectSameFiles(dir.File("one/out"), dir.File("two/out"), 6);
  test::WriteFile(dir.File("bad.stl"), "solid x\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0");
  const auto bad =
      test::Run("cd " + dir.File("two") + " && " + Mpirun(2) + kSurfcap + " curvature ../bad.stl -o bad");
  EXPECT_EQ(bad.exit_code, 3) << bad.err;
  EXPECT_NE(bad.err.find("bad.stl"), std::string::npos) << bad.err;
  EXPECT_EQ(bad.err.find("surfcap:"), bad.err.rfind("surfcap:")) << bad.err;
  EXPECT_FALSE(test::Exists(dir.File("two/bad")));
}

// A cloud in tiles (--tile-points): the processes share the tiles, each analysing its run of them
// whole, on 1, 2 and 3 processes (3: more ranks than the tiles split evenly into); every file the same
// as one process's, the tiles record included.
TEST(Mpi, CloudInTilesOnOneTwoAndThreeRanksWritesTheSameFiles) {
  SKIP_WITHOUT_MPIRUN();
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp2 --cloud --spacing 4 -o " + dir.File("wp2.ply")).exit_code,
            0);  // 3,969 points, in 5 or more tiles
  const std::string args = " curvature ../wp2.ply --tile-points 800 --no-png --no-report -o out";
  ASSERT_EQ(test::Run("mkdir " + dir.File("one") + " " + dir.File("many")).exit_code, 0);
  const auto one = test::Run("cd " + dir.File("one") + " && " + kSurfcap + args);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  EXPECT_NE(test::ReadFile(dir.File("one/out/wp2_summary.json")).find("\"tiles_redone\""), std::string::npos);
  for (int processes : {1, 2, 3}) {
    SCOPED_TRACE(std::to_string(processes) + " processes");
    ASSERT_EQ(test::Run("rm -rf " + dir.File("many/out")).exit_code, 0);
    const auto many = test::Run("cd " + dir.File("many") + " && " + Mpirun(processes) + kSurfcap + args);
    ASSERT_EQ(many.exit_code, 0) << many.err;
    ExpectSameFiles(dir.File("one/out"), dir.File("many/out"), 5);
  }
}

// Ctrl-C on mpirun while every output is a temporary (rank 0 paused before its commit): mpirun passes it
// on as SIGTERM and kills the ranks 40 ms later, before a cleanup of named temporaries could finish (10 of
// 12 were left on a 10^6-point analyze); the temporaries are unnamed (O_TMPFILE) and vanish with the
// process (while paused the folder shows none). mpirun exits non-zero and the output folder is empty.
TEST(Mpi, CtrlCOnMpirunLeavesNothingBehind) {
  SKIP_WITHOUT_MPIRUN();
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp1 --spacing 5 -o " + dir.File("wp1.stl")).exit_code, 0);
  const std::string out = dir.File("out"), ready = dir.File("ready");
  const auto r =
      test::Run("(SURFCAP_PAUSE_BEFORE_COMMIT=" + ready + " " + Mpirun(2) + kSurfcap + " curvature " +
                dir.File("wp1.stl") + " -q -o " + out + " & pid=$!; for i in $(seq 1200); do [ -e " + ready +
                " ] && break; sleep 0.05; done; [ -e " + ready + " ] && echo paused visible=$(ls -A " + out +
                " | wc -l); kill -INT $pid; wait $pid; echo rc=$?)");
  // While paused, no temporary has a name: none that a SIGKILL could leave.
  EXPECT_NE(r.out.find("paused visible=0"), std::string::npos) << r.out << r.err;
  EXPECT_EQ(r.out.find("rc=0"), std::string::npos) << r.out << r.err;
  EXPECT_EQ(test::CountEntries(out), 0) << test::Run("ls -la " + out).out;
}

}  // namespace
}  // namespace surfcap
