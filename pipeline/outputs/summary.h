// NAME_summary.json: the run's input and its checks, the configuration, counts per status, the
// ranges of every map, warnings, files and stage times.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "geometry/analysis/curvature_agreement.h"
#include "geometry/analysis/surface_analysis.h"
#include "geometry/analysis/tiled_analysis.h"
#include "kinematics/arms/robot_model.h"
#include "kinematics/planning/branch_choice.h"
#include "pipeline/io/load_surface.h"
#include "pipeline/outputs/robot_maps.h"
#include "pipeline/outputs/surface_maps.h"

namespace surfcap {

/// --roll best: what the per-point tool roll gained over the fixed roll, and how smooth it is.
struct RollSummary {
  Stats feed_min_best_m_s, feed_min_fixed_m_s;  ///< Over the points ok at the best / at the fixed roll.
  double median_gain = 0;  ///< Median over points ok at both of feed_min(best) / feed_min(fixed).
  double largest_neighbour_jump_deg = 0;  ///< Largest roll difference across a mesh edge (both ends ok).
  int edges_over_sweep_step = 0;          ///< Edges whose roll jumps by more than one sweep step.
};

struct RobotSummary {
  const RobotModel& robot;
  Eigen::Isometry3d base_from_part;
  BranchSetting branch_setting;
  Branch branch = -1;                ///< The branch used for every point; -1 for best_per_point.
  std::optional<BranchReach> reach;  ///< most_reached: the count that chose it.
  const PointKinematicsOptions& point;
  std::array<int, kPointStatusCount> status_counts{};
  const RobotMaps& maps;
  const RollSummary* roll = nullptr;  ///< --roll best only.
};

/// A run's memory, in the summary's "tiles" record: the cap and estimate (--memory), the peaks measured.
struct MemoryFigures {
  double cap_bytes = 0;          ///< --memory (0: none).
  double estimate_bytes = 0;     ///< What the chosen run was expected to peak at (0: not estimated).
  double peak_bytes = 0;         ///< This process's peak resident memory, up to the summary.
  double reader_peak_bytes = 0;  ///< The isolated file reader's (0: read in this process).
  bool within_cap = true;        ///< False: the cap could not be met (the run was warned).
};

struct SummaryInputs {
  std::string command_line, input_file, input_format, unit;
  int points = 0, faces = 0;
  Eigen::Vector3d size_m = Eigen::Vector3d::Zero();  ///< The bounding box's size, part axes.
  const SurfaceAnalysis& analysis;
  const SurfaceAnalysisOptions& surface_options;
  const SurfaceMaps& surface_maps;
  double glyph_spacing_m = 0;
  const RobotSummary* robot = nullptr;  ///< Null without a robot.
  std::vector<std::string> warnings, files;
  std::map<std::string, double> stage_seconds;     ///< Wall time per stage.
  double elapsed_s = 0;                            ///< Since the run started.
  std::optional<double> table_mb;                  ///< With the table: its size.
  std::optional<CurvatureAgreement> jet_vs_exact;  ///< CAD input on its exact surface.
  std::optional<CadMeshOptions> cad;               ///< CAD input: how it was tessellated.
  /// CAD input: per point its CAD face, and per face its CadSurfaceType (for per-face statistics).
  const std::vector<int>* cad_face = nullptr;
  const std::vector<int>* cad_face_types = nullptr;
  const ParallelTouchVector<PointKinematics>* robot_points = nullptr;  ///< With a robot.
  bool approach_auto = false;  ///< surface_options.approach was found from the part (--approach auto).
  const TiledAnalysisStats* tiles = nullptr;  ///< A cloud analysed in tiles (--tile-points, --memory).
  /// With --memory: the "tiles" record's memory figures (tiles 0 there: analysed whole). The peaks are
  /// measurements, like the timings: they differ from run to run (the report leaves them out).
  std::optional<MemoryFigures> memory = std::nullopt;
};

/// The summary document (JSON, keys in a fixed order).
std::string SummaryJson(const SummaryInputs& in);

}  // namespace surfcap
