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
  const TiledAnalysisStats* tiles = nullptr;  ///< A cloud analysed in tiles (--tile-points).
};

/// The summary document (JSON, keys in a fixed order).
std::string SummaryJson(const SummaryInputs& in);

}  // namespace surfcap
