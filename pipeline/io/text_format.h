// Fast, locale-independent number formatting for the CSV table and the JSON summary.
#pragma once

#include <charconv>
#include <cmath>
#include <string>

namespace surfcap {

/// Shortest representation that reads back to the same double ("nan"/"inf" never occur for ok
/// points; other rows leave such cells empty).
inline void AppendNumber(std::string& out, double v) {
  if (!std::isfinite(v)) return;
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, r.ptr);
}

inline void AppendNumber(std::string& out, long v) {
  char buffer[24];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  out.append(buffer, r.ptr);
}

/// JSON number (null for non-finite values).
inline std::string JsonNumber(double v) {
  if (!std::isfinite(v)) return "null";
  std::string s;
  AppendNumber(s, v);
  return s;
}

/// A JSON string literal with the necessary escapes.
inline std::string JsonString(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

}  // namespace surfcap
