// surfcap: how fast can a robot move its tool along a workpiece surface, keeping it normal?
//
// One program with subcommands, each in tools/commands/; main only dispatches.
#include <cstdio>
#include <memory>
#include <vector>

#include "pipeline/io/errors.h"
#include "pipeline/io/file_io.h"
#include "pipeline/parallel/mpi_tasks.h"
#include "tools/commands/commands.h"

namespace {

std::string CommandLine(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += std::string(i ? " " : "") + argv[i];
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace surfcap;
  InstallInterruptCleanup();
  CLI::App app{
      "surfcap: at every point of a workpiece surface, how fast can a robot move its tool along the surface\n"
      "while keeping it normal? (Hace, Mathematics 2024, 12(2), 257: surface-constrained manipulability)\n\n"
      "Exit codes: 0 ok, 1 internal error, 2 bad command line, 3 bad input file, 4 bad configuration,\n"
      "5 output not written, 6 a collision on the trajectory (path --program: no program written),\n"
      "130 interrupted.",
      "surfcap"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("surfcap ") + SURFCAP_VERSION_STRING);
  std::vector<std::unique_ptr<commands::Command>> all;
  all.push_back(commands::MakeCurvatureCommand());
  all.push_back(commands::MakeAnalyzeCommand());
  all.push_back(commands::MakeWorkpieceCommand());
  all.push_back(commands::MakeRobotCommand());
  all.push_back(commands::MakeFacesCommand());
  all.push_back(commands::MakePlaceCommand());
  all.push_back(commands::MakePathCommand());
  all.push_back(commands::MakeCurvatureErrorCommand());
  all.push_back(commands::MakeBenchCommand());
  try {
    for (const auto& command : all) command->Register(app);
    for (const auto& command : all) command->BeforeParse(argc, argv);
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      if (LaunchedRank() > 0) return e.get_exit_code() == 0 ? kExitOk : kExitUsage;  // rank 0 says it
      const int rc = app.exit(e);
      return rc == 0 ? kExitOk : kExitUsage;
    }
    for (const auto& command : all) {
      if (!command->app()->parsed()) continue;
      // place, analyze and curvature split their work over mpirun's processes; N copies of another
      // command would write the same files at once.
      const std::string name = command->app()->get_name();
      if (LaunchedWorldSize() > 1 && name != "place" && name != "analyze" && name != "curvature") {
        if (LaunchedRank() == 0)
          std::fprintf(stderr,
                       "surfcap: %s does not use MPI: run it without mpirun (place, analyze and curvature "
                       "do)\n",
                       name.c_str());
        return kExitUsage;
      }
      return command->Run(CommandLine(argc, argv));
    }
    return kExitOk;
  } catch (const SurfcapError& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "surfcap: %s\n", e.what());
    return e.code();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "surfcap: internal error: %s\n", e.what());
    return kExitInternal;
  }
}
