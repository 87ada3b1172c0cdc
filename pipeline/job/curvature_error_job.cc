#include "pipeline/job/curvature_error_job.h"

#include <cmath>

#include "pipeline/io/errors.h"
#include "pipeline/io/file_io.h"
#include "pipeline/io/input_validation.h"
#include "pipeline/io/ply_reader.h"

namespace surfcap {

CurvatureErrorResult RunCurvatureErrorJob(const CurvatureErrorOptions& options) {
  if (!(options.margin_mm >= 0 && options.margin_mm < 125))
    throw SurfcapError(kExitUsage, "--margin must be in [0, 125) mm");
  if (!std::isfinite(options.quality_scale) || options.quality_scale == 0)
    throw SurfcapError(kExitUsage, "--quality-scale must be finite and not 0");
  const std::string data = ReadWholeFile(options.input);
  if (ValidateInput(options.input, data).format != InputFormat::kPly)
    throw InputError(options.input, "not a PLY file (the per-vertex H is read from its 'quality')");
  const SurfaceSamples mesh = ReadPly(options.input, data, MetresPerUnit(options.unit));
  std::vector<double> H = ReadPlyVertexProperty(options.input, data, "quality");
  for (double& h : H) h *= options.quality_scale;
  const WorkpieceCurvatureError e =
      CompareWithWorkpiece(options.reference, mesh.positions_m, H, options.margin_mm * 1e-3);
  if (e.points == 0)  // a median of nothing would read as a perfect score
    throw InputError(options.input, "no vertex with a value lies on the interior of " +
                                        WorkpieceName(options.reference) +
                                        "'s top: is the file that workpiece, in its own frame, in " +
                                        LengthUnitName(options.unit) + " (--unit)?");
  CurvatureErrorResult result{e, mesh.VertexCount(), {}};
  // The top's interior holds most of a workpiece's vertices (74 % of WP2's block at 10 mm, 92 % at 0.25).
  if (e.points + e.missing < mesh.VertexCount() / 2)
    result.warnings.push_back("only " + std::to_string(e.points + e.missing) + " of the " +
                              std::to_string(mesh.VertexCount()) + " vertices lie on the interior of " +
                              WorkpieceName(options.reference) + "'s top: is it the workpiece the file samples?");
  return result;
}

}  // namespace surfcap
