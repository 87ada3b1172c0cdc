// The faces of a CAD model as surfcap sampled them: what each is and how much of it faces the tool,
// so that a user can pick the faces to analyse (`surfcap faces`, `--faces`).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "geometry/surface/surface_samples.h"

namespace surfcap {

struct CadFaceSummary {
  int index = 0;
  CadSurfaceType type = CadSurfaceType::kOther;
  int points = 0, triangles = 0;
  double area_m2 = 0;                                                          ///< Of its triangles.
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();  ///< Bounding box, m.
  /// Area-weighted outward normal, unit; zero when the normals cancel (a closed face, a full cylinder).
  Eigen::Vector3d mean_normal = Eigen::Vector3d::Zero();
  double facing_share = 0;  ///< Share of its area whose normal is within the cone of the approach.
};

/// One summary per CAD face of `samples` (cad_face and cad_face_types set). `approach` (part frame)
/// and `cone_half_angle_deg` as in SurfaceAnalysisOptions.
std::vector<CadFaceSummary> SummarizeCadFaces(const SurfaceSamples& samples, const Eigen::Vector3d& approach,
                                              double cone_half_angle_deg);

}  // namespace surfcap
