// NAME_points.csv: one row per input point, every quantity of Phase A (and of Phase B with a robot).
// The columns are one table (name, unit, cell): the header and every row come from it.
#pragma once

#include <Eigen/Geometry>
#include <functional>
#include <string>
#include <vector>

#include "geometry/surface/parallel_touch_allocator.h"
#include "geometry/analysis/surface_analysis.h"
#include "kinematics/method/surface_point_kinematics.h"
#include "pipeline/io/file_io.h"

namespace surfcap {

/// What one row is made of.
struct PointRow {
  int vertex = 0;
  const SurfacePoint* surface = nullptr;
  SurfaceFrame frame;  ///< FullFrame(*surface): the full record of eqs. 8-46.
  bool surface_ok = false;
  const PointKinematics* robot = nullptr;  ///< Null without a robot.
  int cad_face = -1;                       ///< CAD input: the index of the point's CAD face.
  Eigen::Vector3d position_in_base_m = Eigen::Vector3d::Zero(), normal_in_base = Eigen::Vector3d::Zero();
};

struct TableColumn {
  std::string name;
  std::string unit;  ///< SI unit of the values ("" for numbers without one, "text" for names).
  /// Appends the cell's text (nothing for an empty cell) to `out`.
  std::function<void(const PointRow& row, std::string& out)> cell;
};

/// The columns, in order: Phase A's, then (with_robot) Phase B's, then (with_face) the CAD face. Branches
/// are named as `structure` names them (BranchName).
std::vector<TableColumn> PointTableColumns(bool with_robot, bool with_face = false,
                                           RobotStructure structure = RobotStructure::kUr);

/// Writes the table as `path` in `files`: rows formatted in parallel, in blocks that keep their
/// order, a round of blocks at a time, each round written before the next is formatted (the table,
/// ~2 KB per row, never sits in memory whole). `cad_face` is empty, or the CAD face of every point
/// (a `face` column); `robot` is null without a robot, `structure` that robot's. Returns the MB written.
double WritePointTable(OutputSet& files, const std::string& path, const SurfaceAnalysis& analysis,
                       const std::vector<int>& cad_face, const ParallelTouchVector<PointKinematics>* robot,
                       const Eigen::Isometry3d& base_from_part, RobotStructure structure);

}  // namespace surfcap
