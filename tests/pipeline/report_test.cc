// NAME_report.html as a run writes it: self-contained, under 3 MB for meshes/wp2.stl, every picture
// embedded, listed in the summary; the pictures in the format asked for; and, where Chromium is
// installed (tools/setup.sh chromium), the page as a browser shows it: not blank, the figures drawn.
#include <gtest/gtest.h>

#include <cstdlib>

#include "test_files.h"
#include "test_png.h"

namespace surfcap {
namespace {

const std::string kSurfcap = SURFCAP_BINARY;
const std::string kSource = SURFCAP_SOURCE_DIR;

int Count(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(Report, Wp2SelfContainedWithEveryPicture) {
  test::TempDir dir;
  const auto r = test::Run(kSurfcap + " analyze " + kSource + "/meshes/wp2.stl -q --no-table -o " + dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = test::ReadFile(dir.File("wp2_report.html"));
  EXPECT_GT(html.size(), 100000u);
  EXPECT_LT(html.size(), 3000000u);  // the limit for wp2
  // Four maps and three histograms, all as data: nothing fetched, nothing run.
  EXPECT_EQ(Count(html, "<img "), 7);
  EXPECT_EQ(Count(html, "src=\"data:image/png;base64,"), 7);
  EXPECT_EQ(Count(html, "http"), 0);
  EXPECT_EQ(Count(html, "<script"), 0);
  EXPECT_NE(html.find("Robot (Phase B)"), std::string::npos);
  EXPECT_NE(test::ReadFile(dir.File("wp2_summary.json")).find("wp2_report.html"), std::string::npos);
  // The pictures themselves: PNGs with a coloured map.
  for (const char* name : {"wp2_curvature.png", "wp2_gauss.png", "wp2_velocity.png", "wp2_feed.png"}) {
    const test::PngContent c = test::InspectPng(test::ReadFile(dir.File(name)));
    EXPECT_TRUE(c.valid) << name;
    EXPECT_GT(c.colourful_share, 0.05) << name;  // coolwarm's middle is grey: H's map has the fewest
  }
}

TEST(Report, PlotFormatSvgAndNoReport) {
  test::TempDir dir;
  auto r = test::Run(kSurfcap + " analyze " + kSource + "/meshes/wp1.stl -q --no-table --plot-format svg -o " +
                     dir.File("svg"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* name : {"wp1_curvature", "wp1_gauss", "wp1_velocity", "wp1_feed"}) {
    EXPECT_EQ(test::ReadFile(dir.File(std::string("svg/") + name + ".svg")).rfind("<?xml", 0), 0u) << name;
    EXPECT_FALSE(test::Exists(dir.File(std::string("svg/") + name + ".png"))) << name;
  }
  // The report embeds PNGs whatever the pictures' format (a browser shows them all the same).
  EXPECT_EQ(Count(test::ReadFile(dir.File("svg/wp1_report.html")), "src=\"data:image/png;base64,"), 7);
  r = test::Run(kSurfcap + " curvature " + kSource + "/meshes/wp1.stl -q --no-table --no-report -o " +
                dir.File("none"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(test::Exists(dir.File("none/wp1_report.html")));
  EXPECT_EQ(test::ReadFile(dir.File("none/wp1_summary.json")).find("wp1_report.html"), std::string::npos);
  r = test::Run(kSurfcap + " analyze " + kSource + "/meshes/wp1.stl -q --plot-format jpg -o " + dir.File("bad"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--plot-format"), std::string::npos) << r.err;
}

TEST(Report, CurvatureRunHasNoRobotSection) {
  test::TempDir dir;
  const auto r = test::Run(kSurfcap + " curvature " + kSource + "/meshes/wp1.stl -q --no-table --no-png -o " +
                           dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = test::ReadFile(dir.File("wp1_report.html"));
  EXPECT_EQ(Count(html, "src=\"data:image/png;base64,"), 3);  // H's and K's maps, H's histogram: report-only
  EXPECT_EQ(html.find("Robot (Phase B)"), std::string::npos);
  EXPECT_FALSE(test::Exists(dir.File("wp1_curvature.png")));
}

TEST(Report, ChromiumShowsTheFigures) {
  if (std::system("command -v chromium >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "chromium is not installed (bash tools/setup.sh chromium installs it)";
  test::TempDir dir;
  const auto r = test::Run(kSurfcap + " analyze " + kSource + "/meshes/wp2.stl -q --no-table -o " + dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Offline: the page must not need the network (a proxy that does not exist would show it if it did).
  const auto shot = test::Run("chromium --headless --no-sandbox --disable-gpu --hide-scrollbars "
                              "--proxy-server=127.0.0.1:9 --window-size=1200,6000 --screenshot=" +
                              dir.File("shot.png") + " file://" + dir.File("wp2_report.html"));
  const test::PngContent c = test::InspectPng(test::ReadFile(dir.File("shot.png")));
  ASSERT_TRUE(c.valid) << shot.err;
  EXPECT_EQ(c.width, 1200);
  EXPECT_GT(c.non_white_share, 0.1);
  // The colour maps' saturated pixels: drawn only if the embedded pictures were decoded.
  EXPECT_GT(c.colourful_share, 0.08);
  EXPECT_GT(c.distinct_colours, 5000);
}

}  // namespace
}  // namespace surfcap
