#include "pipeline/job/analysis_job.h"

#include <gtest/gtest.h>

#include "pipeline/io/file_io.h"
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

}  // namespace
}  // namespace surfcap
