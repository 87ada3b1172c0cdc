#include "pipeline/outputs/html_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "geometry/analysis/surface_analysis.h"
#include "kinematics/method/surface_point_kinematics.h"

#ifndef SURFCAP_VERSION
#define SURFCAP_VERSION "dev"
#endif

namespace surfcap {

using Json = nlohmann::ordered_json;

std::string Base64(const std::string& bytes) {
  static const char* kDigits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (size_t i = 0; i < bytes.size(); i += 3) {
    const size_t n = std::min<size_t>(3, bytes.size() - i);
    unsigned v = 0;
    for (size_t k = 0; k < 3; ++k) v = v << 8 | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0);
    for (size_t k = 0; k < 4; ++k) out += k <= n ? kDigits[(v >> (18 - 6 * k)) & 63] : '=';
  }
  return out;
}

std::string HtmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

namespace {

std::string Number(double v) {
  char text[32];
  if (v == std::floor(v) && std::abs(v) < 1e15) {
    std::snprintf(text, sizeof text, "%.0f", v);  // counts as they are
  } else {
    std::snprintf(text, sizeof text, "%.4g", v);
  }
  return text;
}

// A summary value as a table cell: numbers short, strings as they are, the rest as compact JSON.
std::string Cell(const Json& v) {
  if (v.is_number()) return Number(v.get<double>());
  if (v.is_string()) return HtmlEscape(v.get<std::string>());
  if (v.is_array() && v.size() <= 16 && std::all_of(v.begin(), v.end(), [](const Json& e) { return e.is_number(); })) {
    std::string s;
    for (const Json& e : v) s += (s.empty() ? "" : ", ") + Number(e.get<double>());
    return "[" + s + "]";
  }
  return "<code>" + HtmlEscape(v.dump()) + "</code>";
}

// Every member of an object as a two-column table.
std::string KeyValueTable(const Json& object) {
  std::string html = "<table class=kv>\n";
  for (const auto& [key, value] : object.items())
    html += "<tr><th>" + HtmlEscape(key) + "</th><td>" + Cell(value) + "</td></tr>\n";
  return html + "</table>\n";
}

// Status counts with each status's meaning, from the statuses' names.
template <typename Status, int kCount>
std::string StatusTable(const Json& counts, const char* (*name)(Status), const char* (*meaning)(Status)) {
  long total = 0;
  for (const auto& item : counts.items()) total += item.value().template get<long>();
  std::string html = "<table><tr><th>status</th><th>points</th><th>share</th><th>meaning</th></tr>\n";
  for (int i = 0; i < kCount; ++i) {
    const Status s = static_cast<Status>(i);
    if (!counts.contains(name(s))) continue;
    const long n = counts[name(s)].template get<long>();
    char share[32];
    std::snprintf(share, sizeof share, "%.1f&nbsp;%%", total > 0 ? 100.0 * n / total : 0.0);
    html += std::string("<tr") + (n > 0 && i > 0 ? " class=flag" : "") + "><td>" + name(s) + "</td><td>" +
            std::to_string(n) + "</td><td>" + share + "</td><td>" + HtmlEscape(meaning(s)) + "</td></tr>\n";
  }
  return html + "</table>\n";
}

struct MapName {
  const char* key;
  const char* what;
  const char* unit;
};
constexpr MapName kMapNames[] = {
    {"H_per_m", "mean curvature H", "1/m"},
    {"K_per_m2", "Gauss curvature K", "1/m&sup2;"},
    {"k1_per_m", "principal curvature k1", "1/m"},
    {"k2_per_m", "principal curvature k2", "1/m"},
    {"capability_m_s", "velocity capability (mean semi-axis of the J_C# ellipse, paper Fig. 10)", "m/s per rad/s"},
    {"minor_m_s", "minor semi-axis of the J_C# ellipse", "m/s per rad/s"},
    {"major_m_s", "major semi-axis of the J_C# ellipse", "m/s per rad/s"},
    {"feed_min_m_s", "feed safe in every tangent direction under the joint speed limits", "m/s"},
    {"feed_max_m_s", "feed in the best tangent direction under the joint speed limits", "m/s"},
    {"sigma_min_J", "smallest singular value of the Jacobian", "-"},
};

// min / median / max of every map in `maps` (summary.surface_maps, summary.robot_maps).
std::string MapRows(const Json& maps) {
  std::string html;
  for (const auto& [key, stats] : maps.items()) {
    if (!stats.is_object() || !stats.contains("median")) continue;
    std::string what = HtmlEscape(key), unit;
    for (const MapName& m : kMapNames) {
      if (key == m.key) what = m.what, unit = m.unit;
    }
    html += "<tr><td>" + what + "</td><td>" + unit + "</td><td>" + Cell(stats["count"]) + "</td><td>" +
            Cell(stats["min"]) + "</td><td>" + Cell(stats["median"]) + "</td><td>" + Cell(stats["max"]) +
            "</td></tr>\n";
  }
  return html;
}

constexpr const char* kStyle = R"(<style>
body { font-family: "DejaVu Sans", Arial, sans-serif; margin: 2em auto; max-width: 1100px; color: #222; }
h1 { font-size: 1.6em; } h2 { font-size: 1.25em; border-bottom: 1px solid #ccc; margin-top: 1.8em; }
table { border-collapse: collapse; margin: 0.5em 0; } td, th { border: 1px solid #ccc; padding: 3px 8px;
text-align: left; vertical-align: top; } th { background: #f3f3f3; } table.kv th { width: 16em; }
tr.flag td { background: #fff4e0; } figure { margin: 1em 0; } img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #555; } pre { background: #f6f6f6; padding: 0.6em; overflow-x: auto;
white-space: pre-wrap; word-break: break-all; } .warn { color: #8a4b00; }
</style>
)";

std::string Warnings(const Json& summary) {
  if (!summary.contains("warnings") || summary["warnings"].empty()) return "<p>No warnings.</p>\n";
  std::string html = "<ul class=warn>\n";
  for (const Json& w : summary["warnings"]) html += "<li>" + HtmlEscape(w.get<std::string>()) + "</li>\n";
  return html + "</ul>\n";
}

std::string Pictures(const std::vector<ReportPicture>& pictures) {
  if (pictures.empty()) return "<p>No pictures (the run had --no-png).</p>\n";
  std::string html;
  for (const ReportPicture& p : pictures) {
    html += "<figure><img alt=\"" + HtmlEscape(p.title) + "\" src=\"data:image/png;base64," + Base64(p.png) +
            "\"><figcaption>" + HtmlEscape(p.title) +
            (p.file.empty() ? "" : " (<code>" + HtmlEscape(p.file) + "</code>)") + "</figcaption></figure>\n";
  }
  return html;
}

// `v` without the wall-clock timings and the measured memory peaks, at any depth: the report says what was
// computed, and the same run writes the same report.
void DropTimings(Json& v) {
  if (v.is_object()) {
    for (const char* key :
         {"seconds", "points_per_second", "table_mb_per_s", "peak_memory_gb", "reader_peak_memory_gb"})
      v.erase(key);
  }
  if (v.is_structured()) {
    for (Json& element : v) DropTimings(element);
  }
}

}  // namespace

std::string HtmlReport(const ReportInputs& in) {
  Json s;
  try {
    s = Json::parse(in.summary_json);
  } catch (const std::exception& e) {
    throw std::runtime_error(std::string("report: the summary is not JSON: ") + e.what());
  }
  DropTimings(s);
  const Json input = s.value("input", Json::object());
  const std::string file = input.value("file", std::string("?"));
  std::string html = "<!DOCTYPE html>\n<html lang=en>\n<head>\n<meta charset=utf-8>\n<title>surfcap report: " +
                     HtmlEscape(file) + "</title>\n" + kStyle + "</head>\n<body>\n";
  html += "<h1>surfcap report: " + HtmlEscape(file) + "</h1>\n<p>Written by surfcap " SURFCAP_VERSION
          ". Positions are in the input's unit, everything else in SI units (m, m/s, rad).</p>\n";
  if (!in.lead.json.empty()) html += "<h2>" + HtmlEscape(in.lead.heading) + "</h2>\n" + KeyValueTable(Json::parse(in.lead.json));
  html += "<h2>Input and its checks</h2>\n" + KeyValueTable(input);
  html += "<h3>Warnings</h3>\n" + Warnings(s);
  html += "<h2>Points per status</h2>\n<h3>Surface (Phase A)</h3>\n";
  if (s.contains("surface_status_counts")) {
    html += StatusTable<SurfaceStatus, kSurfaceStatusCount>(s["surface_status_counts"], SurfaceStatusName,
                                                           SurfaceStatusMeaning);
  }
  if (s.contains("status_counts")) {
    html += "<h3>Robot (Phase B)</h3>\n" +
            StatusTable<PointStatus, kPointStatusCount>(s["status_counts"], PointStatusName, PointStatusMeaning);
  }
  html += "<h2>Maps</h2>\n<p>Over the points whose status is ok.</p>\n<table><tr><th>quantity</th><th>unit</th>"
          "<th>points</th><th>min</th><th>median</th><th>max</th></tr>\n";
  if (s.contains("surface_maps")) html += MapRows(s["surface_maps"]);
  if (s.contains("robot_maps")) html += MapRows(s["robot_maps"]);
  html += "</table>\n";
  html += "<h2>Pictures</h2>\n" + Pictures(in.pictures);
  if (s.contains("robot")) html += "<h2>Robot and placement</h2>\n" + KeyValueTable(s["robot"]);
  html += "<h2>Configuration</h2>\n<p>The run's settings as a configuration file (<code>--config FILE</code> "
          "takes it as is):</p>\n<pre>" + HtmlEscape(in.config_json) + "</pre>\n";
  html += "<h2>Reproduce this run</h2>\n<pre>" + HtmlEscape(s.value("command_line", std::string())) + "</pre>\n";
  if (s.contains("files")) {
    html += "<h2>Files written</h2>\n<ul>\n";
    for (const Json& f : s["files"]) html += "<li><code>" + HtmlEscape(f.get<std::string>()) + "</code></li>\n";
    html += "</ul>\n";
  }
  html += "<details><summary>The whole summary (NAME_summary.json, without the timings)</summary>\n<pre>" +
          HtmlEscape(s.dump(2)) + "</pre></details>\n</body>\n</html>\n";
  return html;
}

}  // namespace surfcap
