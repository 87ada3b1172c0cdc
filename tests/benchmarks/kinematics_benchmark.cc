// Time per surface point of Phase B: tool pose + IK (all branches) + J + J_C# + SVD + capability
// figures, on WP2 points with the paper's placement. A benchmark, not a test: run
// build/tests/kinematics_benchmark (Google Benchmark prints ns per point).
#include <benchmark/benchmark.h>

#include <random>

#include "geometry/surface/workpiece.h"
#include "kinematics/chain/numerical_inverse_kinematics.h"
#include "kinematics/planning/path_feed.h"
#include "kinematics/planning/timed_path.h"
#include "kinematics/placement/placement_objective.h"
#include "kinematics/placement/placement_search.h"
#include "kinematics/method/surface_point_kinematics.h"
#include "kinematics/method/tool_pose.h"

namespace surfcap {
namespace {

std::vector<SurfacePointInBase> Wp2Points(int n) {
  std::vector<SurfacePointInBase> points;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = -0.12 + 0.24 * i / (n - 1), y = -0.12 + 0.24 * j / (n - 1);
      const SurfaceFrame s = WorkpieceSurfaceFrame(Workpiece::kWp2, x, y);
      points.push_back({s.position_m + Eigen::Vector3d(0, -0.525, -0.097), s.normal, s.S_v, s.S_w});
    }
  }
  return points;
}

void BM_SurfacePointKinematics(benchmark::State& state) {
  const RobotModel ur5 = BuiltInRobot("ur5");
  const std::vector<SurfacePointInBase> points = Wp2Points(32);
  const PointKinematicsOptions options;
  const Branch branch = static_cast<Branch>(state.range(0));
  size_t i = 0;
  for (auto _ : state) {
    PointKinematics k = AnalyzeSurfacePoint(ur5, points[i], branch, options);
    benchmark::DoNotOptimize(k);
    i = (i + 1) % points.size();
  }
  state.SetItemsProcessed(state.iterations());
}
// -1: best branch per point (all 8 branches' J and sigma_min); 1: one named branch (the pipeline's default
// path).
BENCHMARK(BM_SurfacePointKinematics)->Arg(1)->Arg(-1);

void BM_InverseKinematics(benchmark::State& state) {
  const RobotModel ur5 = BuiltInRobot("ur5");
  const std::vector<SurfacePointInBase> points = Wp2Points(32);
  size_t i = 0;
  for (auto _ : state) {
    const auto pose = ToolPoseAtSurfacePoint(points[i].position_m, points[i].normal);
    benchmark::DoNotOptimize(InverseKinematics(ur5, pose));
    i = (i + 1) % points.size();
  }
}
BENCHMARK(BM_InverseKinematics);

// OPW closed form (all 8 branches, verified) on the same points with the part in front of an IRB 2400.
void BM_OpwInverseKinematics(benchmark::State& state) {
  const RobotModel irb = BuiltInRobot("irb2400_10");
  const std::vector<SurfacePointInBase> points = Wp2Points(32);
  size_t i = 0;
  for (auto _ : state) {
    const Eigen::Vector3d p = points[i].position_m + Eigen::Vector3d(0.9, 0.525, 0.4);
    benchmark::DoNotOptimize(InverseKinematics(irb, ToolPoseAtSurfacePoint(p, points[i].normal)));
    i = (i + 1) % points.size();
  }
}
BENCHMARK(BM_OpwInverseKinematics);

// Numerical IK on the UR5's DH table written as a general chain (no closed form used), poses from random
// joint vectors: Arg(0) until the first solution (a pose "solved"), Arg(1) every solution the seeds find.
void BM_NumericalInverseKinematics(benchmark::State& state) {
  const RobotModel ur5 = BuiltInRobot("ur5");
  JointChain chain;
  for (int j = 0; j < 6; ++j) {
    const auto fixed = [&](int i) {
      return Eigen::Isometry3d(Eigen::Translation3d(0, 0, ur5.d_m[i]) *
                               Eigen::Translation3d(ur5.a_m[i], 0, 0) *
                               Eigen::AngleAxisd(ur5.alpha_rad[i], Eigen::Vector3d::UnitX()));
    };
    chain.joints[j].parent_from_joint = j == 0 ? Eigen::Isometry3d::Identity() : fixed(j - 1);
    if (j == 5) chain.link6_from_flange = fixed(5);
  }
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::vector<Eigen::Isometry3d> poses;
  for (int k = 0; k < 256; ++k) {
    Eigen::Matrix<double, 6, 1> q;
    for (int i = 0; i < 6; ++i) q[i] = angle(rng);
    poses.push_back(EvaluateChain(chain, q).base_from_flange);
  }
  const bool all = state.range(0) == 1;
  std::function<bool(const std::vector<NumericalIkSolution>&)> first;
  if (!all) first = [](const std::vector<NumericalIkSolution>&) { return true; };
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        NumericalInverseKinematics(chain, poses[i], ur5.lower_limit_rad, ur5.upper_limit_rad, {}, first));
    i = (i + 1) % poses.size();
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_NumericalInverseKinematics)->Arg(0)->Arg(1);

// One placement candidate of `surfcap place` on 1,024 WP2 points (the default sample size), UR5:
// Arg(0) choosing the branch (the global stage: 8 IK statuses per point, then Phase B on the branch),
// Arg(1) on a fixed branch (the local stage).
struct PlacementProblem {
  std::vector<SurfacePointInPart> points;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
};

PlacementProblem Wp2Placement() {
  PlacementProblem p;
  for (int j = 0; j < 32; ++j) {
    for (int i = 0; i < 32; ++i) {
      const SurfaceFrame s = WorkpieceSurfaceFrame(Workpiece::kWp2, -0.12 + 0.24 * i / 31, -0.12 + 0.24 * j / 31);
      p.points.push_back({s.position_m, s.normal, s.S_v, s.S_w});
      p.lo = p.lo.cwiseMin(s.position_m);
      p.hi = p.hi.cwiseMax(s.position_m);
    }
  }
  return p;
}

void BM_EvaluatePlacement(benchmark::State& state) {
  const RobotModel ur5 = BuiltInRobot("ur5");
  const auto [points, lo, hi] = Wp2Placement();
  PlacementEvaluationOptions options;
  if (state.range(0) == 1) options.branches = {0};
  const PlacementParameters p;
  for (auto _ : state) benchmark::DoNotOptimize(EvaluatePlacement(ur5, points, lo, hi, p, options));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_EvaluatePlacement)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// The search's global stage on all cores: 256 Halton candidates over `surfcap place`'s default bounds
// for the UR5 (x, y +-0.75 R, z +-0.4 R, yaw +-180 deg), on the 1,024 WP2 points: candidates per second
// in the counter (the target: >= 1,000 on 2 cores).
void BM_PlacementGlobalStage(benchmark::State& state) {
  const RobotModel ur5 = BuiltInRobot("ur5");
  const auto [points, lo, hi] = Wp2Placement();
  const double R = 1.13;  // about the UR5's reach with the paper's tool, m
  PlacementBounds bounds;
  bounds.x_m = bounds.y_m = {-0.75 * R, 0.75 * R};
  bounds.z_m = {-0.4 * R, 0.4 * R};
  bounds.yaw_rad = {-M_PI, M_PI};
  PlacementSearchOptions search;
  search.global_samples = 256;
  search.local_starts = 0;
  for (auto _ : state) benchmark::DoNotOptimize(SearchPlacement(ur5, points, lo, hi, bounds, {}, search));
  state.counters["candidates_per_second"] =
      benchmark::Counter(256.0 * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PlacementGlobalStage)->Unit(benchmark::kMillisecond)->UseRealTime();

// The path feed (kinematics/planning/path_feed.h) on 10^4 points of a wavy line across WP1, on all cores:
// points per second in the counter (the target: >= 10^5 on 2 cores). Arg 1: the branch
// count (MostReachedPathBranch) included.
// `n` points of a wavy line across WP1 at the paper's placement, a link before every `run`-th.
std::vector<PathPointInBase> WavyWp1Path(int n, int run) {
  std::vector<PathPointInBase> path;
  for (int i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) / (n - 1);
    const SurfaceFrame s = WorkpieceSurfaceFrame(Workpiece::kWp1, -0.09 + 0.18 * t, 0.03 * std::sin(6 * t));
    path.push_back({{s.position_m + Eigen::Vector3d(0, -0.525, -0.097), s.normal, s.S_v, s.S_w}, i > 0 && i % run == 0});
  }
  return path;
}

void BM_PathFeed(benchmark::State& state) {
  const RobotModel ur5 = BuiltInRobot("ur5");
  const int n = 10000;
  const std::vector<PathPointInBase> path = WavyWp1Path(n, n);
  const PathFeedOptions options;
  for (auto _ : state) {
    const Branch branch = state.range(0) ? MostReachedPathBranch(ur5, path, options.point) : 0;
    benchmark::DoNotOptimize(AnalyzePathFeed(ur5, path, branch, options));
  }
  state.counters["points_per_second"] =
      benchmark::Counter(static_cast<double>(n) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PathFeed)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The timing of a path (kinematics/planning/timed_path.h) after its feed: 10^5 points of a wavy line
// across WP1 in 10 raster-like runs (9 links), joint accelerations 15 rad/s^2 (the target:
// 10^5 points timed in <= 1 s on 2 cores). Arg 1: the trajectory sampled every 8 ms too.
void BM_TimePath(benchmark::State& state) {
  const RobotModel ur5 = BuiltInRobot("ur5");
  const int n = 100000;
  const std::vector<PathPointInBase> path = WavyWp1Path(n, 10000);
  const PathFeedOptions options;
  const PathFeed feed = AnalyzePathFeed(ur5, path, MostReachedPathBranch(ur5, path, options.point), options);
  MotionLimits limits = MotionLimitsOf(ur5);
  limits.max_accel_rad_s2 = Joints::Constant(15);
  for (auto _ : state) {
    const TimedPath timed = TimePath(ur5, path, feed, limits, TimedPathOptions{});
    if (state.range(0)) benchmark::DoNotOptimize(SampleTimedPath(ur5, timed, feed, 0.008));
    benchmark::DoNotOptimize(timed.cycle_time_s);
  }
  state.counters["points_per_second"] =
      benchmark::Counter(static_cast<double>(n) * state.iterations(), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_TimePath)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace surfcap

BENCHMARK_MAIN();
