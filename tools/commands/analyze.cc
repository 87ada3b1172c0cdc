// surfcap analyze: the main job, Phase A and Phase B, with the robot's options and the
// configuration file.
#include <cmath>
#include <cstdio>

#include "pipeline/job/analysis_job.h"
#include "pipeline/job/config.h"
#include "pipeline/job/config_json.h"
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
        "setup: UR5, 284.5 mm tool, the part's bottom-face centre at (0, -525, -97) mm");
    AddSurfaceFlags(app_, job_, surface_flags_);
    AddRobotFlags(app_, job_, robot_flags_);
  }
  void BeforeParse(int argc, char** argv) override { ApplyConfigArgument("analyze", argc, argv, job_); }
  int Run(const std::string& command_line) override {
    ApplySurfaceFlags(job_, surface_flags_, app_);
    ApplyRobotFlags(job_, robot_flags_, app_);
    if (robot_flags_.print_config) {
      std::fputs(ConfigJson(job_).c_str(), stdout);
      return kExitOk;
    }
    job_.command_line = command_line;
    PrintResult(RunJob(job_));
    return kExitOk;
  }

 private:
  JobOptions job_ = DefaultAnalyzeJob();
  SurfaceFlags surface_flags_;
  RobotFlags robot_flags_;
};

}  // namespace

std::unique_ptr<Command> MakeAnalyzeCommand() { return std::make_unique<AnalyzeCommand>(); }

}  // namespace surfcap::commands
