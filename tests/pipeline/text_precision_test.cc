#include "pipeline/io/text_precision.h"

#include <gtest/gtest.h>

namespace surfcap {
namespace {

// What the writers of CAD exports print: "%e" (OpenCASCADE's StlAPI_Writer: 7 digits), "%g" (6,
// trailing zeros dropped), fixed decimals; an STL's facet normals may carry more than its vertices.
TEST(TextPrecision, CountsTheWritersDigits) {
  EXPECT_EQ(TextSignificantDigits("vertex 1.000000e+01 -2.500000e-01 3.141593e+00\n"), 7);
  EXPECT_EQ(TextSignificantDigits("vertex 10 -0.25 3.14159\n"), 6);
  EXPECT_EQ(TextSignificantDigits("v 0.00123456 7\n"), 6);
  EXPECT_EQ(TextSignificantDigits("v 12.50 3.0\n"), 4);  // zeros after a point were written on purpose
  const std::string stl =
      "solid part_2.5\n facet normal 1.234567890e-01 0 1\n  outer loop\n   vertex 8.12345 -2.5 3\n"
      "   vertex 1 2 3.5\n  endloop\n endfacet\nendsolid\n";
  EXPECT_EQ(TextSignificantDigits(stl), 10);
  EXPECT_EQ(TextSignificantDigits(stl, "vertex"), 6);
  EXPECT_EQ(TextSignificantDigits("3 0 1 2\n4 1 2 3 4\n"), 0);  // integers only: no decimals
}

// Half a unit of the last digit of the largest coordinate: 6 digits of 123.456 mm leave 0.0005 mm.
TEST(TextPrecision, RoundingOfTheLargestCoordinate) {
  EXPECT_DOUBLE_EQ(DecimalRounding(123.456, 6), 0.0005);
  EXPECT_DOUBLE_EQ(DecimalRounding(9.9, 7), 5e-7);
  EXPECT_EQ(DecimalRounding(10, 0), 0);
  EXPECT_EQ(DecimalRounding(0, 6), 0);
}

}  // namespace
}  // namespace surfcap
