#include "kinematics/placement_grid.h"

#include <tbb/parallel_for.h>

#include <algorithm>

namespace surfcap {

PlacementGrid ScoreOverXy(const RobotModel& robot, const std::vector<SurfacePointInPart>& points,
                          const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const PlacementParameters& at,
                          Interval x_m, Interval y_m, int nx, int ny, const PlacementEvaluationOptions& options) {
  PlacementGrid grid{x_m, y_m, std::max(nx, 1), std::max(ny, 1), {}};
  grid.scores.resize(static_cast<size_t>(grid.nx) * grid.ny);
  tbb::parallel_for(0, grid.nx * grid.ny, [&](int i) {
    PlacementParameters p = at;
    p.bottom_centre_in_base_m.x() = grid.x(i % grid.nx);
    p.bottom_centre_in_base_m.y() = grid.y(i / grid.nx);
    grid.scores[i] = EvaluatePlacement(robot, points, lo, hi, p, options);
  });
  return grid;
}

}  // namespace surfcap
