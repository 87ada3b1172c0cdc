// surfcap curvature-error: how far a PLY's per-vertex H (its `quality`: surfcap's NAME_curvature.ply,
// MeshLab's Discrete Curvatures output) is from the exact H of the reference workpiece it samples
// (geometry/analysis/curvature_agreement.h CompareWithWorkpiece); tools/compare_meshlab.sh uses it.
#pragma once

#include <string>
#include <vector>

#include "geometry/analysis/curvature_agreement.h"
#include "pipeline/io/load_surface.h"

namespace surfcap {

struct CurvatureErrorOptions {
  std::string input;                             ///< A PLY with a per-vertex `quality`.
  Workpiece reference = Workpiece::kWp2;         ///< The workpiece the mesh samples (part frame).
  LengthUnit unit = LengthUnit::kMillimetre;     ///< Of the file's coordinates.
  /// H in 1/m = quality_scale x quality: 1 for surfcap's files; -1000 for MeshLab's (1/mm, and its H
  /// has the opposite sign).
  double quality_scale = 1;
  double margin_mm = 5;  ///< Vertices nearer than this to the top's border are left out.
};

struct CurvatureErrorResult {
  WorkpieceCurvatureError error;
  int vertices = 0;                   ///< In the file.
  std::vector<std::string> warnings;  ///< E.g. few of the vertices on the reference's top.
};

/// Throws SurfcapError: kExitBadInput for a file that is not a PLY with `quality` or has no valued vertex
/// on the reference's top interior, kExitUsage for a bad margin or scale.
CurvatureErrorResult RunCurvatureErrorJob(const CurvatureErrorOptions& options);

}  // namespace surfcap
