#include "pipeline/io/text_precision.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace surfcap {
namespace {

bool IsDigit(char c) { return c >= '0' && c <= '9'; }

// The significant digits of the number starting at text[i] (a sign, digits, a point, digits, an
// exponent), and whether it had a point or an exponent; `i` moves past it.
int NumberDigits(const std::string& text, size_t& i, bool& is_decimal) {
  is_decimal = false;
  if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
  int digits = 0, pending_zeros = 0;
  bool leading = true;
  for (; i < text.size() && (IsDigit(text[i]) || text[i] == '.'); ++i) {
    if (text[i] == '.') {
      is_decimal = true;
      continue;
    }
    if (leading && text[i] == '0') continue;
    leading = false;
    if (text[i] == '0') {
      ++pending_zeros;  // counted once a non-zero digit follows, or at the end of an exponent form
    } else {
      digits += pending_zeros + 1;
      pending_zeros = 0;
    }
  }
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    is_decimal = true;
    digits += pending_zeros;  // "1.000000e+01": the writer's seven digits
    ++i;
    if (i < text.size() && (text[i] == '-' || text[i] == '+')) ++i;
    while (i < text.size() && IsDigit(text[i])) ++i;
  } else if (is_decimal) {
    digits += pending_zeros;  // "10.50": trailing zeros after a point were written on purpose
  }
  return digits;
}

}  // namespace

int TextSignificantDigits(const std::string& text, const std::string& line_word, long max_numbers) {
  int most = 0;
  long numbers = 0;
  size_t i = 0;
  while (i < text.size() && numbers < max_numbers) {
    const char c = text[i];
    if (!line_word.empty() && (i == 0 || text[i - 1] == '\n')) {
      // A line: skip its indent; take it only if its first word is line_word.
      size_t word = i;
      while (word < text.size() && (text[word] == ' ' || text[word] == '\t')) ++word;
      const bool wanted = text.compare(word, line_word.size(), line_word) == 0 &&
                          word + line_word.size() < text.size() &&
                          std::isspace(static_cast<unsigned char>(text[word + line_word.size()]));
      if (!wanted) {
        const size_t end = text.find('\n', i);
        i = end == std::string::npos ? text.size() : end + 1;
        continue;
      }
      i = word + line_word.size();
      continue;
    }
    const bool starts = IsDigit(c) || ((c == '-' || c == '+' || c == '.') && i + 1 < text.size() &&
                                       (IsDigit(text[i + 1]) || text[i + 1] == '.'));
    const bool after_word =
        i > 0 && (std::isalnum(static_cast<unsigned char>(text[i - 1])) || text[i - 1] == '_');
    if (!starts || after_word) {
      ++i;
      continue;
    }
    bool is_decimal = false;
    const int digits = NumberDigits(text, i, is_decimal);
    ++numbers;
    if (is_decimal) most = std::max(most, digits);
    while (i < text.size() && (std::isalnum(static_cast<unsigned char>(text[i])) || text[i] == '.')) ++i;
  }
  return most;
}

double DecimalRounding(double largest, int digits) {
  if (digits <= 0 || !(largest > 0) || !std::isfinite(largest)) return 0;
  return 0.5 * std::pow(10.0, std::floor(std::log10(largest)) - digits + 1);
}

}  // namespace surfcap
