// The placement search behind `surfcap place`: where to put the part, how to turn it and the tool, so
// that the objective (placement_objective.h) is largest under the coverage constraint.
//
// Two stages: a global one evaluates `global_samples` candidates of a Halton sequence over the bounds
// (in parallel; the result does not depend on the thread count), then a local one runs NLopt's BOBYQA
// (derivative-free, bounded) from the `local_starts` best global candidates, each with its branch
// fixed. Every evaluated candidate is kept, in evaluation order.
#pragma once

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "kinematics/placement/placement_objective.h"

namespace surfcap {

/// A closed interval; lo == hi fixes the parameter.
struct Interval {
  double lo = 0, hi = 0;
};

struct PlacementBounds {
  Interval x_m, y_m, z_m;  ///< Bottom-face centre in the base frame.
  Interval yaw_rad, roll_rad, pitch_rad, tool_roll_rad;
  /// Throws std::invalid_argument for an empty or non-finite interval or a rotation range over one turn.
  void Check() const;
};

struct EvaluatedCandidate {
  PlacementParameters parameters;
  PlacementScore score;
  int stage = 0;  ///< 0 global, 1.. the local start it came from.
};

/// The search's independent pieces of work (one global candidate, one local start, one grid node) are
/// tasks 0..n-1, each returning the candidates it evaluated. A CandidateTasks runs all n and returns
/// every task's candidates in task order, whichever thread or process ran it: RunTasksOnThreads on this
/// process's threads, or (`mpirun ... surfcap place`) split over the ranks (pipeline/parallel/mpi_tasks.h).
/// Either way the tasks' results, and so the search's, are the same.
using CandidateTask = std::function<std::vector<EvaluatedCandidate>(int task)>;
using CandidateTasks =
    std::function<std::vector<std::vector<EvaluatedCandidate>>(int n, const CandidateTask& task)>;
std::vector<std::vector<EvaluatedCandidate>> RunTasksOnThreads(int n, const CandidateTask& task);

struct PlacementSearchOptions {
  int global_samples = 512;     ///< Halton candidates over the bounds.
  int local_starts = 3;         ///< Best global candidates refined locally.
  int local_evaluations = 150;  ///< Per local start.
  /// Also evaluated in the global stage (first), where inside the bounds: e.g. the current placement,
  /// so that the search never reports worse than it.
  std::vector<PlacementParameters> initial;
  CandidateTasks tasks;  ///< Who runs the evaluations (empty: RunTasksOnThreads).
  void Check() const;
};

struct PlacementSearchResult {
  std::vector<EvaluatedCandidate> candidates;  ///< Every one evaluated, in order.
  int best = -1;                               ///< Index of the best (PlacementRank) in candidates.
};

PlacementSearchResult SearchPlacement(const RobotModel& robot, const std::vector<SurfacePointInPart>& points,
                                      const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                      const PlacementBounds& bounds,
                                      const PlacementEvaluationOptions& evaluation,
                                      const PlacementSearchOptions& options);

}  // namespace surfcap
