// `surfcap analyze|curvature CLOUD --tile-points N` (geometry/analysis/tiled_analysis.h) writes the
// same files as the untiled run, byte for byte: the PLYs, the table and the pictures; the summary and the
// report too, but for the command line (which names the flag), the timings, the summary's "tiles"
// record and --memory's warning. A mesh is analysed whole, with a warning; a negative tile size is refused.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <regex>

#include "geometry/surface/workpiece.h"
#include "test_files.h"

namespace surfcap {
namespace {

const std::string kSurfcap = SURFCAP_BINARY;

// A summary or report without what a tiled run adds or changes: the flag on the command line, the
// "tiles" record (JSON, or HTML-escaped JSON in the report) and the timings.
std::string Comparable(std::string text, const std::string& flag) {
  for (size_t at; (at = text.find(flag)) != std::string::npos;) text.erase(at, flag.size());
  text = std::regex_replace(text, std::regex("(\"|&quot;)tiles(\"|&quot;): \\{[^}]*\\},?\\s*"), "");
  // --memory's warning that the cap cannot be met: in the summary's list and the report's.
  text = std::regex_replace(text, std::regex("(\"|&quot;)warnings(\"|&quot;): \\[[^\\]]*\\]"), "warnings");
  text = std::regex_replace(text, std::regex("<ul class=warn>\\s*<li>--memory [^<]*</li>\\s*</ul>"),
                            "<p>No warnings.</p>");
  return std::regex_replace(
      text, std::regex("\"(seconds|[a-z_]*_per_s(econd)?)\": *(\\{[^}]*\\}|[-0-9.e+]+)"), "\"$1\": -");
}

// Runs `args` in folders one/ and two/ of `dir`, the second with `flag`; every file the same.
void ExpectSameFiles(const test::TempDir& dir, const std::string& args, const std::string& flag,
                     size_t at_least) {
  ASSERT_EQ(test::Run("mkdir -p " + dir.File("one") + " " + dir.File("two")).exit_code, 0);
  const auto one = test::Run("cd " + dir.File("one") + " && " + kSurfcap + args);
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const auto two = test::Run("cd " + dir.File("two") + " && " + kSurfcap + args + flag);
  ASSERT_EQ(two.exit_code, 0) << two.err;
  const std::vector<std::string> files = test::FilesIn(dir.File("one/out"));
  EXPECT_GE(files.size(), at_least);
  EXPECT_EQ(test::FilesIn(dir.File("two/out")), files);
  for (const std::string& name : files) {
    std::string a = test::ReadFile(dir.File("one/out/" + name)),
                b = test::ReadFile(dir.File("two/out/" + name));
    if (name.find("_summary.json") != std::string::npos || name.find("_report.html") != std::string::npos) {
      EXPECT_NE(b.find("tiles_redone"), std::string::npos) << name << " does not say how it was tiled";
      a = Comparable(a, flag);
      b = Comparable(b, flag);
    }
    EXPECT_TRUE(a == b) << name << " differs";
  }
}

// WP2's top at 2 mm (15,876 points with exact normals) in tiles of 1,500 points: Phase A and B, the
// table, the pictures and the report.
TEST(TiledJobs, AnalyzeInTilesWritesTheSameFiles) {
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp2 --cloud --spacing 2 -o " + dir.File("wp2.ply")).exit_code,
            0);
  ExpectSameFiles(dir, " analyze ../wp2.ply -q -o out", " --tile-points 1500", 14);
  const std::string summary = test::ReadFile(dir.File("two/out/wp2_summary.json"));
  EXPECT_NE(summary.find("\"core_points\": 15876"), std::string::npos) << summary;
}

// WP2's top at 2 mm without normals and with 0.02 mm of noise (an XYZ scan), in curvature: scale
// selection's pilots and shared jets on patches of several spacings.
TEST(TiledJobs, CurvatureOfANoisyCloudInTilesWritesTheSameFiles) {
  test::TempDir dir;
  WorkpieceMeshOptions grid;
  grid.spacing_m = 0.002;
  grid.closed = false;
  const SurfaceSamples top = MakeWorkpieceMesh(Workpiece::kWp2, grid);
  std::mt19937 rng(4);
  std::normal_distribution<double> noise_mm(0, 0.02);
  std::string text;
  char row[128];
  for (const Eigen::Vector3d& p : top.positions_m) {
    std::snprintf(row, sizeof row, "%.6f %.6f %.6f\n", 1e3 * p.x(), 1e3 * p.y(), 1e3 * p.z() + noise_mm(rng));
    text += row;
  }
  test::WriteFile(dir.File("noisy.xyz"), text);
  ExpectSameFiles(dir, " curvature ../noisy.xyz -q -o out", " --tile-points 2000", 6);
  const std::string summary = test::ReadFile(dir.File("two/out/noisy_summary.json"));
  std::smatch m;
  ASSERT_TRUE(std::regex_search(summary, m, std::regex("\"tiles\": (\\d+)"))) << summary;
  EXPECT_GE(std::stoi(m[1]), 6);
  ASSERT_TRUE(std::regex_search(summary, m, std::regex("\"points_on_selected_patches\": (\\d+)"))) << summary;
  EXPECT_GT(std::stoi(m[1]), 15876 / 2);  // the noise grew most patches
}

// --memory (pipeline/job/memory_budget.h) on WP2's 1 mm cloud (63,001 points): a cap below what is held
// whole is warned and the run goes on in the smallest tiles, to the same files; a cap that fits runs
// whole, its peak under the estimate; a cap and a tile size together are refused.
TEST(TiledJobs, AMemoryCapChoosesTheTilesAndSaysWhenItCannotBeMet) {
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp2 --cloud --spacing 1 -o " + dir.File("wp2.ply")).exit_code,
            0);
  ExpectSameFiles(dir, " curvature ../wp2.ply -q --no-png -o out", " --memory 0.05", 4);
  const std::string capped = test::ReadFile(dir.File("two/out/wp2_summary.json"));
  EXPECT_NE(capped.find("\"tiles\": 2,"), std::string::npos) << capped;
  EXPECT_NE(capped.find("\"within_memory_cap\": false"), std::string::npos) << capped;
  EXPECT_NE(capped.find("--memory 0.05 GB: this run needs about"), std::string::npos) << capped;

  const auto roomy = test::Run(kSurfcap + " curvature " + dir.File("wp2.ply") +
                               " -q --no-png --no-report --memory 20 -o " + dir.File("roomy"));
  ASSERT_EQ(roomy.exit_code, 0) << roomy.err;
  const std::string whole = test::ReadFile(dir.File("roomy/wp2_summary.json"));
  EXPECT_NE(whole.find("\"tiles\": 0,"), std::string::npos) << whole;
  std::smatch peak, estimate;
  ASSERT_TRUE(std::regex_search(whole, peak, std::regex("\"peak_memory_gb\": ([0-9.e-]+)"))) << whole;
  ASSERT_TRUE(std::regex_search(whole, estimate, std::regex("\"memory_estimate_gb\": ([0-9.e-]+)")));
  EXPECT_GT(std::stod(peak[1]), 0.01);
#ifndef SURFCAP_SANITIZED  // the sanitizers' shadow memory and quarantine are not in the model
  EXPECT_LT(std::stod(peak[1]), std::stod(estimate[1])) << whole;
  EXPECT_NE(whole.find("\"within_memory_cap\": true"), std::string::npos) << whole;
#endif

  const auto both = test::Run(kSurfcap + " curvature " + dir.File("wp2.ply") +
                              " --memory 1 --tile-points 5000 -o " + dir.File("both"));
  EXPECT_EQ(both.exit_code, 2) << both.err;
  EXPECT_NE(both.err.find("--memory and --tile-points: give one"), std::string::npos) << both.err;
  EXPECT_FALSE(test::Exists(dir.File("both")));
}

TEST(TiledJobs, AMeshIsAnalysedWholeAndABadSizeIsRefused) {
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp2 --spacing 5 -o " + dir.File("wp2.stl")).exit_code, 0);
  const auto mesh = test::Run(kSurfcap + " curvature " + dir.File("wp2.stl") +
                              " -q --no-png --no-report --no-table --tile-points 100 -o " + dir.File("mesh"));
  ASSERT_EQ(mesh.exit_code, 0) << mesh.err;
  EXPECT_NE(test::ReadFile(dir.File("mesh/wp2_summary.json")).find("is a mesh, analysed whole"),
            std::string::npos);
  const auto bad =
      test::Run(kSurfcap + " curvature " + dir.File("wp2.stl") + " --tile-points -5 -o " + dir.File("bad"));
  EXPECT_EQ(bad.exit_code, 2) << bad.err;
  EXPECT_NE(bad.err.find("--tile-points"), std::string::npos) << bad.err;
  EXPECT_FALSE(test::Exists(dir.File("bad")));
}

}  // namespace
}  // namespace surfcap
