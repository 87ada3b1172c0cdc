// Tool path CSV files: the columns found by the header, comments and blank lines skipped, every
// malformed line named, an empty path refused (exit 3).
#include "pipeline/io/path_csv.h"

#include <gtest/gtest.h>

#include "pipeline/io/errors.h"

namespace surfcap {
namespace {

TEST(PathCsv, ColumnsByNameWithFeed) {
  const PathCsv p = ParsePathCsv("p.csv", "# a path\nfeed_mm_s, z ,x,y\n\n100, 3, 1, 2\n# mid\n50,6,4,5\n");
  ASSERT_EQ(p.points.size(), 2u);
  EXPECT_EQ(p.points[0], Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(p.points[1], Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(p.feed_mm_s, (std::vector<double>{100, 50}));
  EXPECT_EQ(p.lines, (std::vector<int>{4, 6}));
}

TEST(PathCsv, WithoutFeedAndCrLf) {
  const PathCsv p = ParsePathCsv("p.csv", "x,y,z\r\n1,2,3\r\n");
  ASSERT_EQ(p.points.size(), 1u);
  EXPECT_TRUE(p.feed_mm_s.empty());
}

void ExpectRefused(const std::string& text, const std::string& message) {
  try {
    ParsePathCsv("p.csv", text);
    ADD_FAILURE() << "accepted: " << text;
  } catch (const SurfcapError& e) {
    EXPECT_EQ(e.code(), kExitBadInput);
    EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("p.csv: ", 0), 0u) << e.what();
  }
}

TEST(PathCsv, BadFilesNameTheLine) {
  ExpectRefused("", "empty");
  ExpectRefused("x,y,z\n", "no points");
  ExpectRefused("x,y\n1,2\n", "line 1: the header must name the columns x, y and z");
  ExpectRefused("x,y,z\n1,2,3\n1,2\n", "line 3: no value in column z");
  ExpectRefused("x,y,z\n1,nan,3\n", "line 2: y is 'nan', not a finite number");
  ExpectRefused("x,y,z\n1,2,3mm\n", "line 2: z is '3mm'");
  ExpectRefused("x,y,z\n1,,3\n", "line 2: y is ''");
  ExpectRefused("x,y,z,feed_mm_s\n1,2,3,-5\n", "line 2: feed_mm_s must be >= 0");
}

}  // namespace
}  // namespace surfcap
