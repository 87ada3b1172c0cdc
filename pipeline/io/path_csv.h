// A tool path as a CSV file: a header line naming the columns (x, y, z required, in the part frame and
// the input's unit; feed_mm_s optional, the commanded feed), then one row per point. Blank lines and
// lines starting with '#' are skipped. Commas separate the fields; spaces around them are allowed.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace surfcap {

struct PathCsv {
  std::vector<Eigen::Vector3d> points;  ///< As in the file (its unit).
  std::vector<double> feed_mm_s;        ///< Per point, when the file has the column; else empty.
  std::vector<int> lines;               ///< The file's line number of each point (1-based).
  std::vector<char> gap_before;         ///< Per point: a link (rapid move) before it; empty: none.
  bool in_millimetres = false;          ///< The file's own unit is known (CAM files): points in mm.
  /// APT CL data's tool axis (GOTO's i, j, k, unit, part frame) per point; empty where the file gives
  /// none, NaN before the first.
  std::vector<Eigen::Vector3d> tool_axis;
};

/// `s` without leading and trailing spaces, tabs and carriage returns.
std::string TrimSpaces(const std::string& s);
/// The comma-separated fields of `line`, each trimmed.
std::vector<std::string> SplitOnCommas(const std::string& line);

/// Throws SurfcapError(kExitBadInput) "FILE: line N: ..." for a missing column, a field that is not a
/// finite number, a row with too few fields, a negative feed or a file without points.
PathCsv ParsePathCsv(const std::string& file, const std::string& text);

}  // namespace surfcap
