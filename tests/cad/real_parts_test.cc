// Real CAD parts, not designed here: the STEP, IGES and BREP models of Debian's occt-misc package
// (/usr/share/opencascade/data; tools/setup.sh test installs it), tessellated at the deflections users
// pick, exported as binary STL, OpenCASCADE's ASCII STL and 6-digit ASCII, read back and judged vertex
// by vertex against the exact curvature of their CAD faces (export_judge.h). The table is printed per
// part, export and kind of vertex; tests/cad/README.md keeps it.
//
// SURFCAP_REAL_PARTS=path1:path2 judges those files instead (at every export and deflection below).
//
// Not yet the target (at most 0.5 % of the vertices wrong but ok): the guards below are today's worst
// share per part over the nine exports plus one point, so that nothing gets worse unnoticed. Before
// the one-ring check (2026-12-22): screw 3.1 %, linkrods 22.9 %, Pump_Nut 13.1 %, CrankArm refused
// ("no root shape": a line after its root shape); now 3.1, 12.3, 10.4, 12.4 %.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <sys/stat.h>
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

std::vector<RealPart> PartsToJudge() {
  std::vector<RealPart> parts;
  if (const char* list = std::getenv("SURFCAP_REAL_PARTS")) {
    std::stringstream in(list);
    for (std::string p; std::getline(in, p, ':');) parts.push_back({p, 0.005});
    return parts;
  }
  for (const RealPart& p : {RealPart{"step/screw.step", 0.041}, RealPart{"step/linkrods.step", 0.133},
                            RealPart{"occ/Pump_Nut.brep", 0.114}, RealPart{"occ/CrankArm.brep", 0.134}})
    parts.push_back({std::string(kData) + p.path, p.worst_wrong_share});
  return parts;
}

TEST(RealCadParts, ExportsAreRightOrFlagged) {
  if (!Exists(std::string(kData) + "step/screw.step")) GTEST_SKIP() << "occt-misc is not installed";
  test::TempDir dir;
  for (const RealPart& part : PartsToJudge()) {
    const std::string& path = part.path;
    const std::string name = path.substr(path.rfind('/') + 1);
    for (const Tessellation t : {Tessellation{0.05, 28.6}, Tessellation{0.01, 11.5}, Tessellation{0.1, 28.6}}) {
      for (const StlExport how : {StlExport::kBinary, StlExport::kAsciiOcct, StlExport::kAscii6Digits}) {
        char label[96];
        std::snprintf(label, sizeof label, "%s %g mm %.2g rad", name.c_str(), t.deflection_mm,
                      t.angular_deg * M_PI / 180);
        const Judgement j = test::Measure(path, label, dir.path(), t.deflection_mm, t.angular_deg, how);
        test::PrintKinds(j);
        EXPECT_LE(j.WrongShare(), part.worst_wrong_share) << label << " " << test::StlExportName(how);
      }
    }
  }
}

}  // namespace
}  // namespace surfcap
