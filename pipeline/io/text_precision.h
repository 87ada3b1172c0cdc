// How many significant digits a text file's coordinates carry: an ASCII STL written with "%e" has 7,
// with "%g" 6, where a binary STL's float32 has about 7.2. The analysis takes the rounding this
// leaves (half a unit of the last digit of the largest coordinate) as the coordinates' precision.
#pragma once

#include <string>

namespace surfcap {

/// The most significant digits any decimal number with a point or an exponent in the first
/// `max_numbers` of them in `text` carries (a writer's precision: "%g" drops trailing zeros, so the
/// most is what it wrote); 0 where there is none. With a `line_word`, only the numbers on lines whose
/// first word it is ("vertex" in an STL, whose facet normals may be written otherwise; "v" in an OBJ).
int TextSignificantDigits(const std::string& text, const std::string& line_word = "",
                          long max_numbers = 1 << 20);

/// Half a unit of the last of `digits` significant digits of a number of magnitude `largest`
/// (0 for digits <= 0).
double DecimalRounding(double largest, int digits);

}  // namespace surfcap
