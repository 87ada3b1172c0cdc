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
        "the surface velocity ellipses, a per-point table and a summary\n"
        "Under `mpirun -np N` (Open MPI; add --bind-to none to let each process use all its machine's\n"
        "cores) the points' fits are split over the N processes, on one machine or many; rank 0\n"
        "writes the files, byte-identical to one process's. Every process still loads the whole part and\n"
        "builds its search structures, so on one machine threads are faster (the README's figures)");
    AddSurfaceFlags(app_, job_, flags_);
  }
  int Run(const std::string& command_line) override {
    ApplySurfaceFlags(job_, flags_, app_);
    job_.command_line = command_line;
    return RunJobOnRanks("curvature", job_);
  }

 private:
  JobOptions job_;
  SurfaceFlags flags_;
};

}  // namespace

std::unique_ptr<Command> MakeCurvatureCommand() { return std::make_unique<CurvatureCommand>(); }

}  // namespace surfcap::commands
