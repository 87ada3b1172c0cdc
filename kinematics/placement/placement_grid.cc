#include "kinematics/placement/placement_grid.h"

#include <algorithm>

namespace surfcap {

PlacementGrid ScoreOverXy(const RobotModel& robot, const std::vector<SurfacePointInPart>& points,
                          const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, const PlacementParameters& at,
                          Interval x_m, Interval y_m, int nx, int ny, const PlacementEvaluationOptions& options,
                          const CandidateTasks& tasks) {
  PlacementGrid grid{x_m, y_m, std::max(nx, 1), std::max(ny, 1), {}};
  const CandidateTasks run = tasks ? tasks : CandidateTasks(RunTasksOnThreads);
  for (const std::vector<EvaluatedCandidate>& node : run(grid.nx * grid.ny, [&](int i) {
         EvaluatedCandidate c;
         c.parameters = at;
         c.parameters.bottom_centre_in_base_m.x() = grid.x(i % grid.nx);
         c.parameters.bottom_centre_in_base_m.y() = grid.y(i / grid.nx);
         c.score = EvaluatePlacement(robot, points, lo, hi, c.parameters, options);
         return std::vector<EvaluatedCandidate>{c};
       }))
    grid.scores.push_back(node.at(0).score);
  return grid;
}

}  // namespace surfcap
