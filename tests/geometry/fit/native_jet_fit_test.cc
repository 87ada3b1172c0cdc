#include "geometry/fit/native_jet_fit.h"

#include <gtest/gtest.h>

#include <random>

#include "tests/geometry/test_surfaces.h"

namespace surfcap {
namespace {

// The native fitter reproduces CGAL's Monge form (default traits, the reference) on every test
// surface, degree and neighbourhood size: k1, k2, normal and origin to 1e-12 (relative to the
// curvature scale and the neighbourhood size), principal directions up to sign (an umbilic's are
// arbitrary, so only where |k1 - k2| is not tiny).
TEST(NativeJetFit, ReproducesCgal) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  double worst_k = 0, worst_n = 0, worst_d = 0;
  int compared = 0;
  for (const auto& f : {test::SphereCap(0.1), test::Cylinder(0.05), test::Saddle(0.1),
                        test::WorkpieceTop(Workpiece::kWp1), test::WorkpieceTop(Workpiece::kWp2)}) {
    for (int degree : {2, 3, 4}) {
      for (int rings : {2, 3, 5}) {
        for (int trial = 0; trial < 5; ++trial) {
          const double h = 0.002, x0 = 0.01 * trial - 0.02, y0 = -0.004 * trial;
          std::vector<Eigen::Vector3d> pts{{x0, y0, f(x0, y0).z_m}};
          for (int j = -rings; j <= rings; ++j) {
            for (int i = -rings; i <= rings; ++i) {
              if (i == 0 && j == 0) continue;
              const double x = x0 + (i + jitter(rng)) * h, y = y0 + (j + jitter(rng)) * h;
              pts.emplace_back(x, y, f(x, y).z_m);
            }
          }
          JetFitOptions native, cgal;
          native.jet_degree = cgal.jet_degree = degree;
          native.fitter = JetFitter::kNative;
          cgal.fitter = JetFitter::kCgalDefault;
          const Eigen::Vector3d orient(0, 0, trial % 2 ? 1.0 : -1.0);
          const JetFitResult a = FitJet(pts, orient, native), b = FitJet(pts, orient, cgal);
          ASSERT_EQ(a.status, JetFitStatus::kOk);
          ASSERT_EQ(b.status, JetFitStatus::kOk);
          const double scale = std::abs(b.k1_per_m) + std::abs(b.k2_per_m) + 1;
          worst_k = std::max({worst_k, std::abs(a.k1_per_m - b.k1_per_m) / scale,
                              std::abs(a.k2_per_m - b.k2_per_m) / scale});
          worst_n = std::max({worst_n, (a.normal - b.normal).norm(), (a.origin_m - b.origin_m).norm() / h});
          if (std::abs(b.k1_per_m - b.k2_per_m) > 1e-3 * scale) {
            worst_d = std::max({worst_d, 1 - std::abs(a.d1.dot(b.d1)), 1 - std::abs(a.d2.dot(b.d2))});
          }
          EXPECT_NEAR(a.d1.cross(a.d2).dot(a.normal), 1, 1e-12);
          // CGAL forms the covariance as E[x^2] - E[x]^2 (cancellation): agreement ~1e-12 absolute.
          EXPECT_NEAR(a.pca_ratio, b.pca_ratio, 1e-10);
          ++compared;
        }
      }
    }
  }
  EXPECT_LT(worst_k, 1e-12);
  EXPECT_LT(worst_n, 1e-12);
  EXPECT_LT(worst_d, 1e-12);
  EXPECT_EQ(compared, 5 * 3 * 3 * 5);
  std::printf("native vs CGAL over %d fits: curvature %.2g, normal/origin %.2g, directions %.2g\n", compared,
              worst_k, worst_n, worst_d);
}

TEST(NativeJetFit, DegenerateInputs) {
  JetFitOptions o;
  o.fitter = JetFitter::kNative;
  std::vector<Eigen::Vector3d> same(30, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(FitJet(same, Eigen::Vector3d::UnitZ(), o).status, JetFitStatus::kIllConditioned);
  std::vector<Eigen::Vector3d> few(10, Eigen::Vector3d::Zero());
  EXPECT_EQ(FitJet(few, Eigen::Vector3d::UnitZ(), o).status, JetFitStatus::kTooFewNeighbours);
  std::vector<Eigen::Vector3d> nan(20, Eigen::Vector3d::Zero());
  for (int i = 0; i < 20; ++i) nan[i] = Eigen::Vector3d(0.001 * (i % 5), 0.001 * (i / 5), 0);
  nan[4].z() = NAN;
  EXPECT_EQ(FitJet(nan, Eigen::Vector3d::UnitZ(), o).status, JetFitStatus::kNonFinite);
}

// The reported noise gain predicts the scatter of H: 2,000 fits of a sphere cap's 7 x 7 grid with
// independent Gaussian height errors (sigma 1 um); the sample standard deviation of H against
// gain x sigma, within 8 % (the sample's own error is 1.6 %; the rest is the linearisation about a
// level origin on a patch tilted by up to 4 deg).
TEST(NativeJetFit, NoiseGainPredictsTheScatterOfH) {
  const double sigma = 1e-6, radius = 0.05, h = 0.001;
  for (int degree : {2, 4}) {
    std::mt19937 rng(5 + degree);
    std::normal_distribution<double> noise(0, sigma);
    JetFitOptions options;
    options.jet_degree = degree;
    options.fitter = JetFitter::kNative;
    double sum = 0, sum2 = 0, gain = 0;
    const int trials = 2000;
    for (int t = 0; t < trials; ++t) {
      std::vector<Eigen::Vector3d> pts;
      for (int k = 0; k < 49; ++k) {
        const int i = (k % 7 + 3) % 7 - 3, j = (k / 7 + 3) % 7 - 3;  // the centre (0, 0) first
        const double x = 0.002 + i * h, y = j * h;
        pts.emplace_back(x, y, radius - std::sqrt(radius * radius - x * x - y * y) + noise(rng));
      }
      const JetFitResult fit = FitJetNative(pts, Eigen::Vector3d(0, 0, 1), options);
      ASSERT_EQ(fit.status, JetFitStatus::kOk);
      const double H = 0.5 * (fit.k1_per_m + fit.k2_per_m);
      sum += H;
      sum2 += H * H;
      gain = fit.mean_curvature_noise_gain;
    }
    const double mean = sum / trials, scatter = std::sqrt(sum2 / trials - mean * mean);
    EXPECT_NEAR(mean, 1 / radius, 5 * scatter + 1e-3) << "degree " << degree;
    EXPECT_GT(gain, 0);
    EXPECT_NEAR(scatter / (gain * sigma), 1, 0.08) << "degree " << degree;
  }
}

// The kept jet, evaluated: at the first point it is FitJetNative's result; at the other points of a
// saddle's and a WP2 patch (7 x 7 points at 1 mm, degree 4, exact samples) it gives their exact normal
// and curvatures there to the jet's truncation (checked to 2e-3 of the curvature scale within half
// the patch's radius, and 1e-12 of it at the origin).
TEST(NativeJetFit, EvaluatedJetMatchesTheSurfaceAcrossThePatch) {
  for (const auto& f : {test::Saddle(0.05), test::WorkpieceTop(Workpiece::kWp2), test::SphereCap(0.03)}) {
    const double h = 0.001, x0 = 0.004, y0 = -0.003;
    std::vector<Eigen::Vector3d> pts;
    for (int k = 0; k < 49; ++k) {
      const int i = (k % 7 + 3) % 7 - 3, j = (k / 7 + 3) % 7 - 3;  // (0, 0) first
      const double x = x0 + i * h, y = y0 + j * h;
      pts.emplace_back(x, y, f(x, y).z_m);
    }
    JetFitOptions options;
    options.fitter = JetFitter::kNative;
    const Eigen::Vector3d up(0, 0, 1);
    const JetPolynomial jet = FitJetPolynomial(pts, up, options);
    ASSERT_EQ(jet.at_origin.status, JetFitStatus::kOk);
    const JetFitResult at0 = EvaluateJet(jet, pts[0], up);
    const double scale0 = std::abs(at0.k1_per_m) + std::abs(at0.k2_per_m) + 1;
    EXPECT_NEAR(at0.k1_per_m, jet.at_origin.k1_per_m, 1e-12 * scale0);
    EXPECT_NEAR(at0.k2_per_m, jet.at_origin.k2_per_m, 1e-12 * scale0);
    EXPECT_LT((at0.normal - jet.at_origin.normal).norm(), 1e-12);
    EXPECT_LT((at0.origin_m - jet.at_origin.origin_m).norm(), 1e-12);
    for (const Eigen::Vector3d& p : pts) {
      if (std::hypot(p.x() - x0, p.y() - y0) > 1.6 * h) continue;
      const JetFitResult e = EvaluateJet(jet, p, up);
      const SurfaceFrame exact = test::ExactFrame(f, p.x(), p.y());
      const double scale = std::abs(exact.k1_per_m) + std::abs(exact.k2_per_m) + 1;
      EXPECT_NEAR(e.k1_per_m, exact.k1_per_m, 2e-3 * scale);
      EXPECT_NEAR(e.k2_per_m, exact.k2_per_m, 2e-3 * scale);
      EXPECT_LT((e.normal - exact.normal).norm(), 1e-5);
      EXPECT_LT((e.origin_m - p).norm(), 2e-8);  // the jet's residual on this patch: up to 6e-9 m
      EXPECT_NEAR(e.d1.cross(e.d2).dot(e.normal), 1, 1e-12);
    }
  }
}

}  // namespace
}  // namespace surfcap
