// The main jobs of surfcap, end to end: load a workpiece, analyse its surface (Phase A), optionally
// the robot's surface-constrained kinematics at every point (Phase B), and write the outputs.
//
// Outputs (in the input's frame and unit; positions in PLYs and the CSV's part_* columns):
//   NAME_curvature.ply         coloured by mean curvature H (quality = H in 1/m, coolwarm, symmetric)
//   NAME_gauss.ply             coloured by Gauss curvature K (quality = K in 1/m^2)
//   NAME_surface_ellipses.ply  the surface velocity ellipses: image of the unit circle under S_C
//   NAME_velocity.ply          (robot) coloured by the paper's velocity capability, m/s per rad/s
//   NAME_feed.ply              (robot) coloured by the feed safe in every direction, m/s
//   NAME_velocity_ellipses.ply (robot) the manipulability ellipses of J_C#
//   NAME_verification.ply      (robot) the 8 verification vectors of eq. 68 per ellipse
//   NAME_*.png (svg, pdf)      the curvature, Gauss, velocity and feed maps seen from the approach side
//   NAME_report.html           one self-contained page: checks, statuses, statistics, pictures, configuration
//   NAME_points.csv            one row per input point
//   NAME_summary.json          configuration, counts per status, ranges of every map, stage times
#pragma once

#include <array>
#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/io/load_surface.h"
#include "pipeline/job/job_options.h"
#include "pipeline/job/job_stages.h"
#include "pipeline/outputs/html_report.h"

namespace surfcap {

struct JobResult {
  std::vector<std::string> files;  ///< Written, in order.
  std::vector<std::string> warnings;
  std::array<int, kSurfaceStatusCount> surface_counts{};
  int primitives = 0, primitive_points = 0;  ///< Recognised primitives, and the ok points on them.
  std::array<int, kPointStatusCount> point_counts{};
  int points = 0;
  double seconds_total = 0;
  /// Wall time: load, surface, branches, kinematics, table, encode, total_before_write, write.
  std::map<std::string, double> stage_seconds;
  SurfaceTimings surface_timings;                       ///< Inside the surface stage.
  Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();  ///< The approach used (unit).
  bool approach_auto = false;                           ///< It was found from the part.
};

/// The outputs' common prefix, DIR/NAME (NAME: --name, or the input's file name without extension).
std::string OutputPrefix(const JobOptions& options);
/// NAME: options.name, or the input's file name without its extension ("surface" if that is empty).
std::string OutputName(const JobOptions& options);

/// --approach auto: sets options.surface.approach to the part's dominant outward direction, or throws
/// InputError saying what to give instead.
void FindApproach(const LoadedSurface& loaded, JobOptions& options);

/// Steps 1-2 of a job: the part loaded (with --approach auto resolved into `options`) and Phase A, with
/// their times and warnings in `result`. Runs within the caller's thread limit.
struct AnalysedPart {
  JobOptions options;
  LoadedSurface loaded;
  SurfaceStage surface;
  std::chrono::steady_clock::time_point t_start;
  JobResult result;  ///< So far: load and surface.
  /// The memory plan (--memory); empty without a cap.
  std::optional<MemoryFigures> memory = std::nullopt;
};
AnalysedPart LoadAndAnalyse(const JobOptions& options);

/// The rest of the job (Phase B and every output) on a part already analysed with the same input,
/// unit, CAD and surface options (surfcap place runs Phase A once for its search and this).
/// `first_pictures`: what NAME_report.html shows before the maps (the place and path jobs' own pictures).
JobResult RunJobOnPart(const JobOptions& options, const AnalysedPart& part,
                       const std::vector<ReportPicture>& first_pictures = {}, const ReportLead& lead = {});

/// Runs the job; throws SurfcapError (bad input, bad configuration, I/O) and leaves no output behind
/// when it does.
JobResult RunJob(const JobOptions& options);

}  // namespace surfcap
