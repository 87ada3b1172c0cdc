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
//   NAME_*.png                 top views of the curvature, velocity and feed maps with colour bars
//   NAME_points.csv            one row per input point
//   NAME_summary.json          configuration, counts per status, ranges of every map, stage times
#pragma once

#include <map>
#include <string>
#include <vector>

#include "geometry/surface_analysis.h"
#include "kinematics/robot_model.h"
#include "kinematics/surface_point_kinematics.h"
#include "pipeline/load_surface.h"

namespace surfcap {

struct GlyphOptions {
  double spacing_m = 0;  ///< Distance between glyphs; 0 = auto (1/20 of the part's largest extent).
  double surface_scale =
      0;  ///< Surface ellipse: metres per 1/m of curvature; 0 = auto (90th percentile glyph = 0.45 spacing).
  double velocity_scale = 0;     ///< Velocity ellipse: metres per (m/s per rad/s); 0 = auto. The paper: 0.05.
  double width_fraction = 0.04;  ///< Ribbon width as a fraction of the glyph spacing.
  void Check() const;
};

/// Where the robot is and how it works the part (Phase B).
struct RobotJobOptions {
  bool enabled = false;
  RobotModel robot;  ///< Default: UR5 with the paper's 284.5 mm tool.
  /// base_from_part: by default the bottom-face centre of the part's bounding box at
  /// bottom_centre_in_base_m (the paper: (0, -525, -97) mm) with the part's axes parallel to the base's.
  bool place_by_bottom_centre = true;
  Eigen::Vector3d bottom_centre_in_base_m = Eigen::Vector3d(0, -0.525, -0.097);
  Eigen::Matrix3d base_from_part_rotation = Eigen::Matrix3d::Identity();
  Eigen::Isometry3d base_from_part = Eigen::Isometry3d::Identity();  ///< Used when !place_by_bottom_centre.
  enum class BranchPolicy { kMostReached, kNamed, kBestPerPoint } branch_policy = BranchPolicy::kMostReached;
  Branch named_branch = 0;
  /// most_reached counts the points each branch reaches on every analysable point (0, the default:
  /// exact), or on a uniform random sample of this many (fixed seed: the same sample every run). The
  /// count costs 8 IK solutions per point (~2 us, about as much as the rest of Phase B); a sample
  /// picks the full count's branch unless two branches reach nearly the same share of the surface.
  /// (An even stride was tried and aliased with grid-ordered meshes: on a 1001 x 1001 WP2 it missed
  /// the 4.4 % that left-up-noflip cannot reach.)
  int branch_sample_points = 0;
  PointKinematicsOptions point;  ///< Roll reference (base axes) and singularity threshold.
};

struct JobOptions {
  std::string input;
  std::string output_dir = "surfcap-out";
  std::string name;  ///< Output prefix; default: the input's file name without extension.
  LengthUnit unit = LengthUnit::kMillimetre;
  SurfaceAnalysisOptions surface;
  GlyphOptions glyphs;
  RobotJobOptions robot;
  bool write_table = true;   ///< NAME_points.csv
  bool write_png = true;     ///< NAME_curvature.png, NAME_velocity.png, NAME_feed.png (top views)
  bool quiet = false;        ///< No progress on stderr.
  std::string command_line;  ///< Recorded in the summary.
};

struct JobResult {
  std::vector<std::string> files;  ///< Written, in order.
  std::vector<std::string> warnings;
  std::array<int, kSurfaceStatusCount> surface_counts{};
  std::array<int, kPointStatusCount> point_counts{};
  int points = 0;
  double seconds_total = 0;
  std::map<std::string, double> stage_seconds;  ///< Wall time: load, surface, kinematics, encode, write.
  double neighbourhood_share = 0;  ///< Of the surface stage's per-point CPU time, the part in neighbourhoods.
  double surface_setup_s = 0;      ///< Of the surface stage, the wall time building sheets and kd-tree.
};

/// Runs the job; throws SurfcapError (bad input, bad configuration, I/O) and leaves no output behind
/// when it does.
JobResult RunJob(const JobOptions& options);

}  // namespace surfcap
