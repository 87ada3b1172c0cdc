// NAME_placement.png: the placement objective over the x-y position of the part's bottom-face centre
// in the base frame (at the optimum's z, rotations and tool roll), infeasible cells grey, with the
// optimum, the starting (paper's) placement and the robot base marked.
#pragma once

#include <optional>
#include <string>

#include "kinematics/placement/placement_grid.h"
#include "pipeline/outputs/figure.h"

namespace surfcap {

struct PlacementPicture {
  const PlacementGrid& grid;
  PlacementObjective objective;
  std::string part_name, robot_name;
  PlacementParameters best;
  std::optional<PlacementParameters> start;  ///< The job's own placement, when it was a candidate.
  int sample_points = 0;                     ///< The points each cell was scored on.
};

MapFigure PlacementFigure(const PlacementPicture& picture);

}  // namespace surfcap
