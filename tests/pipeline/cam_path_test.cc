#include "pipeline/io/cam_path.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pipeline/io/errors.h"

namespace surfcap {
namespace {

// The message of the refusal `parse` throws on `text` (kExitBadInput), or "".
template <typename Parse>
std::string ErrorOf(Parse parse, const std::string& text) {
  try {
    parse(text);
  } catch (const SurfcapError& e) {
    EXPECT_EQ(e.code(), kExitBadInput);
    return e.what();
  }
  return "";
}
std::string GcodeError(const std::string& text) {
  return ErrorOf([](const std::string& t) { ParseGcode("p.nc", t, 1.0); }, text);
}
std::string AptError(const std::string& text) {
  return ErrorOf([](const std::string& t) { ParseAptCl("p.cls", t); }, text);
}

TEST(CamPath, GcodeLinesArcsFeedsAndLinks) {
  const std::string program =
      "%\n"
      "(a quarter circle and back)\n"
      "N10 G21 G90 G17 G94\n"
      "N20 G0 X10 Y0 Z5 ; above the start\n"
      "N30 G1 Z0 F600\n"
      "N40 G3 X0 Y10 I-10 J0\n"
      "N50 G1 X0 Y20\n"
      "N60 G0 Z5\n"
      "N70 X30 Y0\n"
      "N80 G1 Z0 F1200\n"
      "N90 G91 G1 X5\n"
      "M30\n"
      "%\n";
  const PathCsv p = ParseGcode("p.nc", program, 1.0);
  EXPECT_TRUE(p.in_millimetres);
  // (10, 0, 5) start of the plunge, (10, 0, 0), 16 arc points (15.7 mm at 1 mm), (0, 20, 0);
  // after the link: (30, 0, 5), (30, 0, 0), (35, 0, 0).
  ASSERT_EQ(p.points.size(), 2u + 16u + 1u + 3u);
  EXPECT_EQ(p.points[0], Eigen::Vector3d(10, 0, 5));
  for (int k = 2; k < 18; ++k) EXPECT_NEAR(p.points[k].head<2>().norm(), 10, 1e-9) << k;
  EXPECT_LT((p.points[17] - Eigen::Vector3d(0, 10, 0)).norm(), 1e-12);
  EXPECT_GT(p.points[5].x(), 0);  // counter-clockwise from (10, 0): through the first quadrant
  EXPECT_GT(p.points[5].y(), 0);
  EXPECT_EQ(p.points[18], Eigen::Vector3d(0, 20, 0));
  EXPECT_EQ(p.points[19], Eigen::Vector3d(30, 0, 5));
  EXPECT_TRUE(p.gap_before[19]);
  for (int k = 0; k < 22; ++k) EXPECT_EQ(p.gap_before[k] != 0, k == 19) << k;
  EXPECT_EQ(p.points[21], Eigen::Vector3d(35, 0, 0));  // incremental
  EXPECT_NEAR(p.feed_mm_s[5], 10, 1e-12);
  EXPECT_NEAR(p.feed_mm_s[21], 20, 1e-12);
  EXPECT_EQ(p.lines[5], 6);
}

TEST(CamPath, GcodeRadiusArcsInchesAndPlanes) {
  // G2 by R from (0, 0) to (20, 0) about (10, 0): clockwise, so through y > 0; -R: the long way.
  PathCsv p = ParseGcode("p.nc", "G0 X0 Y0 Z0\nG2 X20 Y0 R10 F100\n", 1.0);
  for (size_t k = 1; k < p.points.size(); ++k) EXPECT_NEAR((p.points[k] - Eigen::Vector3d(10, 0, 0)).norm(), 10, 1e-9);
  EXPECT_GT(p.points[p.points.size() / 2].y(), 9.9);
  p = ParseGcode("p.nc", "G0 X0 Y0 Z0\nG2 X10 Y10 R-10 F100\n", 1.0);  // 270 deg about (10, 0)
  EXPECT_GT(p.points.size(), 40u);
  // Inches: 1 in = 25.4 mm, F in in/min.
  p = ParseGcode("p.nc", "G20 G0 X0 Y0 Z0\nG1 X1 F60\n", 1.0);
  EXPECT_NEAR(p.points.back().x(), 25.4, 1e-12);
  EXPECT_NEAR(p.feed_mm_s.back(), 25.4, 1e-12);
  // G18: the arc in the z-x plane, y fixed.
  p = ParseGcode("p.nc", "G18 G0 X0 Y3 Z10\nG3 X10 Z0 I0 K-10 F100\n", 1.0);
  for (size_t k = 1; k < p.points.size(); ++k) {
    EXPECT_NEAR(std::hypot(p.points[k].x(), p.points[k].z()), 10, 1e-9);
    EXPECT_EQ(p.points[k].y(), 3);
  }
}

TEST(CamPath, GcodeRefusesWhatItCannotFollowNamingTheLine) {
  EXPECT_NE(GcodeError("G0 X0 Y0\nG41 D1 G1 X5\n").find("p.nc: line 2: cutter radius compensation"), std::string::npos);
  EXPECT_NE(GcodeError("G43 H1 Z5\n").find("line 1: tool length compensation"), std::string::npos);
  EXPECT_NE(GcodeError("G0 X0\nM98 P100\n").find("line 2: subprogram"), std::string::npos);
  EXPECT_NE(GcodeError("G1 X0 A90 F100\n").find("line 1: the axis or word A"), std::string::npos);
  EXPECT_NE(GcodeError("#1 = 5\nG1 X#1\n").find("line 1: variables"), std::string::npos);
  EXPECT_NE(GcodeError("G81 X0 Y0 Z-1 R1\n").find("line 1: G81 is not supported"), std::string::npos);
  EXPECT_NE(GcodeError("G0 X0 Y0 Z0\nG2 X20 Y1 I10 J0 F100\n").find("line 2: the arc's end is not on its circle"),
            std::string::npos);
  EXPECT_NE(GcodeError("G0 X0 Y0 Z0\nG2 X20 Y0 R5 F100\n").find("line 2: the arc's radius R is too small"),
            std::string::npos);
  EXPECT_NE(GcodeError("X10 Y10\n").find("line 1: coordinates without a motion"), std::string::npos);
  EXPECT_NE(GcodeError("G1 X1 X2\n").find("line 1: the word X appears twice"), std::string::npos);
  EXPECT_NE(GcodeError("G1 X\n").find("line 1: the word X has no number"), std::string::npos);
  EXPECT_NE(GcodeError("(nothing)\nG0 X1\nM30\n").find("p.nc: no cutting move"), std::string::npos);
  EXPECT_NE(GcodeError("G2 X1 Y1 R1 F10\n").find("line 1: an arc needs a known start"), std::string::npos);
}

TEST(CamPath, AptGotoRapidFedratUnits) {
  const std::string cl =
      "PARTNO/TEST $$ a part\n"
      "UNITS/MM\n"
      "CUTTER/6.0\n"
      "FROM/0,0,50\n"
      "RAPID\n"
      "GOTO/10,0,5\n"
      "FEDRAT/MMPM,600\n"
      "GOTO/10,0,0,0,0,1\n"
      "GOTO/20,$\n"
      "0,0\n"
      "RAPID\n"
      "GOTO/20,0,5\n"
      "RAPID\n"
      "GOTO/30,0,5\n"
      "GOTO/30,0,0\n"
      "FINI\n";
  const PathCsv p = ParseAptCl("p.cls", cl);
  ASSERT_EQ(p.points.size(), 5u);  // (10,0,5) (10,0,0) (20,0,0) | (30,0,5) (30,0,0)
  EXPECT_EQ(p.points[0], Eigen::Vector3d(10, 0, 5));
  EXPECT_EQ(p.points[2], Eigen::Vector3d(20, 0, 0));
  EXPECT_EQ(p.lines[2], 9);
  EXPECT_TRUE(p.gap_before[3]);
  EXPECT_FALSE(p.gap_before[2]);
  EXPECT_NEAR(p.feed_mm_s[1], 10, 1e-12);
  const PathCsv inches = ParseAptCl("p.cls", "UNITS/INCHES\nGOTO/1,0,0\nFEDRAT/60,IPM\nGOTO/2,0,0\n");
  EXPECT_NEAR(inches.points[1].x(), 50.8, 1e-12);
  EXPECT_NEAR(inches.feed_mm_s[1], 25.4, 1e-12);
}

TEST(CamPath, AptRefusesWhatItCannotFollowNamingTheLine) {
  EXPECT_NE(AptError("GOTO/0,0,0\nCIRCLE/0,0,0,0,0,1,5\nGOTO/5,5,0\n").find("p.cls: line 2: the record CIRCLE"),
            std::string::npos);
  EXPECT_NE(AptError("GOTO/1,2\n").find("line 1: GOTO needs x, y, z"), std::string::npos);
  EXPECT_NE(AptError("GOTO/1,a,2\n").find("line 1: 'A' is not a number"), std::string::npos);
  EXPECT_NE(AptError("UNITS/FEET\n").find("line 1: UNITS must be MM or INCHES"), std::string::npos);
  EXPECT_NE(AptError("FEDRAT/0\n").find("line 1: FEDRAT needs a feed > 0"), std::string::npos);
  EXPECT_NE(AptError("PARTNO/X\nFINI\n").find("p.cls: no GOTO"), std::string::npos);
}

TEST(CamPath, FormatsByExtension) {
  EXPECT_TRUE(IsGcodeFile("a.nc") && IsGcodeFile("a.NGC") && IsGcodeFile("a.gcode") && IsGcodeFile("a.tap"));
  EXPECT_TRUE(IsAptFile("a.cls") && IsAptFile("a.APT"));
  EXPECT_FALSE(IsGcodeFile("a.csv") || IsAptFile("a.csv"));
}

}  // namespace
}  // namespace surfcap
