// Real CAD parts, not designed here: the STEP, IGES and BREP models of Debian's occt-misc package
// (/usr/share/opencascade/data; tools/setup.sh test installs it), tessellated at the deflections users
// pick, exported as binary STL, OpenCASCADE's ASCII STL and 6-digit ASCII, read back and judged vertex
// by vertex against the exact curvature of their CAD faces (export_judge.h). The table is printed per
// part, export and kind of vertex; tests/cad/README.md keeps it.
//
// SURFCAP_REAL_PARTS=path1:path2 judges those files instead (RealCadPartsListed.ListedPartsExports).
//
// Not yet the target (at most 0.5 % of the vertices wrong but ok): the guards below are today's worst
// share per part over the nine exports plus one point, so that nothing gets worse unnoticed. Before
// the one-ring check (2026-12-22): screw 3.1 %, linkrods 22.9 %, Pump_Nut 13.1 %, CrankArm refused
// ("no root shape": a line after its root shape); after it 3.1, 12.3, 10.4, 12.4 %; with recognised
// primitives and the ASCII files' digits (2026-12-24) 3.1, 4.5, 6.5, 10.0 %; with Euler's check
// 3.1, 2.8, 5.5, 8.1 %; with planes tessellated by their boundary (2026-12-25) 3.1, 2.8, 5.5, 7.1 %; with
// the one-ring check on rings from 0.1 rad (2026-12-25) 2.8, 2.6, 5.5, 6.8 %.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "../pipeline/test_files.h"
#include "export_judge.h"

namespace surfcap {
namespace {

using test::Judgement;
using test::StlExport;

constexpr const char* kData = "/usr/share/opencascade/data/";

struct Tessellation {
  double deflection_mm, angular_deg;
};

bool Exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

struct RealPart {
  std::string path;
  double worst_wrong_share;  // the guard: today's worst over the exports, + 0.01
};

std::vector<RealPart> DefaultParts() {
  std::vector<RealPart> parts;
  for (const RealPart& p : {RealPart{"step/screw.step", 0.038}, RealPart{"step/linkrods.step", 0.036},
                            RealPart{"occ/Pump_Nut.brep", 0.065}, RealPart{"occ/CrankArm.brep", 0.078}})
    parts.push_back({std::string(kData) + p.path, p.worst_wrong_share});
  return parts;
}

// SURFCAP_REAL_PARTS's files where it is set (each held to the target), else the default parts.
std::vector<RealPart> PartsToJudge() {
  const char* list = std::getenv("SURFCAP_REAL_PARTS");
  if (!list) return DefaultParts();
  std::vector<RealPart> parts;
  std::stringstream in(list);
  for (std::string p; std::getline(in, p, ':');) parts.push_back({p, 0.005});
  return parts;
}

// The tessellations judged: those users pick; under the sanitizers (a build whose figures the Release
// run checks) only the first, so that they look at the same code on a fifth of the vertices.
std::vector<Tessellation> Tessellations() {
#ifdef SURFCAP_SANITIZED
  return {Tessellation{0.05, 28.6}};
#else
  return {Tessellation{0.05, 28.6}, Tessellation{0.01, 11.5}, Tessellation{0.1, 28.6}};
#endif
}

// One part, at every export and tessellation: its worst wrong-but-ok share within the guard.
void JudgeExports(const RealPart& part) {
  test::TempDir dir;
  const std::string& path = part.path;
  const std::string name = path.substr(path.rfind('/') + 1);
  for (const Tessellation t : Tessellations()) {
    for (const StlExport how : {StlExport::kBinary, StlExport::kAsciiOcct, StlExport::kAscii6Digits}) {
      char label[96];
      std::snprintf(label, sizeof label, "%s %g mm %.2g rad", name.c_str(), t.deflection_mm,
                    t.angular_deg * M_PI / 180);
      const Judgement j = test::Measure(path, label, dir.path(), t.deflection_mm, t.angular_deg, how,
                                        std::getenv("SURFCAP_MESHLAB") != nullptr);
      test::PrintKinds(j);
      EXPECT_LE(j.WrongShare(), part.worst_wrong_share) << label << " " << test::StlExportName(how);
    }
  }
}

// One test per part (ctest runs them side by side; under the sanitizers a part takes 1-2 min).
class RealCadParts : public testing::TestWithParam<int> {};

TEST_P(RealCadParts, ExportsAreRightOrFlagged) {
  if (!Exists(std::string(kData) + "step/screw.step")) GTEST_SKIP() << "occt-misc is not installed";
  if (std::getenv("SURFCAP_REAL_PARTS")) GTEST_SKIP() << "SURFCAP_REAL_PARTS given: see ListedPartsExports";
  JudgeExports(DefaultParts()[GetParam()]);
}

INSTANTIATE_TEST_SUITE_P(Part, RealCadParts, testing::Range(0, 4),
                         [](const testing::TestParamInfo<int>& info) {
                           std::string name = DefaultParts()[info.param].path;
                           name = name.substr(name.rfind('/') + 1);
                           return name.substr(0, name.find('.'));
                         });

// SURFCAP_REAL_PARTS=path1:path2: those files instead, each within 0.5 % (the target).
TEST(RealCadPartsListed, ListedPartsExports) {
  if (!std::getenv("SURFCAP_REAL_PARTS")) GTEST_SKIP() << "SURFCAP_REAL_PARTS not set";
  for (const RealPart& part : PartsToJudge()) JudgeExports(part);
}

// MeshLab side by side (MeshLab 2020.09's Discrete Curvatures, as tools/compare_meshlab.sh runs it):
// each part at 0.05 mm / 0.5 rad in OpenCASCADE's ASCII, both medians of |H - H_exact| printed over the
// vertices surfcap calls ok on one CAD face. (SURFCAP_MESHLAB=1 adds MeshLab's column to every line of
// ExportsAreRightOrFlagged.) The target is <= 1 on every part; measured 2026-12-24 surfcap's / MeshLab's
// median: screw 0.14, linkrods 0.0002, Pump_Nut 0.009, CrankArm 0.015 (the fillets, cones and tori take
// their recognised primitives' values). The guard: screw's + 20 %, 0.05 for the others.
TEST(RealCadParts, SideBySideWithMeshLab) {
  const std::map<std::string, double> ratio_guard = {
      {"screw.step", 0.17}, {"linkrods.step", 0.05}, {"Pump_Nut.brep", 0.05}, {"CrankArm.brep", 0.05}};
  if (!Exists(std::string(kData) + "step/screw.step")) GTEST_SKIP() << "occt-misc is not installed";
  if (!test::HaveMeshLab())
    GTEST_SKIP() << "meshlabserver or xvfb-run not installed (tools/setup.sh installs them)";
  test::TempDir dir;
  for (const RealPart& part : PartsToJudge()) {
    const std::string name = part.path.substr(part.path.rfind('/') + 1);
    const Judgement j = test::Measure(part.path, name + " 0.05 mm 0.5 rad", dir.path(), 0.05, 28.6,
                                      StlExport::kAsciiOcct, true);
    ASSERT_FALSE(std::isnan(j.meshlab_median_h_error)) << name << ": MeshLab did not run (see its log)";
    std::printf("  %s: median |H err| surfcap %.3g, MeshLab %.3g 1/m (ratio %.2f)\n", name.c_str(),
                j.MedianHError(), j.meshlab_median_h_error, j.MedianHError() / j.meshlab_median_h_error);
    const auto guard = ratio_guard.find(name);
    if (guard != ratio_guard.end()) {
      EXPECT_LE(j.MedianHError() / j.meshlab_median_h_error, guard->second) << name;
    }
  }
}

}  // namespace
}  // namespace surfcap
