// surfcap workpiece: the reference workpieces WP1 and WP2 (geometry/surface/workpiece.h) as binary STL.
#include "geometry/surface/workpiece.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <initializer_list>

#include "pipeline/io/cad_writer.h"
#include "pipeline/io/errors.h"
#include "pipeline/io/file_io.h"
#include "pipeline/io/stl_writer.h"
#include "pipeline/io/streamed_cloud_ply.h"
#include "tools/commands/commands.h"
#include "tools/commands/flags.h"

namespace surfcap::commands {
namespace {

constexpr char kWorkpieceHelp[] = R"(Write the reference workpiece WP1 or WP2 as a binary STL in mm, or as a STEP
solid when the output ends in .step or .stp (its top a B-spline through the grid heights).
Both are 250 x 250 mm blocks, the part frame's origin at the centre of the bottom face, with a
closed-form top z = f(x, y) in mm (geometry/surface/workpiece.h), so that every point has an exact
curvature to compare with:
  WP1  f = 20 + 55 exp(-(x^2 + (y - 50)^2) / (2 * 80^2))
  WP2  f = 5 + 70 (P(3x/125, 3y/125) - Pmin) / (Pmax - Pmin), P MATLAB's peaks)";

class WorkpieceCommand : public Command {
 public:
  void Register(CLI::App& app) override {
    app_ = app.add_subcommand(
        "workpiece",
        kWorkpieceHelp);
    app_->add_option("WORKPIECE", name_, "wp1 (monotone curvature) or wp2 (vivid curvature)")->required();
    app_->add_option("--spacing", spacing_mm_,
                     "Grid spacing of the top surface (of the STEP's interpolated heights), mm")
        ->capture_default_str();
    app_->add_option("-o,--output", output_, "Output file: .stl, or .step / .stp (with --cloud: .ply)")->required();
    app_->add_flag("--open", open_, "Only the top surface (default: a closed solid block)");
    app_->add_flag("--cloud", cloud_,
                   "The top surface's grid as a binary PLY point cloud with its exact normals (x y z nx ny\n"
                   "nz, float, mm; output .ply), written as it is computed: any size without holding it\n"
                   "(--spacing down to 0.01 mm; 0.025 mm gives 10^8 points, a 2.4 GB file)");
  }
  int Run(const std::string&) override {
    const Workpiece w = ParseFlag("WORKPIECE", name_, ParseWorkpiece);
    if (cloud_) return WriteCloud(w);
    WorkpieceMeshOptions options;
    options.spacing_m = spacing_mm_ / 1000.0;
    options.closed = !open_;
    try {
      options.Check();
    } catch (const std::invalid_argument& e) {
      throw SurfcapError(kExitUsage, std::string("--spacing: ") + e.what());
    }
    if (IsStepName(output_)) return WriteStep(w, options);
    if (!HasExtension(output_, {".stl", ".STL"})) {
      throw SurfcapError(kExitUsage, "-o " + output_ +
                                         ": the mesh is written as binary STL (.stl) or STEP (.step, .stp); "
                                         "a .ply is the top grid as a point cloud (add --cloud)");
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
  static bool HasExtension(const std::string& path, std::initializer_list<const char*> extensions) {
    for (const char* ext : extensions) {
      const std::string e = ext;
      if (path.size() > e.size() && path.compare(path.size() - e.size(), e.size(), e) == 0) return true;
    }
    return false;
  }
  static bool IsStepName(const std::string& path) {
    return HasExtension(path, {".step", ".stp", ".STEP", ".STP"});
  }
  // The top grid as a streamed PLY cloud: row-major like the mesh's top (i along x), exact normals.
  int WriteCloud(Workpiece w) {
    if (!(spacing_mm_ >= 0.01 && spacing_mm_ <= 125))
      throw SurfcapError(kExitUsage, "--spacing: a cloud's spacing must be in [0.01, 125] mm");
    if (open_) throw SurfcapError(kExitUsage, "--open: a cloud is the top surface already");
    if (output_.size() < 4 || output_.compare(output_.size() - 4, 4, ".ply") != 0)
      throw SurfcapError(kExitUsage, "--cloud writes a PLY file: give -o NAME.ply");
    const int n = WorkpieceGridSide(spacing_mm_ / 1000.0);
    const std::int64_t count = std::int64_t{n} * n;
    const CloudBlockFill fill = [w, n](std::int64_t first, std::int64_t points, std::vector<float>& out) {
      for (std::int64_t k = 0; k < points; ++k) {
        const std::int64_t index = first + k;
        const double x = WorkpieceGridCoordinate(static_cast<int>(index % n), n);
        const double y = WorkpieceGridCoordinate(static_cast<int>(index / n), n);
        const HeightDerivatives d = WorkpieceHeight(w, x, y);
        const Eigen::Vector3d normal = Eigen::Vector3d(-d.fx, -d.fy, 1).normalized();
        const float values[6] = {float(x * 1e3), float(y * 1e3), float(d.z_m * 1e3),
                                 float(normal.x()), float(normal.y()), float(normal.z())};
        std::copy(values, values + 6, out.begin() + 6 * k);
      }
    };
    OutputSet files(".", "");
    files.Add(output_, StreamedCloudPly(count, "surfcap " + WorkpieceName(w) + " top grid, spacing " +
                                                   std::to_string(spacing_mm_) + " mm, unit mm",
                                        fill));
    files.Commit();
    std::printf("wrote %s: %s top surface, %lld points (%d x %d), binary PLY cloud with exact normals, mm\n",
                output_.c_str(), WorkpieceName(w).c_str(), static_cast<long long>(count), n, n);
    return kExitOk;
  }
  // The workpiece as a CAD model: the top a B-spline through the heights at the grid nodes.
  int WriteStep(Workpiece w, const WorkpieceMeshOptions& options) {
    const WorkpieceHeightGrid grid = MakeWorkpieceHeightGrid(w, options.spacing_m, kWorkpieceStepMarginNodes);
    HeightFieldSolid field;
    field.half_width_m = kWorkpieceHalfWidth_m;
    field.grid_half_width_m = grid.half_width_m;
    field.nodes_per_side = grid.nodes_per_side;
    field.heights_m = grid.heights_m;
    field.closed = options.closed;
    const int n = WorkpieceGridSide(options.spacing_m);
    WriteHeightFieldStep(field, output_);
    std::printf("wrote %s: %s as a STEP %s, top a bicubic B-spline through %d x %d heights\n",
                output_.c_str(), WorkpieceName(w).c_str(), options.closed ? "solid" : "face", n, n);
    return kExitOk;
  }

  std::string name_, output_;
  double spacing_mm_ = 2;
  bool open_ = false, cloud_ = false;
};

}  // namespace

std::unique_ptr<Command> MakeWorkpieceCommand() { return std::make_unique<WorkpieceCommand>(); }

}  // namespace surfcap::commands
