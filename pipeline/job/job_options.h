// What a surfcap job does: its input, the surface analysis, the robot and its placement, the outputs.
// Filled from the command line and the configuration file (pipeline/job/config.h).
#pragma once

#include <string>

#include "geometry/analysis/surface_analysis.h"
#include "geometry/surface/item_share.h"
#include "kinematics/arms/robot_model.h"
#include "kinematics/method/surface_point_kinematics.h"
#include "kinematics/placement/part_placement.h"
#include "kinematics/planning/best_tool_roll.h"
#include "kinematics/planning/branch_choice.h"
#include "pipeline/io/load_surface.h"
#include "pipeline/outputs/figure.h"
#include "pipeline/outputs/glyphs.h"

namespace surfcap {

/// Where the robot is and how it works the part (Phase B).
struct RobotJobOptions {
  bool enabled = false;
  RobotModel robot;  ///< Default: UR5 with the paper's 284.5 mm tool.
  /// base_from_part; by default the paper's: the part's bottom-face centre at (0, -525, -97) mm, its
  /// axes parallel to the base's.
  PartPlacement placement = BottomCentrePlacement{};
  BranchSetting branch;  ///< Default: most_reached.
  /// most_reached counts the points each branch reaches on every analysable point (0, the default:
  /// exact), or on a uniform random sample of this many (fixed seed: the same sample every run). The
  /// count costs 8 IK solutions per point (~1 us, about half the rest of Phase B); a sample
  /// picks the full count's branch unless two branches reach nearly the same share of the surface.
  /// (An even stride was tried and aliased with grid-ordered meshes: on a 1001 x 1001 WP2 it missed
  /// the 4.4 % that left-up-noflip cannot reach.)
  int branch_sample_points = 0;
  PointKinematicsOptions point;  ///< Roll reference (base axes), tool roll and singularity threshold.
  /// --roll best: at each point the tool roll that maximises feed_min (kinematics/planning/best_tool_roll.h)
  /// instead of point.tool_roll_rad.
  bool best_roll = false;
  BestRollOptions roll;
  /// robot.collision_radii_m: the radii of the arm's collision capsules, m (kinematics/collision/
  /// arm_capsules.h; `surfcap robot --list` names them); empty: the built-in arm's own.
  std::vector<double> collision_radii_m;
  /// Where `robot` was read from when it came from a URDF (path empty otherwise), so that
  /// --print-config can say so.
  struct UrdfSource {
    std::string path, base_link, tip_link;
    /// Its collision capsules' radii from its <collision> primitives (pipeline/io/urdf_collision.h),
    /// or none and why.
    std::vector<double> collision_radii_m;
    std::string collision_note;
  } urdf;
};

struct JobOptions {
  std::string input;
  std::string output_dir = "surfcap-out";
  std::string name;  ///< Output prefix; default: the input's file name without extension.
  LengthUnit unit = LengthUnit::kMillimetre;  ///< Of mesh and cloud files (CAD files carry their own).
  CadMeshOptions cad;                         ///< How a CAD model becomes points.
  SurfaceAnalysisOptions surface;
  /// --approach auto: after loading, surface.approach becomes the part's dominant outward direction
  /// (geometry/paths/approach_direction.h).
  bool approach_auto = false;
  GlyphOptions glyphs;
  RobotJobOptions robot;
  bool write_table = true;   ///< NAME_points.csv
  bool write_png = true;     ///< The map pictures NAME_curvature, NAME_gauss, NAME_velocity, NAME_feed (top views)
  PlotFormat plot_format = PlotFormat::kPng;  ///< Of the map pictures: png, svg or pdf.
  bool write_report = true;  ///< NAME_report.html (its pictures are PNGs, whatever plot_format)
  bool quiet = false;        ///< No progress on stderr.
  std::string command_line;  ///< Recorded in the summary.
  /// Under mpirun (pipeline/parallel/mpi_tasks.h): Phase A's and Phase B's per-point loops split between
  /// the processes, each computing its block of the points (empty: this process computes them all).
  /// The results do not depend on it.
  ItemShare share;
  /// > 0: a point cloud's Phase A runs in tiles of about this many points, each with a halo of the points
  /// around it (geometry/analysis/tiled_analysis.h): the same results, bit for bit, with the search
  /// structures of one tile at a time. 0: the whole cloud at once. Meshes are analysed whole.
  long long tile_points = 0;
  /// > 0: keep the peak memory under this many GB (10^9 bytes) where the job can
  /// (pipeline/job/memory_budget.h): the whole run if it fits, else a cloud in the largest tiles that
  /// do. A run that cannot fit goes on, warned, and the summary's "tiles" record says so. 0: no cap.
  double memory_gb = 0;
  /// Writes the outputs. Under mpirun only rank 0 does; the others stop after Phase B (their results
  /// are rank 0's too).
  bool write_outputs = true;
};

/// The default job of `surfcap analyze`: the paper's UR5, 284.5 mm tool and placement.
JobOptions DefaultAnalyzeJob();

}  // namespace surfcap
