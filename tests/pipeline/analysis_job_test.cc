#include "pipeline/job/analysis_job.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "pipeline/io/errors.h"
#include "pipeline/io/file_io.h"
#include "pipeline/io/stl_writer.h"
#include "pipeline/job/config.h"
#include "pipeline/job/memory_budget.h"
#include "test_files.h"

namespace surfcap {
namespace {

// The most_reached branch counted on a random sample picks the branch the full count picks, and every
// per-point result is the same (the sample only decides the branch).
TEST(AnalysisJob, BranchSampleChoosesTheBranchOfTheFullCount) {
  for (const char* part : {"wp1", "wp2"}) {
    std::string csv[2];
    std::array<int, kPointStatusCount> counts[2];
    for (int sampled = 0; sampled < 2; ++sampled) {
      test::TempDir dir;
      JobOptions job = DefaultAnalyzeJob();
      job.input = std::string(SURFCAP_SOURCE_DIR) + "/meshes/" + part + ".stl";
      job.output_dir = dir.path();
      job.write_png = false;
      job.quiet = true;
      job.robot.branch_sample_points = sampled ? 500 : 0;  // 500 of 15,876 points, or all
      const JobResult r = RunJob(job);
      counts[sampled] = r.point_counts;
      csv[sampled] = ReadWholeFile(dir.path() + "/" + part + "_points.csv");
    }
    EXPECT_EQ(counts[0], counts[1]) << part;
    EXPECT_TRUE(csv[0] == csv[1]) << part;  // same branch, so the same table byte for byte
  }
}

// A part seen from the side (approach along x: most of WP1's top faces away) is warned about, with
// the fix; the same part from above is not.
TEST(AnalysisJob, WarnsWhenMostOfThePartFacesAway) {
  for (const bool sideways : {false, true}) {
    test::TempDir dir;
    JobOptions job;  // surfcap curvature: no robot
    job.input = std::string(SURFCAP_SOURCE_DIR) + "/meshes/wp1.stl";
    job.output_dir = dir.path();
    job.write_png = false;
    job.write_table = false;
    job.quiet = true;
    if (sideways) job.surface.approach = Eigen::Vector3d(1, 0, 0);
    const JobResult r = RunJob(job);
    bool warned = false;
    for (const std::string& w : r.warnings)
      warned |= w.find("face away from the approach direction") != std::string::npos &&
                w.find("--approach") != std::string::npos;
    EXPECT_EQ(warned, sideways);
  }
}

// A flat plate (tilted, so that float32 rounding leaves noise in the fit): its curvature map is
// not a pattern of noise. The colour range and the glyph scale are floored at a radius of 100 part
// diagonals, so H = +-1e-13 1/m shows white and the ellipses stay invisible.
TEST(AnalysisJob, FlatPlateIsNotColouredNoise) {
  test::TempDir dir;
  SurfaceSamples plate;
  const int n = 41;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = 0.1 + 0.0025 * i, y = -0.05 + 0.0025 * j;
      plate.positions_m.emplace_back(x, y, 0.02 + 0.3 * x + 0.2 * y);
    }
  }
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i;
      plate.faces.push_back({a, a + 1, a + n + 1});
      plate.faces.push_back({a, a + n + 1, a + n});
    }
  }
  test::WriteFile(dir.File("plate.stl"), EncodeBinaryStl(plate, 1e-3, "flat plate"));
  JobOptions job;
  job.input = dir.File("plate.stl");
  job.output_dir = dir.File("out");
  job.write_png = false;
  job.quiet = true;
  const JobResult r = RunJob(job);
  EXPECT_GT(r.surface_counts[static_cast<int>(SurfaceStatus::kOk)], n * n / 2);
  const std::string ply = ReadWholeFile(dir.File("out/plate_curvature.ply"));
  const size_t at = ply.find("range [-");
  ASSERT_NE(at, std::string::npos);
  const double half_range = -std::stod(ply.substr(at + 7));
  const double diagonal = std::sqrt(0.1 * 0.1 + 0.1 * 0.1 + 0.05 * 0.05);
  EXPECT_NEAR(half_range, 1 / (100 * diagonal), 1e-9) << "noise would set a range of ~1e-13";
}

// A PLY is judged from its header before its body is read. A sparse file (no disk used) whose header
// declares 10^9 points and whose body is whole is refused for the memory the points would need, and one
// a byte short as truncated: both with the file's name and without this process reading the file's 12 GB
// (the peak grows by less than 1 GB; it read the file whole first and refused after, before).
TEST(AnalysisJob, APlyIsRefusedFromItsHeaderBeforeItsBodyIsRead) {
  test::TempDir dir;
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000000000\nproperty float x\n"
      "property float y\nproperty float z\nend_header\n";
  const off_t whole = static_cast<off_t>(header.size()) + 12LL * 1000000000LL;
  struct Case {
    const char* name;
    off_t size;
    const char* message;
  };
  for (const Case& c :
       {Case{"big.ply", whole, "points need about"}, Case{"short.ply", whole - 1, "truncated binary PLY"}}) {
    const std::string path = dir.path() + "/" + c.name;
    const int fd = ::open(path.c_str(), O_CREAT | O_WRONLY | O_TRUNC, 0644);
    ASSERT_GE(fd, 0);
    ASSERT_EQ(::write(fd, header.data(), header.size()), static_cast<ssize_t>(header.size()));
    ASSERT_EQ(::ftruncate(fd, c.size), 0) << "this file system cannot hold a 12 GB sparse file";
    ::close(fd);
    JobOptions job;  // surfcap curvature
    job.input = path;
    job.output_dir = dir.path() + "/out";
    job.quiet = true;
    const double peak_before = PeakResidentBytes();
    try {
      RunJob(job);
      ADD_FAILURE() << c.name << " was not refused";
    } catch (const SurfcapError& e) {
      EXPECT_EQ(e.code(), kExitBadInput) << c.name;
      EXPECT_NE(std::string(e.what()).find(c.name), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
    EXPECT_LT(PeakResidentBytes(), peak_before + 1e9) << c.name << " was read";
    EXPECT_FALSE(std::filesystem::exists(job.output_dir)) << c.name;
  }
}

}  // namespace
}  // namespace surfcap
