// The placement objective over a regular x-y grid of the part's bottom-face centre, every other
// parameter held (the picture NAME_placement.png draws, and a brute-force reference for the search).
#pragma once

#include <vector>

#include "kinematics/placement/placement_objective.h"
#include "kinematics/placement/placement_search.h"

namespace surfcap {

struct PlacementGrid {
  Interval x_m, y_m;  ///< Base frame; cell centres from lo to hi.
  int nx = 0, ny = 0;
  std::vector<PlacementScore> scores;  ///< Row by row from y_m.lo, x fastest: scores[iy * nx + ix].
  double x(int ix) const { return nx > 1 ? x_m.lo + (x_m.hi - x_m.lo) * ix / (nx - 1) : x_m.lo; }
  double y(int iy) const { return ny > 1 ? y_m.lo + (y_m.hi - y_m.lo) * iy / (ny - 1) : y_m.lo; }
};

/// Scores `at` with its bottom-face centre moved to every node of an nx x ny grid over [x_m] x [y_m]
/// (z and the rotations as in `at`), one task per node (`tasks`, empty: RunTasksOnThreads); the result
/// does not depend on the thread or process count.
PlacementGrid ScoreOverXy(const RobotModel& robot, const std::vector<SurfacePointInPart>& points,
                          const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const PlacementParameters& at,
                          Interval x_m, Interval y_m, int nx, int ny, const PlacementEvaluationOptions& options,
                          const CandidateTasks& tasks = {});

}  // namespace surfcap
