#include "pipeline/job/analysis_job.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/io/file_io.h"
#include "pipeline/io/stl_writer.h"
#include "pipeline/job/config.h"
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

}  // namespace
}  // namespace surfcap
