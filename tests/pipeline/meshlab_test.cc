// MeshLab, the viewer surfcap's users have, on every PLY that `surfcap analyze` writes (label
// "meshlab": it needs meshlabserver and xvfb-run, which tools/setup.sh installs).
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

#include "test_files.h"

namespace surfcap {
namespace {

const std::string kSurfcap = SURFCAP_BINARY;
const std::string kSource = SURFCAP_SOURCE_DIR;

bool HaveMeshLab() {
  return std::system("command -v meshlabserver > /dev/null && command -v xvfb-run > /dev/null") == 0;
}

// MeshLab (the viewer our users have) reads every file with the right counts, and re-saving with
// colours and quality keeps them.
TEST(MeshLab, ReadsEveryOutput) {
  if (!HaveMeshLab()) GTEST_SKIP() << "meshlabserver or xvfb-run not installed (tools/setup.sh installs them)";
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp2 --spacing 10 -o " + dir.File("wp2.stl")).exit_code, 0);
  // surfcap path writes the analyze outputs and the path's.
  ASSERT_EQ(test::Run(kSurfcap + " path " + dir.File("wp2.stl") + " --raster 0 --step 20 -o " + dir.path() + " -q")
                .exit_code,
            0);
  for (const std::string suffix : {"_curvature.ply", "_gauss.ply", "_surface_ellipses.ply", "_velocity.ply",
                                   "_feed.ply", "_velocity_ellipses.ply", "_verification.ply", "_path.ply",
                                   "_directions.ply"}) {
    const std::string file = dir.File("wp2" + suffix), resaved = dir.File("resaved" + suffix);
    const std::string original = test::ReadFile(file);
    const size_t v = original.find("element vertex "), f = original.find("element face ");
    const long vn = std::stol(original.substr(v + 15)), fn = std::stol(original.substr(f + 13));
    const auto r = test::Run("xvfb-run -a -s '-screen 0 640x480x24' meshlabserver -i " + file + " -o " +
                             resaved + " -m vc vq vn");
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    const std::string log = r.out + r.err;
    EXPECT_NE(log.find("loaded has " + std::to_string(vn) + " vn " + std::to_string(fn) + " fn"),
              std::string::npos)
        << suffix << "\n"
        << log;
    // Same vertex records (x y z nx ny nz r g b a quality) after MeshLab's round trip.
    const std::string again = test::ReadFile(resaved);
    const size_t body1 = original.find("end_header\n") + 11, body2 = again.find("end_header\n") + 11;
    ASSERT_NE(again.find("property uchar red"), std::string::npos);
    ASSERT_NE(again.find("property float quality"), std::string::npos);
    const size_t record = 32;
    if (original.find("property float quality\nelement face") != std::string::npos) {  // no extra properties
      EXPECT_EQ(original.compare(body1, vn * record, again, body2, vn * record), 0) << suffix;
    }
  }
}

// tools/compare_meshlab.sh on WP2 at 2 mm: both times, and both errors against the exact H, MeshLab's
// (1/mm, opposite sign, read through --quality-scale -1000) the larger by far (measured with MeshLab 2020.09:
// its median 4.4e-5 at 1 mm; surfcap's 1.1e-5 on meshes/wp2.stl).
TEST(MeshLab, CompareScriptTimesBothAndMeasuresBothErrors) {
  if (!HaveMeshLab()) GTEST_SKIP() << "meshlabserver or xvfb-run not installed (tools/setup.sh installs them)";
  const auto r = test::Run("SURFCAP=" + kSurfcap + " ROUNDS=1 " + kSource + "/tools/compare_meshlab.sh " + kSource +
                           "/meshes/wp2.stl wp2");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("MeshLab Discrete Curvatures (mean), 1 thread:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("surfcap curvature, all cores:"), std::string::npos) << r.out;
  auto median = [&](const std::string& tool) {
    const size_t line = r.out.find("    " + tool + ": ");
    if (line == std::string::npos) return -1.0;
    const size_t at = r.out.find("median ", line);
    return std::stod(r.out.substr(at + 7));
  };
  const double meshlab = median("MeshLab"), surfcap = median("surfcap");
  EXPECT_GT(meshlab, 0) << r.out;
  EXPECT_GT(surfcap, 0) << r.out;
  EXPECT_LT(surfcap, 2e-5) << r.out;
  EXPECT_GT(meshlab, 3 * surfcap) << r.out;
  EXPECT_LT(meshlab, 1e-2) << r.out;  // the sign and the unit read right (else ~2)
  const auto bad = test::Run(kSource + "/tools/compare_meshlab.sh /nonexistent.stl");
  EXPECT_EQ(bad.exit_code, 3) << bad.err;
}

}  // namespace
}  // namespace surfcap
