#include "pipeline/io/cam_path.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>

#include "pipeline/io/errors.h"

namespace surfcap {
namespace {

constexpr double kInch_mm = 25.4;

std::string Upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

std::string Extension(const std::string& file) {
  const size_t dot = file.find_last_of('.');
  return dot == std::string::npos ? "" : Upper(file.substr(dot + 1));
}

// The file's lines (1-based numbers kept by position).
std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> lines;
  size_t at = 0;
  while (at <= text.size()) {
    const size_t end = std::min(text.find('\n', at), text.size());
    lines.push_back(text.substr(at, end - at));
    at = end + 1;
  }
  return lines;
}

// Points as the parsers collect them, with the state a cut's start needs.
struct Collector {
  PathCsv out;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // mm
  bool known = false;        // the position is known (a move has set it)
  bool last_added = false;   // the position is the last point added
  bool gap = false;          // a rapid move since the last point
  bool axes = false;         // the file gives tool axes (APT GOTO's i, j, k)
  Eigen::Vector3d axis = Eigen::Vector3d::Constant(NAN);           // the current one (the move's end)
  Eigen::Vector3d position_axis = Eigen::Vector3d::Constant(NAN);  // the one at `position`
  void Add(const Eigen::Vector3d& p, const Eigen::Vector3d& p_axis, double feed_mm_s, int line,
           bool gap_before) {
    if (!gap_before && !out.points.empty() && out.points.back() == p) return;  // no motion
    if (axes) {
      out.tool_axis.resize(out.points.size(), Eigen::Vector3d::Constant(NAN));
      out.tool_axis.push_back(p_axis);
    }
    out.points.push_back(p);
    out.feed_mm_s.push_back(feed_mm_s);
    out.lines.push_back(line);
    out.gap_before.push_back(gap_before);
  }
  // A cutting move from the current position: where the tool got there by a rapid move, that
  // position is the cut's first point (after a link).
  void Cut(const Eigen::Vector3d& to, double feed_mm_s, int line) {
    const bool after_gap = gap && !out.points.empty();
    if (known && !last_added) {
      Add(position, position_axis, feed_mm_s, line, after_gap);
      Add(to, axis, feed_mm_s, line, false);
    } else {
      Add(to, axis, feed_mm_s, line, after_gap);
    }
    gap = false;
    position = to;
    position_axis = axis;
    known = last_added = true;
  }
  void Rapid(const Eigen::Vector3d& to) {
    position = to;
    position_axis = axis;
    known = true;
    last_added = false;
    gap = true;
  }
};

// ---- G-code -----------------------------------------------------------------------------------------

// A block's words: letter -> value (G may repeat), after comments are removed.
struct Block {
  std::vector<double> g;
  std::map<char, double> words;
  bool Has(char c) const { return words.count(c) > 0; }
};

Block ReadBlock(const std::string& file, const std::string& raw, int line) {
  std::string text;
  bool in_comment = false;
  for (char c : raw) {
    if (in_comment) {
      in_comment = c != ')';
    } else if (c == '(') {
      in_comment = true;
    } else if (c == ';') {
      break;
    } else {
      text += c;
    }
  }
  text = Upper(TrimSpaces(text));
  if (!text.empty() && text[0] == '/') text.erase(0, 1);  // block delete: the block runs
  const std::string where = "line " + std::to_string(line) + ": ";
  Block b;
  size_t i = 0;
  while (i < text.size()) {
    const char letter = text[i];
    if (std::isspace(static_cast<unsigned char>(letter))) {
      ++i;
      continue;
    }
    if (letter == '#' || letter == '[' || letter == '<')
      throw InputError(file, where + "variables and expressions (macros) are not supported: '" + TrimSpaces(raw) + "'");
    if (!std::isalpha(static_cast<unsigned char>(letter)))
      throw InputError(file, where + "cannot read '" + TrimSpaces(raw) + "'");
    size_t j = i + 1;
    while (j < text.size() && text[j] == ' ') ++j;
    char* end = nullptr;
    const double value = std::strtod(text.c_str() + j, &end);
    if (end == text.c_str() + j || !std::isfinite(value))
      throw InputError(file, where + "the word " + std::string(1, letter) + " has no number: '" + TrimSpaces(raw) + "'");
    i = static_cast<size_t>(end - text.c_str());
    if (letter == 'G') {
      b.g.push_back(value);
    } else if (!b.words.emplace(letter, value).second) {
      throw InputError(file, where + "the word " + std::string(1, letter) + " appears twice");
    }
  }
  return b;
}

struct GcodeState {
  int motion = -1;  // 0, 1, 2, 3
  int plane = 17;
  bool inch = false, incremental = false;
  double feed_mm_s = 0;
};

// The block's G and M words into the modal state; refuses what would move the tool otherwise.
void ApplyModes(const std::string& file, const Block& b, int line, GcodeState& s) {
  const std::string where = "line " + std::to_string(line) + ": ";
  for (double g : b.g) {
    const int code = static_cast<int>(std::lround(g * 10));  // G54.1 -> 541
    switch (code) {
      case 0: case 10: case 20: case 30: s.motion = code / 10; break;
      case 170: case 180: case 190: s.plane = code / 10; break;
      case 200: s.inch = true; break;
      case 210: s.inch = false; break;
      case 900: s.incremental = false; break;
      case 910: s.incremental = true; break;
      case 40: case 400: case 490: case 800: case 940: case 540: break;  // dwell, cancels, feed/min, G54
      case 410: case 420:
        throw InputError(file, where + "cutter radius compensation (G41/G42) is not supported: give the tool "
                                       "centre path");
      case 430: throw InputError(file, where + "tool length compensation (G43) is not supported");
      default:
        throw InputError(file, where + "G" + std::to_string(code / 10) + (code % 10 ? "." + std::to_string(code % 10) : "") +
                                       " is not supported (G0 G1 G2 G3 G17-G19 G20 G21 G90 G91 G40 G49 G80 G94 G54)");
    }
  }
  for (const auto& [letter, value] : b.words) {
    const int m = static_cast<int>(std::lround(value));
    if (letter == 'M' && (m == 98 || m == 99 || m == 97))
      throw InputError(file, where + "subprogram calls (M" + std::to_string(m) + ") are not supported");
    if (std::string("ABCUVWQ").find(letter) != std::string::npos)
      throw InputError(file, where + "the axis or word " + std::string(1, letter) + " is not supported (3 axes: X Y Z)");
    if (std::string("XYZIJKRFNMSTPOH").find(letter) == std::string::npos)
      throw InputError(file, where + "the word " + std::string(1, letter) + " is not supported");
  }
  if (b.Has('F')) {
    if (!(b.words.at('F') > 0)) throw InputError(file, where + "the feed F must be > 0");
    s.feed_mm_s = b.words.at('F') * (s.inch ? kInch_mm : 1) / 60;
  }
}

// The plane's axes (a, b) and its normal axis c, as indices into x, y, z: G17 (x, y | z), G18 (z, x | y),
// G19 (y, z | x); a positive turn from a to b is a G3 (counter-clockwise) arc.
void PlaneAxes(int plane, int& a, int& b, int& c) {
  if (plane == 17) a = 0, b = 1, c = 2;
  if (plane == 18) a = 2, b = 0, c = 1;
  if (plane == 19) a = 1, b = 2, c = 0;
}

// The arc's centre in the plane, from I J K (relative to the start) or R.
Eigen::Vector2d ArcCentre(const std::string& where, const std::string& file, const Block& blk, const GcodeState& s,
                          const Eigen::Vector2d& from, const Eigen::Vector2d& to, int a, int b) {
  const double unit = s.inch ? kInch_mm : 1;
  const char offset_name[3] = {'I', 'J', 'K'};
  if (blk.Has('R')) {
    const double r = blk.words.at('R') * unit, d = (to - from).norm();
    if (!(d > 0) || d > 2 * std::abs(r) * (1 + 1e-9))
      throw InputError(file, where + "the arc's radius R is too small for its end points (or they coincide)");
    const Eigen::Vector2d u = (to - from) / d, left(-u.y(), u.x());
    const double h = std::sqrt(std::max(0.0, r * r - d * d / 4));
    const bool ccw = s.motion == 3;
    return 0.5 * (from + to) + ((ccw == (r > 0)) ? h : -h) * left;
  }
  if (!blk.Has(offset_name[a]) && !blk.Has(offset_name[b]))
    throw InputError(file, where + "an arc needs its centre: I J K (in its plane) or R");
  const double oa = blk.Has(offset_name[a]) ? blk.words.at(offset_name[a]) * unit : 0;
  const double ob = blk.Has(offset_name[b]) ? blk.words.at(offset_name[b]) * unit : 0;
  return from + Eigen::Vector2d(oa, ob);
}

void Arc(const std::string& file, const Block& blk, int line, const GcodeState& s, const Eigen::Vector3d& to,
         double step_mm, double chord_tolerance_mm, Collector& c) {
  const std::string where = "line " + std::to_string(line) + ": ";
  if (!c.known) throw InputError(file, where + "an arc needs a known start: move there first");
  int a, b, n;
  PlaneAxes(s.plane, a, b, n);
  const Eigen::Vector3d& from = c.position;
  const Eigen::Vector2d f(from[a], from[b]), t(to[a], to[b]);
  const Eigen::Vector2d centre = ArcCentre(where, file, blk, s, f, t, a, b);
  const double r = (f - centre).norm(), r_end = (t - centre).norm();
  if (!(r > 0) || std::abs(r_end - r) > std::max(2e-3, 1e-4 * r))
    throw InputError(file, where + "the arc's end is not on its circle (" + std::to_string(r) + " against " +
                               std::to_string(r_end) + " mm from the centre)");
  const double start = std::atan2(f.y() - centre.y(), f.x() - centre.x());
  double sweep = std::atan2(t.y() - centre.y(), t.x() - centre.x()) - start;
  if (s.motion == 3) {
    while (sweep <= 1e-12) sweep += 2 * M_PI;
  } else {
    while (sweep >= -1e-12) sweep -= 2 * M_PI;
  }
  const double length = std::hypot(std::abs(sweep) * r, to[n] - from[n]);
  // Each piece's chord within the tolerance of the arc: it sags r (1 - cos(sweep / 2)).
  const double chord_sweep =
      chord_tolerance_mm > 0 && chord_tolerance_mm < r ? 2 * std::acos(1 - chord_tolerance_mm / r) : M_PI / 2;
  const int pieces =
      std::max({1, static_cast<int>(std::ceil(length / step_mm)),
                static_cast<int>(std::ceil(std::abs(sweep) / std::min(M_PI / 2, chord_sweep)))});
  for (int k = 1; k <= pieces; ++k) {
    const double w = static_cast<double>(k) / pieces, angle = start + sweep * w;
    Eigen::Vector3d p = to;
    if (k < pieces) {
      p[a] = centre.x() + r * std::cos(angle);
      p[b] = centre.y() + r * std::sin(angle);
      p[n] = from[n] + (to[n] - from[n]) * w;
    }
    c.Cut(p, s.feed_mm_s, line);
  }
}

// ---- APT CL --------------------------------------------------------------------------------------------

// The records of a CL file with their first line: $$ comments removed, $ continuations joined.
std::vector<std::pair<std::string, int>> AptRecords(const std::string& text) {
  std::vector<std::pair<std::string, int>> records;
  std::string pending;
  int first = 0, number = 0;
  for (const std::string& raw : Lines(text)) {
    ++number;
    std::string line = raw;
    const size_t comment = line.find("$$");
    if (comment != std::string::npos) line.erase(comment);
    line = TrimSpaces(line);
    if (line.empty() && pending.empty()) continue;
    if (pending.empty()) first = number;
    const bool continues = !line.empty() && line.back() == '$';
    if (continues) line.pop_back();
    pending += line;
    if (!continues) {
      records.emplace_back(Upper(TrimSpaces(pending)), first);
      pending.clear();
    }
  }
  if (!pending.empty()) records.emplace_back(Upper(TrimSpaces(pending)), first);
  return records;
}

std::optional<double> Number(const std::string& s) {
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

bool IsGcodeFile(const std::string& file) {
  const std::string e = Extension(file);
  return e == "NC" || e == "NGC" || e == "GCODE" || e == "TAP";
}

bool IsAptFile(const std::string& file) {
  const std::string e = Extension(file);
  return e == "CLS" || e == "APT";
}

PathCsv ParseGcode(const std::string& file, const std::string& text, double arc_step_mm,
                   double chord_tolerance_mm) {
  if (!(arc_step_mm > 0)) arc_step_mm = 1;
  Collector c;
  c.out.in_millimetres = true;
  GcodeState s;
  int number = 0;
  for (const std::string& raw : Lines(text)) {
    ++number;
    const std::string trimmed = TrimSpaces(raw);
    if (trimmed.empty() || trimmed[0] == '%') continue;
    const Block b = ReadBlock(file, raw, number);
    ApplyModes(file, b, number, s);
    if (!b.Has('X') && !b.Has('Y') && !b.Has('Z')) {
      if (b.Has('I') || b.Has('J') || b.Has('K') || b.Has('R'))
        throw InputError(file, "line " + std::to_string(number) + ": an arc without its end point (full circles "
                                                                  "need X Y Z of their start)");
      continue;
    }
    if (s.motion < 0)
      throw InputError(file, "line " + std::to_string(number) + ": coordinates without a motion (G0, G1, G2 or G3)");
    const double unit = s.inch ? kInch_mm : 1;
    Eigen::Vector3d to = s.incremental ? c.position : (c.known ? c.position : Eigen::Vector3d::Zero());
    const char axis[3] = {'X', 'Y', 'Z'};
    for (int k = 0; k < 3; ++k) {
      if (b.Has(axis[k])) to[k] = (s.incremental ? to[k] : 0) + b.words.at(axis[k]) * unit;
    }
    if (s.motion == 0) {
      c.Rapid(to);
    } else if (s.motion == 1) {
      c.Cut(to, s.feed_mm_s, number);
    } else {
      Arc(file, b, number, s, to, arc_step_mm, chord_tolerance_mm, c);
    }
  }
  if (c.out.points.empty()) throw InputError(file, "no cutting move (G1, G2 or G3): nothing to follow");
  return c.out;
}

PathCsv ParseAptCl(const std::string& file, const std::string& text) {
  static const std::set<std::string> kSkipped = {
      "PARTNO", "MACHIN", "CUTTER", "TLAXIS", "SPINDL", "COOLNT", "LOADTL", "MULTAX", "PPRINT", "INTOL", "OUTTOL",
      "TOLER",  "FINI",   "END",    "CLRSRF", "SELCTL", "TOOLNO", "TLDATA", "DISPLY", "PAINT",  "REMARK", "OPSKIP",
      "NOPS",   "STOP",   "OPSTOP", "TPRINT", "INSERT", "SET",    "TOOL PATH", "CYCLE/OFF"};
  Collector c;
  c.out.in_millimetres = true;
  double unit = 1, feed_mm_s = 0;
  bool rapid = false;
  for (const auto& [record, line] : AptRecords(text)) {
    const std::string where = "line " + std::to_string(line) + ": ";
    const size_t slash = record.find('/');
    const std::string word = TrimSpaces(record.substr(0, slash));
    const std::vector<std::string> args =
        slash == std::string::npos ? std::vector<std::string>{} : SplitOnCommas(record.substr(slash + 1));
    if (word == "GOTO" || word == "FROM") {
      if (args.size() != 3 && args.size() != 6)
        throw InputError(file, where + word + " needs x, y, z (and optionally i, j, k): '" + record + "'");
      Eigen::Vector3d p;
      for (int k = 0; k < 3; ++k) {
        const std::optional<double> v = Number(args[k]);
        if (!v) throw InputError(file, where + "'" + args[k] + "' is not a number");
        p[k] = *v * unit;
      }
      if (args.size() == 6) {  // the tool axis (it holds until the next GOTO that gives one)
        Eigen::Vector3d axis;
        for (int k = 0; k < 3; ++k) {
          const std::optional<double> v = Number(args[3 + k]);
          if (!v) throw InputError(file, where + "'" + args[3 + k] + "' is not a number");
          axis[k] = *v;
        }
        if (!(axis.norm() > 1e-9))
          throw InputError(file, where + "the tool axis i, j, k is zero: '" + record + "'");
        c.axes = true;
        c.axis = axis.normalized();
      }
      if (word == "FROM" || rapid) {
        c.Rapid(p);
      } else {
        c.Cut(p, feed_mm_s, line);
      }
      rapid = false;
    } else if (word == "RAPID") {
      rapid = true;
    } else if (word == "FEDRAT") {
      std::optional<double> f;
      bool per_inch = unit != 1;
      for (const std::string& a : args) {
        if (a == "IPM") per_inch = true;
        if (a == "MMPM") per_inch = false;
        if (Number(a)) f = Number(a);
      }
      if (!f || !(*f > 0)) throw InputError(file, where + "FEDRAT needs a feed > 0 (per minute): '" + record + "'");
      feed_mm_s = *f * (per_inch ? kInch_mm : 1) / 60;
    } else if (word == "UNITS") {
      if (args.empty() || (args[0] != "MM" && args[0] != "INCHES"))
        throw InputError(file, where + "UNITS must be MM or INCHES: '" + record + "'");
      unit = args[0] == "MM" ? 1 : kInch_mm;
    } else if (!kSkipped.count(word) && !kSkipped.count(record)) {
      throw InputError(file, where + "the record " + word + " is not supported (GOTO, FROM, RAPID, FEDRAT, UNITS; "
                                     "arcs as GOTO points)");
    }
  }
  if (c.out.points.empty()) throw InputError(file, "no GOTO: nothing to follow");
  return c.out;
}

}  // namespace surfcap
