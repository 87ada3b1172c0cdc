// surfcap curvature: Phase A only.
#include "pipeline/job/analysis_job.h"
#include "tools/commands/commands.h"
#include "tools/commands/flags.h"

namespace surfcap::commands {
namespace {

class CurvatureCommand : public Command {
 public:
  void Register(CLI::App& app) override {
    app_ = app.add_subcommand(
        "curvature",
        "Phase A: fit every point with CGAL's jet fitting; write the mesh coloured by mean curvature,\n"
        "the surface velocity ellipses, a per-point table and a summary");
    AddSurfaceFlags(app_, job_, flags_);
  }
  int Run(const std::string& command_line) override {
    ApplySurfaceFlags(job_, flags_, app_);
    job_.command_line = command_line;
    PrintResult(RunJob(job_));
    return kExitOk;
  }

 private:
  JobOptions job_;
  SurfaceFlags flags_;
};

}  // namespace

std::unique_ptr<Command> MakeCurvatureCommand() { return std::make_unique<CurvatureCommand>(); }

}  // namespace surfcap::commands
