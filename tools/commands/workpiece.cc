// surfcap workpiece: the reference workpieces WP1 and WP2 (DESIGN.md) as binary STL.
#include "geometry/workpiece.h"

#include <cstdio>

#include "pipeline/io/errors.h"
#include "pipeline/io/file_io.h"
#include "pipeline/io/stl_writer.h"
#include "tools/commands/commands.h"
#include "tools/commands/flags.h"

namespace surfcap::commands {
namespace {

class WorkpieceCommand : public Command {
 public:
  void Register(CLI::App& app) override {
    app_ = app.add_subcommand("workpiece",
                              "Write the reference workpiece WP1 or WP2 (DESIGN.md) as a binary STL in mm");
    app_->add_option("WORKPIECE", name_, "wp1 (monotone curvature) or wp2 (vivid curvature)")->required();
    app_->add_option("--spacing", spacing_mm_, "Grid spacing of the top surface, mm")->capture_default_str();
    app_->add_option("-o,--output", output_, "Output .stl file")->required();
    app_->add_flag("--open", open_, "Only the top surface (default: a closed solid block)");
  }
  int Run(const std::string&) override {
    const Workpiece w = ParseFlag("WORKPIECE", name_, ParseWorkpiece);
    WorkpieceMeshOptions options;
    options.spacing_m = spacing_mm_ / 1000.0;
    options.closed = !open_;
    try {
      options.Check();
    } catch (const std::invalid_argument& e) {
      throw SurfcapError(kExitUsage, std::string("--spacing: ") + e.what());
    }
    const SurfaceSamples mesh = MakeWorkpieceMesh(w, options);
    const std::string header =
        "surfcap " + WorkpieceName(w) + " spacing " + std::to_string(spacing_mm_) + " mm";
    AtomicWriteFile(output_, EncodeBinaryStl(mesh, 1e-3, header));
    const int side = WorkpieceGridSide(options.spacing_m);
    std::printf("wrote %s: %s, %d vertices, %zu triangles, top grid %d x %d\n", output_.c_str(),
                WorkpieceName(w).c_str(), mesh.VertexCount(), mesh.faces.size(), side, side);
    return kExitOk;
  }

 private:
  std::string name_, output_;
  double spacing_mm_ = 2;
  bool open_ = false;
};

}  // namespace

std::unique_ptr<Command> MakeWorkpieceCommand() { return std::make_unique<WorkpieceCommand>(); }

}  // namespace surfcap::commands
