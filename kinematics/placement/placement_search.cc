#include "kinematics/placement/placement_search.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>
#include <numeric>
#include <stdexcept>

#include "kinematics/chain/halton_sequence.h"

namespace surfcap {
namespace {

constexpr int kDims = 7;  // x, y, z, yaw, roll, pitch, tool roll

std::array<Interval, kDims> Intervals(const PlacementBounds& b) {
  return {b.x_m, b.y_m, b.z_m, b.yaw_rad, b.roll_rad, b.pitch_rad, b.tool_roll_rad};
}

PlacementParameters FromVector(const std::array<double, kDims>& v) {
  PlacementParameters p;
  p.bottom_centre_in_base_m = Eigen::Vector3d(v[0], v[1], v[2]);
  p.yaw_rad = v[3];
  p.roll_rad = v[4];
  p.pitch_rad = v[5];
  p.tool_roll_rad = v[6];
  return p;
}

std::array<double, kDims> ToVector(const PlacementParameters& p) {
  return {p.bottom_centre_in_base_m.x(),
          p.bottom_centre_in_base_m.y(),
          p.bottom_centre_in_base_m.z(),
          p.yaw_rad,
          p.roll_rad,
          p.pitch_rad,
          p.tool_roll_rad};
}

// The free dimensions (lo < hi) and a map from [0, 1]^free to parameters.
struct Space {
  std::array<Interval, kDims> interval;
  std::vector<int> free;
  std::array<double, kDims> At(const std::vector<double>& unit) const {
    std::array<double, kDims> v;
    for (int d = 0; d < kDims; ++d) v[d] = interval[d].lo;
    for (size_t k = 0; k < free.size(); ++k) {
      const Interval& in = interval[free[k]];
      v[free[k]] = in.lo + (in.hi - in.lo) * std::clamp(unit[k], 0.0, 1.0);
    }
    return v;
  }
  std::vector<double> UnitOf(const std::array<double, kDims>& v) const {
    std::vector<double> u;
    for (int d : free) u.push_back((v[d] - interval[d].lo) / (interval[d].hi - interval[d].lo));
    return u;
  }
};

bool Better(const EvaluatedCandidate& a, const EvaluatedCandidate& b, const PlacementEvaluationOptions& e) {
  return PlacementRank(a.score, e) > PlacementRank(b.score, e);
}

}  // namespace

std::vector<std::vector<EvaluatedCandidate>> RunTasksOnThreads(int n, const CandidateTask& task) {
  std::vector<std::vector<EvaluatedCandidate>> out(std::max(n, 0));
  tbb::parallel_for(0, n, [&](int i) { out[i] = task(i); });
  return out;
}

void PlacementBounds::Check() const {
  const char* names[kDims] = {"x", "y", "z", "yaw", "roll", "pitch", "tool roll"};
  const std::array<Interval, kDims> in = Intervals(*this);
  for (int d = 0; d < kDims; ++d) {
    if (!std::isfinite(in[d].lo) || !std::isfinite(in[d].hi))
      throw std::invalid_argument(std::string(names[d]) + " bounds must be finite");
    if (in[d].lo > in[d].hi)
      throw std::invalid_argument(std::string(names[d]) + " bounds are empty (min > max)");
    if (d >= 3 && in[d].hi - in[d].lo > 2 * M_PI + 1e-12)
      throw std::invalid_argument(std::string(names[d]) + " range exceeds one turn (360 deg)");
  }
}

void PlacementSearchOptions::Check() const {
  if (global_samples < 1) throw std::invalid_argument("global samples must be >= 1");
  if (local_starts < 0 || local_evaluations < 0)
    throw std::invalid_argument("local stage sizes must be >= 0");
}

PlacementSearchResult SearchPlacement(const RobotModel& robot, const std::vector<SurfacePointInPart>& points,
                                      const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                      const PlacementBounds& bounds,
                                      const PlacementEvaluationOptions& evaluation,
                                      const PlacementSearchOptions& options) {
  bounds.Check();
  evaluation.Check();
  options.Check();
  Space space;
  space.interval = Intervals(bounds);
  for (int d = 0; d < kDims; ++d)
    if (space.interval[d].hi > space.interval[d].lo) space.free.push_back(d);
  static constexpr int kPrimes[kDims] = {2, 3, 5, 7, 11, 13, 17};

  // Global: the initial candidates inside the bounds, then Halton candidates, evaluated in parallel into
  // fixed slots.
  PlacementSearchResult result;
  std::vector<PlacementParameters> global;
  for (const PlacementParameters& p : options.initial) {
    const std::array<double, kDims> v = ToVector(p);
    bool inside = true;
    for (int d = 0; d < kDims; ++d)
      inside = inside && v[d] >= space.interval[d].lo && v[d] <= space.interval[d].hi;
    if (inside) global.push_back(p);
  }
  const int n_halton = space.free.empty() ? (global.empty() ? 1 : 0) : options.global_samples;
  for (int i = 0; i < n_halton; ++i) {
    std::vector<double> unit;
    for (size_t k = 0; k < space.free.size(); ++k) unit.push_back(Halton(i + 1, kPrimes[k]));
    global.push_back(FromVector(space.At(unit)));
  }
  const CandidateTasks run = options.tasks ? options.tasks : CandidateTasks(RunTasksOnThreads);
  const int n_global = static_cast<int>(global.size());
  for (std::vector<EvaluatedCandidate>& one : run(n_global, [&](int i) {
         EvaluatedCandidate c;
         c.parameters = global[i];
         c.score = EvaluatePlacement(robot, points, lo, hi, c.parameters, evaluation);
         return std::vector<EvaluatedCandidate>{c};
       }))
    result.candidates.insert(result.candidates.end(), one.begin(), one.end());

  // Local: BOBYQA from the best global candidates, branch fixed to the start's.
  std::vector<int> order(n_global);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return Better(result.candidates[a], result.candidates[b], evaluation);
  });
  const int starts = space.free.empty() ? 0 : std::min(options.local_starts, n_global);
  const std::vector<std::vector<EvaluatedCandidate>> local = run(starts, [&](int s) {
    std::vector<EvaluatedCandidate> trail;
    const EvaluatedCandidate start = result.candidates[order[s]];
    if (start.score.branch < 0) return trail;
    PlacementEvaluationOptions fixed = evaluation;
    fixed.branches = {start.score.branch};
    nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(space.free.size()));
    opt.set_lower_bounds(std::vector<double>(space.free.size(), 0.0));
    opt.set_upper_bounds(std::vector<double>(space.free.size(), 1.0));
    opt.set_maxeval(options.local_evaluations);
    opt.set_xtol_abs(1e-6);
    opt.set_initial_step(0.05);
    struct Context {
      const Space* space;
      const RobotModel* robot;
      const std::vector<SurfacePointInPart>* points;
      const Eigen::Vector3d *lo, *hi;
      const PlacementEvaluationOptions* options;
      std::vector<EvaluatedCandidate>* trail;
      int stage;
    } context{&space, &robot, &points, &lo, &hi, &fixed, &trail, s + 1};
    opt.set_max_objective(
        [](const std::vector<double>& x, std::vector<double>&, void* data) {
          Context& c = *static_cast<Context*>(data);
          EvaluatedCandidate e;
          e.parameters = FromVector(c.space->At(x));
          e.score = EvaluatePlacement(*c.robot, *c.points, *c.lo, *c.hi, e.parameters, *c.options);
          e.stage = c.stage;
          c.trail->push_back(e);
          return PlacementRank(e.score, *c.options);
        },
        &context);
    std::vector<double> x = space.UnitOf(ToVector(start.parameters));
    double best = 0;
    try {
      opt.optimize(x, best);
    } catch (const std::exception&) {
      // NLopt's roundoff-limited or forced stops: the trail so far is the result.
    }
    return trail;
  });
  for (const auto& trail : local)
    result.candidates.insert(result.candidates.end(), trail.begin(), trail.end());
  result.best = 0;
  for (int i = 1; i < static_cast<int>(result.candidates.size()); ++i) {
    if (Better(result.candidates[i], result.candidates[result.best], evaluation)) result.best = i;
  }
  return result;
}

}  // namespace surfcap
