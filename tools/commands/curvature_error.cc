// surfcap curvature-error: a curvature PLY's H against the reference workpiece's exact H.
#include <cstdio>

#include "pipeline/job/curvature_error_job.h"
#include "tools/commands/commands.h"
#include "tools/commands/flags.h"

namespace surfcap::commands {
namespace {

class CurvatureErrorCommand : public Command {
 public:
  void Register(CLI::App& app) override {
    app_ = app.add_subcommand(
        "curvature-error",
        "How far a PLY's per-vertex mean curvature (its 'quality': surfcap's NAME_curvature.ply, MeshLab's\n"
        "Discrete Curvatures output) is from the exact H of the reference workpiece the mesh samples\n"
        "(surfcap workpiece wp1|wp2): median and 95th percentile of |H - H_exact| / max|H_exact| over the\n"
        "vertices of the top's interior. tools/compare_meshlab.sh runs it on both tools' results");
    app_->add_option("INPUT", options_.input, "A PLY with a per-vertex quality")->required();
    app_->add_option("--reference", reference_, "wp1 or wp2: the workpiece the mesh samples")->required();
    app_->add_option("--quality-scale", options_.quality_scale,
                     "H in 1/m = this x quality (default 1: surfcap's files; MeshLab's: -1000, its H is in\n"
                     "1/mm with the opposite sign)");
    app_->add_option("--margin", options_.margin_mm,
                     "Leave out the vertices nearer than this to the top's border, mm")
        ->capture_default_str();
    app_->add_option("--unit", unit_, "Unit of the file's coordinates: mm, m or in")->capture_default_str();
  }
  int Run(const std::string&) override {
    options_.reference = ParseFlag("--reference", reference_, ParseWorkpiece);
    options_.unit = ParseFlag("--unit", unit_, ParseLengthUnit);
    const CurvatureErrorResult result = RunCurvatureErrorJob(options_);
    for (const std::string& w : result.warnings) std::fprintf(stderr, "surfcap curvature-error: warning: %s\n", w.c_str());
    const WorkpieceCurvatureError& e = result.error;
    std::printf("%s: %d interior top vertices compared with %s (%d without a value): |H - H_exact| / "
                "max|H_exact| median %.2e, 95th percentile %.2e (max|H_exact| %.4g 1/m)\n",
                options_.input.c_str(), e.points, reference_.c_str(), e.missing, e.H_median, e.H_p95,
                e.max_abs_H_per_m);
    return kExitOk;
  }

 private:
  CurvatureErrorOptions options_;
  std::string reference_, unit_ = "mm";
};

}  // namespace

std::unique_ptr<Command> MakeCurvatureErrorCommand() { return std::make_unique<CurvatureErrorCommand>(); }

}  // namespace surfcap::commands
