#include "pipeline/io/reader_modules.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "pipeline/io/errors.h"
#include "pipeline/io/load_surface.h"
#include "test_files.h"

namespace surfcap {
namespace {

bool ProcessMaps(const std::string& library) {
  std::ifstream maps("/proc/self/maps");
  std::string line;
  while (std::getline(maps, line)) {
    if (line.find(library) != std::string::npos) return true;
  }
  return false;
}

TEST(ReaderModules, BothModulesAreFoundAndAnUnknownOneIsNot) {
  for (const char* module : {"libsurfcap_assimp_reader.so", "libsurfcap_pcl_reader.so"}) {
    const std::string path = FindReaderModule(module);
    ASSERT_FALSE(path.empty()) << module;
    EXPECT_EQ(path.substr(path.size() - std::string(module).size()), module);
  }
  EXPECT_EQ(FindReaderModule("libsurfcap_no_such_reader.so"), "");
}

TEST(ReaderModules, AMissingModuleIsAnErrorNamingTheFileAndTheModule) {
  try {
    ReadWithModule("libsurfcap_no_such_reader.so", "cloud.pcd", "", InputInfo{}, 1e-3);
    FAIL() << "no error";
  } catch (const SurfcapError& e) {
    EXPECT_EQ(e.code(), kExitInternal);
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("cloud.pcd: ", 0), 0u) << what;
    EXPECT_NE(what.find("libsurfcap_no_such_reader.so"), std::string::npos) << what;
  }
}

// A point cloud is read by PCL in the parser's child: this process never maps PCL (nor VTK, which
// comes with it), whose ~50 libraries cost every surfcap start ~45 ms when they were linked in.
TEST(ReaderModules, PclIsOpenedOnlyInTheParsersChild) {
  test::TempDir dir;
  std::ostringstream pcd;
  pcd << "# .PCD v0.7\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 4\nHEIGHT 1\n"
         "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 4\nDATA ascii\n0 0 0\n10 0 0\n0 10 0\n10 10 1\n";
  test::WriteFile(dir.File("c.pcd"), pcd.str());
  const LoadedSurface s = LoadSurface(dir.File("c.pcd"), LengthUnit::kMillimetre);
  ASSERT_EQ(s.samples.VertexCount(), 4);
  EXPECT_DOUBLE_EQ(s.samples.positions_m[3].z(), 1e-3);
  EXPECT_FALSE(ProcessMaps("libpcl_"));
  EXPECT_FALSE(ProcessMaps("libvtk"));
  EXPECT_FALSE(ProcessMaps("libsurfcap_pcl_reader"));
}

}  // namespace
}  // namespace surfcap
