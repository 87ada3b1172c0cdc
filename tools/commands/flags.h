// Flags and values shared by several subcommands, parsed into the job's types with the
// vocabulary's Parse functions (one spelling of every name, shared with the configuration file).
#pragma once

#include <CLI/CLI.hpp>
#include <Eigen/Core>
#include <string>
#include <vector>

#include "pipeline/io/errors.h"
#include "pipeline/job/analysis_job.h"

namespace surfcap::commands {

/// `count` comma-separated finite numbers; throws SurfcapError(kExitUsage) naming `what`.
std::vector<double> ParseList(const std::string& text, size_t count, const std::string& what);
Eigen::Vector3d ParseVector(const std::string& text, const std::string& what);
/// The built-in robot names separated by spaces, for --help.
std::string BuiltInRobotList();

/// parse(text), or SurfcapError(kExitUsage) "FLAG: what parse says".
template <typename Parser>
auto ParseFlag(const std::string& flag, const std::string& text, Parser parse) {
  try {
    return parse(text);
  } catch (const std::invalid_argument& e) {
    throw SurfcapError(kExitUsage, flag + ": " + e.what());
  }
}

/// Options shared by `curvature` and `analyze`. Numeric options write into the job directly (CLI11
/// assigns only what is given, so a configuration file applied before parsing is overridden by
/// flags); the preset is applied by a callback that runs before the options declared after it.
struct SurfaceFlags {
  std::string unit, select, approach, viewpoint;
  double radius = 0, glyph_spacing = 0;
  std::string curvature, faces;
  bool no_table = false, no_png = false;
};
void AddSurfaceFlags(CLI::App* app, JobOptions& job, SurfaceFlags& f);
/// The flags that need converting (units, vectors, names), after parsing.
void ApplySurfaceFlags(JobOptions& job, const SurfaceFlags& f, CLI::App* app);

/// One line of counts per status and the files written (stdout), warnings (stderr).
void PrintResult(const JobResult& r);

}  // namespace surfcap::commands
