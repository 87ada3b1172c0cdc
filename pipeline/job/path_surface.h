// The analysed surface as a tool path uses it: its ok points, their frames and jets, and path points
// put onto the blended surface around them (geometry/paths/blended_frame.h), singly or sampled by a
// chord tolerance (geometry/paths/chord_refinement.h).
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "geometry/analysis/surface_analysis.h"
#include "geometry/paths/blended_frame.h"
#include "geometry/paths/surface_path.h"
#include "kinematics/planning/path_feed.h"
#include "pipeline/job/analysis_job.h"

namespace surfcap {

// A path point's frame blends the jets of the analysed points within this many spacings
// (blended_frame.h; with their quadrics instead, on a 2 mm grid of WP2, 1.5 gave normals within 0.13
// deg of the exact surface at the 95th percentile, 2 spacings 0.24 deg, the nearest point's frame 2.5).
constexpr double kPathBlendRadiusInSpacings = 1.5;

/// The analysed points a path may use: those whose status is ok.
PathSurface OkSurface(const SurfaceAnalysis& analysis);

/// The analysed points' frames, a search over them and their jets, for the path points' blended frames.
struct PathFrames {
  const PathSurface& surface;
  std::vector<SurfaceFrame> frames;  ///< One per PathSurface point.
  NearestSurfacePoint index;
  BlendOptions blend;
  double jet_radius_m;
  NearestSurfacePoint wide;  ///< The search the jets' neighbourhoods come from (cells of jet_radius_m).
  /// Each point's jet, fitted when a path first comes near it (FitJetsNear, before the parallel
  /// loops that read them: the raster angles share them). Mutable: a cache of the const surface.
  mutable std::vector<std::unique_ptr<JetPolynomial>> jets;
  PathFrames(const PathSurface& s, const SurfaceAnalysis& analysis, double radius_m);
  /// Fits the jets of the points within the blend radius of `points` not fitted yet.
  void FitJetsNear(const std::vector<PathPoint>& points) const;
  std::vector<const JetPolynomial*> JetPointers() const;
};

/// The exact surface at points (part frame, m) near the analysed points `nearest` (PathSurface
/// indices): per point the frame of the nearest point on it, or none. Empty: no exact surface.
using ExactSurfaceAt = std::function<std::vector<std::optional<SurfaceFrame>>(
    const std::vector<Eigen::Vector3d>& points_m, const std::vector<int>& nearest)>;

/// A CAD file's faces as the path's exact surface (each point onto the face nearest it, the face of its
/// nearest analysed point tried first, in the parser's child process); empty for other input. Where
/// the child fails (it read the file once already) the points keep the blended surface, with a
/// warning. Keeps references to `part` and `surface`.
ExactSurfaceAt CadFacesOf(const AnalysedPart& part, const PathSurface& surface, const std::string& input);

/// Each path point moved onto the blended surface of the analysed points around it, with its frame
/// there, in the base frame; `points` take the blended positions. With `exact` (a CAD model's faces),
/// then onto the exact surface, with its exact frame, where that lies within the blend radius and
/// within 20 deg of the blended normal (else the blended frame stands).
std::vector<PathPointInBase> PathInBase(std::vector<PathPoint>& points, const PathFrames& frames,
                                        const Eigen::Isometry3d& base_from_part,
                                        const std::vector<double>& feed_m_s,
                                        const ExactSurfaceAt& exact = {});

/// Each point onto the blended surface (as PathInBase puts a path's points there), with its nearest
/// analysed point; none where no analysed point is near.
std::vector<std::optional<PathPoint>> OntoBlendedSurface(const PathFrames& frames,
                                                         const std::vector<Eigen::Vector3d>& points_m);

/// The points on the blended surface, with points inserted where a chord between two strays more than
/// tolerance_m from it.
std::vector<PathPoint> ByChordTolerance(const PathFrames& frames, std::vector<PathPoint> points,
                                        double tolerance_m);

}  // namespace surfcap
