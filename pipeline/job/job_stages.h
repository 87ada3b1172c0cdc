// The stages of a job before its outputs, each with its own result (pipeline/job/analysis_job.cc
// runs them in the order of the data flow in tests/README.md).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "geometry/analysis/curvature_agreement.h"
#include "geometry/surface/parallel_touch_allocator.h"
#include "pipeline/job/job_options.h"
#include "pipeline/outputs/summary.h"

namespace surfcap {

/// Throws SurfcapError(kExitBadConfig) for options that no job can run with.
void CheckJobOptions(const JobOptions& options);

/// The part's bounding box, part frame, m.
struct PartBounds {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
};
PartBounds BoundsOf(const std::vector<Eigen::Vector3d>& positions_m);

/// Phase A, with the warnings of the mesh checks.
struct SurfaceStage {
  SurfaceAnalysis analysis;
  SurfaceTimings timings;
  std::optional<TiledAnalysisStats> tiles;  ///< A cloud analysed in tiles (JobOptions::tile_points).
  std::vector<std::string> warnings;
  /// CAD input analysed on its exact surface: how far the jet fit on the same points is from it.
  std::optional<CurvatureAgreement> jet_vs_exact;
};
/// Throws InputError when no point could be analysed, saying why.
SurfaceStage RunSurfaceStage(const SurfaceSamples& samples, const JobOptions& options);

/// The surface record of an ok point (position, normal, S_v, S_w), moved into the base frame.
SurfacePointInBase InBase(const SurfaceFrame& f, const Eigen::Isometry3d& base_from_part);

/// Placement, branch choice and Phase B at every point.
struct RobotStage {
  Eigen::Isometry3d base_from_part = Eigen::Isometry3d::Identity();
  Branch branch = -1;                           ///< For every point; -1 for best_per_point.
  std::optional<BranchReach> reach;             ///< most_reached: the count that chose the branch.
  ParallelTouchVector<PointKinematics> points;  ///< One per sample, status as reported.
  /// --roll best: each point's feed_min at the fixed roll (NaN where not ok there), for the comparison.
  std::vector<double> fixed_roll_feed_min_m_s;
  std::optional<RollSummary> roll;  ///< --roll best: set by the job once the mesh is at hand.
  std::array<int, kPointStatusCount> status_counts{};
  double branch_seconds = 0, kinematics_seconds = 0;
  std::vector<std::string> warnings;  ///< Most points unreachable: how far the part is from the reach.
};
RobotStage RunRobotStage(const SurfaceAnalysis& analysis, const PartBounds& bounds,
                         const JobOptions& options);

}  // namespace surfcap
