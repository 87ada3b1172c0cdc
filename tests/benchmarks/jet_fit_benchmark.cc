// Time per fit of the three jet fitters, and per solve of the least-squares step they share, on WP2
// neighbourhoods at jet degree 4 with 32 points (the defaults). A benchmark, not a test: run
// build/tests/jet_fit_benchmark (Google Benchmark prints ns per fit; add
// --benchmark_repetitions=5 on a noisy machine).
#include <benchmark/benchmark.h>

#include <Eigen/QR>
#include <random>

#include "geometry/fit/jet_fit.h"
#include "geometry/fit/small_least_squares.h"
#include "geometry/surface/workpiece.h"

namespace surfcap {
namespace {

// 64 neighbourhoods of 32 points of WP2's top (a 2 mm grid, jittered), query point first.
std::vector<std::vector<Eigen::Vector3d>> Wp2Neighbourhoods() {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> jitter(-0.3e-3, 0.3e-3);
  std::vector<std::vector<Eigen::Vector3d>> out;
  for (int q = 0; q < 64; ++q) {
    const double x0 = -0.1 + 0.2 * (q % 8) / 7, y0 = -0.1 + 0.2 * (q / 8) / 7;
    std::vector<Eigen::Vector3d> points{WorkpieceSurfaceFrame(Workpiece::kWp2, x0, y0).position_m};
    for (int j = -3; j <= 3 && points.size() < 32; ++j) {
      for (int i = -3; i <= 3 && points.size() < 32; ++i) {
        if (i == 0 && j == 0) continue;
        points.push_back(
            WorkpieceSurfaceFrame(Workpiece::kWp2, x0 + 2e-3 * i + jitter(rng), y0 + 2e-3 * j + jitter(rng))
                .position_m);
      }
    }
    out.push_back(points);
  }
  return out;
}

void BM_FitJet(benchmark::State& state) {
  const auto neighbourhoods = Wp2Neighbourhoods();
  JetFitOptions options;
  options.fitter = static_cast<JetFitter>(state.range(0));
  size_t i = 0;
  for (auto _ : state) {
    JetFitResult r = FitJet(neighbourhoods[i], Eigen::Vector3d::UnitZ(), options);
    benchmark::DoNotOptimize(r);
    i = (i + 1) % neighbourhoods.size();
  }
  state.SetLabel(options.fitter == JetFitter::kFixedQr       ? "cgal-qr (default)"
                 : options.fitter == JetFitter::kCgalDefault ? "cgal-default (baseline)"
                                                             : "native");
}
BENCHMARK(BM_FitJet)
    ->Arg(static_cast<int>(JetFitter::kFixedQr))
    ->Arg(static_cast<int>(JetFitter::kNative))
    ->Arg(static_cast<int>(JetFitter::kCgalDefault));

// The least-squares step alone: a degree-4 system of 32 scaled monomials.
Eigen::MatrixXd JetSystem(Eigen::VectorXd& z) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-1, 1);
  Eigen::MatrixXd M(32, 15);
  z.resize(32);
  for (int r = 0; r < 32; ++r) {
    const double x = u(rng), y = u(rng);
    z(r) = u(rng);
    for (int k = 0; k <= 4; ++k) {
      for (int i = 0; i <= k; ++i) M(r, k * (k + 1) / 2 + i) = std::pow(x, k - i) * std::pow(y, i);
    }
  }
  return M;
}

void BM_SolveLeastSquares(benchmark::State& state) {
  Eigen::VectorXd z;
  const Eigen::MatrixXd M = JetSystem(z);
  SmallLeastSquares system;
  for (auto _ : state) {
    system.rows = 32;
    system.columns = 15;
    for (int j = 0; j < 15; ++j) {
      for (int i = 0; i < 32; ++i) system.a[j][i] = M(i, j);
    }
    for (int i = 0; i < 32; ++i) system.b[i] = z(i);
    LeastSquaresSolution s = SolveLeastSquares(system);
    benchmark::DoNotOptimize(s);
  }
}
BENCHMARK(BM_SolveLeastSquares);

// What SolveLeastSquares replaced: Eigen's ColPivHouseholderQR on fixed-maximum-size matrices.
void BM_EigenColPivHouseholderQr(benchmark::State& state) {
  Eigen::VectorXd z;
  const Eigen::MatrixXd M = JetSystem(z);
  using Fixed = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, 128, 15>;
  using FixedVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 128, 1>;
  for (auto _ : state) {
    const Fixed A = M;
    const FixedVector b = z;
    const Eigen::ColPivHouseholderQR<Fixed> qr(A);
    FixedVector x = qr.solve(b);
    double condition =
        qr.matrixQR().diagonal().cwiseAbs().maxCoeff() / qr.matrixQR().diagonal().cwiseAbs().minCoeff();
    benchmark::DoNotOptimize(x);
    benchmark::DoNotOptimize(condition);
  }
}
BENCHMARK(BM_EigenColPivHouseholderQr);

}  // namespace
}  // namespace surfcap

BENCHMARK_MAIN();
