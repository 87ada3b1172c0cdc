#include "pipeline/io/path_csv.h"

#include <cmath>
#include <cstdlib>

#include "pipeline/io/errors.h"

namespace surfcap {
std::string TrimSpaces(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<std::string> SplitOnCommas(const std::string& line) {
  std::vector<std::string> fields;
  size_t start = 0;
  for (size_t comma = line.find(','); ; comma = line.find(',', start)) {
    fields.push_back(TrimSpaces(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return fields;
}

PathCsv ParsePathCsv(const std::string& file, const std::string& text) {
  PathCsv csv;
  int column[4] = {-1, -1, -1, -1};  // x, y, z, feed_mm_s
  const char* names[4] = {"x", "y", "z", "feed_mm_s"};
  bool header = false;
  int line_number = 0;
  size_t at = 0;
  while (at <= text.size()) {
    const size_t end = std::min(text.find('\n', at), text.size());
    const std::string line = TrimSpaces(text.substr(at, end - at));
    at = end + 1;
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    const std::string where = "line " + std::to_string(line_number) + ": ";
    const std::vector<std::string> fields = SplitOnCommas(line);
    if (!header) {
      for (size_t i = 0; i < fields.size(); ++i) {
        for (int k = 0; k < 4; ++k) {
          if (fields[i] == names[k]) column[k] = static_cast<int>(i);
        }
      }
      for (int k = 0; k < 3; ++k) {
        if (column[k] < 0) {
          throw InputError(file, where + "the header must name the columns x, y and z (and optionally feed_mm_s); "
                                 "got '" + line + "'");
        }
      }
      header = true;
      continue;
    }
    double value[4] = {0, 0, 0, 0};
    for (int k = 0; k < 4; ++k) {
      if (column[k] < 0) continue;
      if (column[k] >= static_cast<int>(fields.size()))
        throw InputError(file, where + "no value in column " + names[k]);
      const std::string& f = fields[column[k]];
      char* stop = nullptr;
      value[k] = std::strtod(f.c_str(), &stop);
      if (f.empty() || *stop != '\0' || !std::isfinite(value[k]))
        throw InputError(file, where + names[k] + " is '" + f + "', not a finite number");
    }
    if (column[3] >= 0 && value[3] < 0) throw InputError(file, where + "feed_mm_s must be >= 0");
    csv.points.emplace_back(value[0], value[1], value[2]);
    if (column[3] >= 0) csv.feed_mm_s.push_back(value[3]);
    csv.lines.push_back(line_number);
  }
  if (csv.points.empty())
    throw InputError(file, header ? "the path has no points (only a header)" : "empty: expected a header x,y,z and rows");
  return csv;
}

}  // namespace surfcap
