// Time per surface point of Phase B: tool pose + IK (all branches) + J + J_C# + SVD + capability
// figures, on WP2 points with the paper's placement. A benchmark, not a test: run
// build/tests/kinematics_benchmark (Google Benchmark prints ns per point).
#include <benchmark/benchmark.h>

#include "geometry/workpiece.h"
#include "kinematics/surface_point_kinematics.h"
#include "kinematics/tool_pose.h"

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

}  // namespace
}  // namespace surfcap

BENCHMARK_MAIN();
