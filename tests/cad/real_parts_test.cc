// Real CAD parts, not designed here: the STEP, IGES and BREP models of Debian's occt-misc package
// (/usr/share/opencascade/data; tools/setup.sh test installs it), tessellated at the deflections users
// pick, exported as binary STL, OpenCASCADE's ASCII STL and 6-digit ASCII, read back and judged vertex
// by vertex against the exact curvature of their CAD faces (export_judge.h). The table is printed per
// part, export and kind of vertex; tests/cad/README.md keeps it.
//
// SURFCAP_REAL_PARTS=path1:path2 judges those files instead (at every export and deflection below).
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

std::vector<std::string> PartsToJudge() {
  std::vector<std::string> parts;
  if (const char* list = std::getenv("SURFCAP_REAL_PARTS")) {
    std::stringstream in(list);
    for (std::string p; std::getline(in, p, ':');) parts.push_back(p);
    return parts;
  }
  for (const char* p : {"step/screw.step", "step/linkrods.step", "occ/Pump_Nut.brep", "occ/CrankArm.brep"})
    parts.push_back(std::string(kData) + p);
  return parts;
}

TEST(RealCadParts, ExportsAreRightOrFlagged) {
  if (!Exists(std::string(kData) + "step/screw.step")) GTEST_SKIP() << "occt-misc is not installed";
  test::TempDir dir;
  for (const std::string& path : PartsToJudge()) {
    const std::string name = path.substr(path.rfind('/') + 1);
    for (const Tessellation t : {Tessellation{0.05, 28.6}, Tessellation{0.01, 11.5}, Tessellation{0.1, 28.6}}) {
      for (const StlExport how : {StlExport::kBinary, StlExport::kAsciiOcct, StlExport::kAscii6Digits}) {
        char label[96];
        std::snprintf(label, sizeof label, "%s %g mm %.2g rad", name.c_str(), t.deflection_mm,
                      t.angular_deg * M_PI / 180);
        const Judgement j = test::Measure(path, label, dir.path(), t.deflection_mm, t.angular_deg, how);
        test::PrintKinds(j);
        EXPECT_LE(j.WrongShare(), 0.005) << label << " " << test::StlExportName(how);
      }
    }
  }
}

}  // namespace
}  // namespace surfcap
