// surfcap analyze: the main job, Phase A and Phase B, with the robot's options and the
// configuration file.
#include <cmath>
#include <cstdio>

#include "pipeline/job/analysis_job.h"
#include "pipeline/job/config.h"
#include "pipeline/job/config_json.h"
#include "pipeline/parallel/mpi_tasks.h"
#include "tools/commands/commands.h"
#include "tools/commands/flags.h"

namespace surfcap::commands {
namespace {

class AnalyzeCommand : public Command {
 public:
  void Register(CLI::App& app) override {
    app_ = app.add_subcommand(
        "analyze",
        "The main job: Phase A, then at every point the robot's surface-constrained kinematics (IK, J_C#,\n"
        "velocity ellipse, capability, feed under the joint speed limits); with no options the paper's\n"
        "setup: UR5, 284.5 mm tool, the part's bottom-face centre at (0, -525, -97) mm\n"
        "Under `mpirun -np N` (Open MPI; add --bind-to none to let each process use all its machine's\n"
        "cores) the points' fits and kinematics are split over the N processes, on one machine or many; rank 0\n"
        "writes the files, byte-identical to one process's. Every process still loads the whole part and\n"
        "builds its search structures, so on one machine threads are faster (the README's figures)");
    AddSurfaceFlags(app_, job_, surface_flags_);
    AddRobotFlags(app_, job_, robot_flags_);
  }
  void BeforeParse(int argc, char** argv) override { ApplyConfigArgument("analyze", argc, argv, job_); }
  int Run(const std::string& command_line) override {
    ApplySurfaceFlags(job_, surface_flags_, app_);
    ApplyRobotFlags(job_, robot_flags_, app_);
    if (robot_flags_.print_config) {
      if (LaunchedRank() == 0) std::fputs(ConfigJson(job_).c_str(), stdout);  // once under mpirun
      return kExitOk;
    }
    job_.command_line = command_line;
    return RunJobOnRanks("analyze", job_);
  }

 private:
  JobOptions job_ = DefaultAnalyzeJob();
  SurfaceFlags surface_flags_;
  RobotFlags robot_flags_;
};

}  // namespace

std::unique_ptr<Command> MakeAnalyzeCommand() { return std::make_unique<AnalyzeCommand>(); }

}  // namespace surfcap::commands
