// NAME_report.html from a summary: the sections a reader needs, every status explained, text escaped,
// pictures embedded as decodable PNG data, no wall-clock timings.
#include "pipeline/outputs/html_report.h"

#include <gtest/gtest.h>

#include "geometry/analysis/surface_analysis.h"
#include "kinematics/method/surface_point_kinematics.h"
#include "pipeline/outputs/figure.h"
#include "test_png.h"

namespace surfcap {
namespace {

TEST(Base64, Rfc4648Vectors) {
  EXPECT_EQ(Base64(""), "");
  EXPECT_EQ(Base64("f"), "Zg==");
  EXPECT_EQ(Base64("fo"), "Zm8=");
  EXPECT_EQ(Base64("foo"), "Zm9v");
  EXPECT_EQ(Base64("foob"), "Zm9vYg==");
  EXPECT_EQ(Base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(Base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(Base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(HtmlEscape, MarkupCharacters) { EXPECT_EQ(HtmlEscape("<a & \"b\">"), "&lt;a &amp; &quot;b&quot;&gt;"); }

std::string Decode64(const std::string& text) {
  const std::string digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  unsigned v = 0;
  int bits = 0;
  for (char c : text) {
    if (c == '=') break;
    v = v << 6 | static_cast<unsigned>(digits.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out += static_cast<char>((v >> bits) & 255);
    }
  }
  return out;
}

const char* kSummary = R"({"command_line": "surfcap analyze part.stl -o out",
  "input": {"file": "part<1>.stl", "format": "binary STL", "unit": "mm", "points": 100, "faces": 180},
  "surface_status_counts": {"ok": 90, "not_selected": 4, "too_few_neighbours": 0, "ill_conditioned": 6,
                            "non_finite_input": 0, "fit_off_mesh": 0},
  "surface_maps": {"H_per_m": {"count": 90, "min": -1.5, "median": 0.25, "max": 3}},
  "status_counts": {"ok": 80, "unreachable": 10, "outside_joint_limits": 0, "singular": 0, "fit_failed": 6,
                    "not_selected": 4},
  "robot_maps": {"feed_min_m_s": {"count": 80, "min": 0.02, "median": 0.2, "max": 1.5}},
  "robot": {"model": "ur5", "branch": "right-up-noflip"},
  "warnings": ["<script>alert(1)</script> is not run"],
  "files": ["out/part_curvature.ply"],
  "seconds": {"surface": 0.123456789}, "points_per_second": 98765.4321})";

TEST(HtmlReport, SectionsStatusesAndPictures) {
  MapFigure f;
  f.title = {"a picture"};
  const std::string png = DrawMap(f, PlotFormat::kPng);
  const std::string html = HtmlReport({kSummary, "{\"robot\": {}}\n", {{"the map", "out/part_feed.png", png}}});
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  for (const char* text : {"Input and its checks", "part&lt;1&gt;.stl", "Points per status", "Maps",
                           "Pictures", "Configuration", "Reproduce this run", "surfcap analyze part.stl -o out",
                           "mean curvature H", "feed safe in every tangent direction", "out/part_feed.png",
                           "&lt;script&gt;alert(1)&lt;/script&gt; is not run"}) {
    EXPECT_NE(html.find(text), std::string::npos) << text;
  }
  EXPECT_EQ(html.find("<script"), std::string::npos);  // nothing to run, nothing unescaped
  // Every status has its meaning, and the flagged ones (non-zero, not ok) are marked.
  EXPECT_NE(html.find(SurfaceStatusMeaning(SurfaceStatus::kIllConditioned)), std::string::npos);
  EXPECT_NE(html.find(PointStatusMeaning(PointStatus::kUnreachable)), std::string::npos);
  EXPECT_NE(html.find("class=flag><td>ill_conditioned"), std::string::npos);
  EXPECT_NE(html.find("class=flag><td>unreachable"), std::string::npos);
  EXPECT_EQ(html.find("class=flag><td>singular"), std::string::npos);
  // No timings: the same run writes the same report.
  EXPECT_EQ(html.find("0.123456789"), std::string::npos);
  EXPECT_EQ(html.find("98765"), std::string::npos);
  // The picture is the PNG it was given.
  const std::string key = "data:image/png;base64,";
  const size_t at = html.find(key);
  ASSERT_NE(at, std::string::npos);
  const size_t end = html.find('"', at);
  EXPECT_EQ(Decode64(html.substr(at + key.size(), end - at - key.size())), png);
  EXPECT_TRUE(test::InspectPng(png).valid);
}

TEST(HtmlReport, NotJsonIsAnError) {
  EXPECT_THROW(HtmlReport({"{not json", "", {}}), std::runtime_error);
}

}  // namespace
}  // namespace surfcap
