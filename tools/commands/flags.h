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
  bool no_table = false, no_png = false, no_report = false;
  std::string plot_format;
};
void AddSurfaceFlags(CLI::App* app, JobOptions& job, SurfaceFlags& f);
/// The flags that need converting (units, vectors, names), after parsing.
void ApplySurfaceFlags(JobOptions& job, const SurfaceFlags& f, CLI::App* app);

/// One line of counts per status and the files written (stdout), warnings (stderr).
void PrintResult(const JobResult& r);

/// Runs `job` and prints its result; under `mpirun -np N` (pipeline/parallel/mpi_tasks.h) the points'
/// fits and kinematics are split over the N processes, ranks sharing a machine share its cores, and
/// rank 0 alone prints and writes the files (byte-identical to one process's). `command` names the
/// subcommand in the message that says so. Returns the exit code.
int RunJobOnRanks(const char* command, JobOptions job);

// Robot options of analyze and place (all in the base frame; lengths in mm as robot people give them).
struct RobotFlags {
  std::string model, bottom_centre, translation, rpy, branch, roll_reference;
  std::string urdf, base_link = "base_link", tip_link = "tool0", roll;
  double tool_mm = 0;
  bool print_config = false;
  std::string config;
};
/// --config, --print-config, the robot (--robot, --robot-urdf --base --tip, --tool-mm), the placement
/// (--bottom-centre | --translation, --rotation-rpy), --branch, --roll-reference, --singular-threshold,
/// --velocity-scale.
void AddRobotFlags(CLI::App* app, JobOptions& job, RobotFlags& f);
/// Applies what was given, over the configuration file; throws SurfcapError(kExitUsage).
void ApplyRobotFlags(JobOptions& job, const RobotFlags& f, CLI::App* app);
/// The value of --config, found before parsing so that the flags can override the file.
std::string FindConfigArgument(int argc, char** argv);
/// Before parsing `command`'s flags: its --config file into `job` (the flags then override it).
void ApplyConfigArgument(const std::string& command, int argc, char** argv, JobOptions& job);

}  // namespace surfcap::commands
