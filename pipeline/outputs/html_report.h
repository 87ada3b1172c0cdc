// NAME_report.html: one self-contained page for a process engineer to read and hand on (pictures
// embedded as PNG data, no script, no network): the input and its checks, the counts per status with
// what each status means, min / median / max of every map, the pictures, the configuration and the
// command line that reproduces the run. Built from the run's summary, so that the two never disagree.
#pragma once

#include <string>
#include <vector>

namespace surfcap {

/// A picture of the run, as the report embeds it.
struct ReportPicture {
  std::string title;  ///< The caption.
  std::string file;   ///< The file it was written to ("" for a picture only the report has).
  std::string png;    ///< PNG bytes.
  bool histogram = false;  ///< A histogram (the report shows them after the maps).
};

/// What a run's reader came for, shown first (e.g. a path's cycle time): a JSON object of figures.
struct ReportLead {
  std::string heading;
  std::string json;  ///< "" for none.
};

struct ReportInputs {
  std::string summary_json;  ///< NAME_summary.json as written.
  std::string config_json;   ///< The run's configuration, as --print-config writes it.
  std::vector<ReportPicture> pictures;
  ReportLead lead;
};

/// The page. Throws std::runtime_error when the summary is not JSON.
std::string HtmlReport(const ReportInputs& in);

/// `bytes` in base64 (RFC 4648, with padding).
std::string Base64(const std::string& bytes);
/// `text` with &, <, >, " escaped for HTML.
std::string HtmlEscape(const std::string& text);

}  // namespace surfcap
