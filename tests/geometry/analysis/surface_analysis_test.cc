#include "geometry/analysis/surface_analysis.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <functional>
#include <random>
#include <vector>

#include "geometry/surface/workpiece.h"
#include "tests/geometry/simulated_processes.h"
#include "tests/geometry/test_surfaces.h"

namespace surfcap {
namespace {

struct Errors {
  double median_H = 0, p95_H = 0;  // relative to max |H| over the points compared
  double median_K = 0, p95_K = 0;  // relative to max |K|
  double median_normal_deg = 0, p95_normal_deg = 0;
  int compared = 0;
};

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

// Errors against the closed form on points at least `margin` from the border of [-half, half]^2.
Errors Compare(const SurfaceSamples& s, const SurfaceAnalysis& a, const test::HeightFn& f, double half,
               double margin, double scale_m = 1) {
  std::vector<double> eH, eK, eN, H, K;
  for (int v = 0; v < s.VertexCount(); ++v) {
    const Eigen::Vector3d p = s.positions_m[v] / scale_m;
    if (std::abs(p.x()) > half - margin || std::abs(p.y()) > half - margin) continue;
    if (a.points[v].status != SurfaceStatus::kOk) continue;
    const SurfaceFrame exact = test::ExactFrame(f, p.x(), p.y());
    const SurfaceFrame got = FullFrame(a.points[v]);
    eH.push_back(std::abs(got.mean_curvature_per_m * scale_m - exact.mean_curvature_per_m));
    eK.push_back(std::abs(got.gauss_curvature_per_m2 * scale_m * scale_m - exact.gauss_curvature_per_m2));
    eN.push_back(std::acos(std::min(1.0, got.normal.dot(exact.normal))) * 180 / M_PI);
    H.push_back(std::abs(exact.mean_curvature_per_m));
    K.push_back(std::abs(exact.gauss_curvature_per_m2));
  }
  Errors e;
  e.compared = static_cast<int>(eH.size());
  if (eH.empty()) return e;
  const double maxH = *std::max_element(H.begin(), H.end()), maxK = *std::max_element(K.begin(), K.end());
  e.median_H = Percentile(eH, 0.5) / maxH;
  e.p95_H = Percentile(eH, 0.95) / maxH;
  e.median_K = Percentile(eK, 0.5) / maxK;
  e.p95_K = Percentile(eK, 0.95) / maxK;
  e.median_normal_deg = Percentile(eN, 0.5);
  e.p95_normal_deg = Percentile(eN, 0.95);
  return e;
}

void Report(const std::string& name, const Errors& e) {
  std::printf("%-34s n=%6d  H med %.2e p95 %.2e | K med %.2e p95 %.2e | normal med %.2e p95 %.2e deg\n",
              name.c_str(), e.compared, e.median_H, e.p95_H, e.median_K, e.p95_K, e.median_normal_deg,
              e.p95_normal_deg);
}

// The bar: WP2 sampled at 1 mm, d = 4: median relative error of H below 1e-4 of max |H|.
// Measured: see the printed table; bounds are a few times the measured values.
TEST(SurfaceAnalysis, Wp2At1mmMeetsTheBar) {
  const test::HeightFn f = test::WorkpieceTop(Workpiece::kWp2);
  const SurfaceSamples mesh = test::SampleHeightField(f, 0.125, 251, true);
  const SurfaceAnalysis a = AnalyzeSurface(mesh, {});
  const Errors e = Compare(mesh, a, f, 0.125, 0.005);
  Report("wp2 mesh 1 mm d4", e);
  EXPECT_GT(e.compared, 50000);
  EXPECT_LT(e.median_H, 1e-4);
  EXPECT_LT(e.p95_H, 1e-3);
  EXPECT_LT(e.median_normal_deg, 1e-3);
}

// Sphere (several radii), cylinder and saddle, meshes and clouds, regular and jittered grids.
TEST(SurfaceAnalysis, AnalyticSurfacesMeshesAndClouds) {
  struct Case {
    std::string name;
    test::HeightFn f;
    double half;
  };
  const std::vector<Case> cases = {
      {"sphere r=0.05", test::SphereCap(0.05), 0.02}, {"sphere r=0.2", test::SphereCap(0.2), 0.08},
      {"sphere r=1", test::SphereCap(1.0), 0.2},      {"cylinder r=0.1", test::Cylinder(0.1), 0.05},
      {"saddle a=0.1", test::Saddle(0.1), 0.04},      {"wp1", test::WorkpieceTop(Workpiece::kWp1), 0.125},
  };
  for (const Case& c : cases) {
    for (bool mesh : {true, false}) {
      for (double jitter : {0.0, 0.3}) {
        const SurfaceSamples s = test::SampleHeightField(c.f, c.half, 81, mesh, jitter);
        const SurfaceAnalysis a = AnalyzeSurface(s, {});
        const Errors e = Compare(s, a, c.f, c.half, 0.1 * c.half);
        Report(c.name + (mesh ? " mesh" : " cloud") + (jitter > 0 ? " jitter" : ""), e);
        EXPECT_GT(e.compared, 3000) << c.name;
        // d = 4 on exact samples: the fit error is far below these bounds (see the table).
        EXPECT_LT(e.median_H, jitter > 0 ? 1e-3 : 1e-4) << c.name;
        EXPECT_LT(e.p95_H, jitter > 0 ? 1e-2 : 1e-3) << c.name;
        EXPECT_LT(e.median_normal_deg, 0.01) << c.name;
      }
    }
  }
}

// The closed block: the top is as accurate as the open surface up to one neighbourhood from the
// border; the side walls never leak in.
TEST(SurfaceAnalysis, ClosedBlockMatchesOpenTop) {
  const test::HeightFn f = test::WorkpieceTop(Workpiece::kWp2);
  const SurfaceSamples closed = MakeWorkpieceMesh(Workpiece::kWp2, {0.002, true});
  const SurfaceSamples open = MakeWorkpieceMesh(Workpiece::kWp2, {0.002, false});
  const SurfaceAnalysis ac = AnalyzeSurface(closed, {});
  const SurfaceAnalysis ao = AnalyzeSurface(open, {});
  const int n = WorkpieceGridSide(0.002);
  for (int v = 0; v < n * n; ++v) {
    ASSERT_EQ(ac.points[v].status, ao.points[v].status) << v;
    if (ao.points[v].status != SurfaceStatus::kOk) continue;
    EXPECT_NEAR(ac.points[v].frame.mean_curvature_per_m, ao.points[v].frame.mean_curvature_per_m, 1e-9);
  }
  const Errors e = Compare(closed, ac, f, 0.125, 0.008);
  Report("wp2 closed block 2 mm", e);
  EXPECT_LT(e.median_H, 1e-3);
  // Walls and bottom are not selected (normals outside the 75 deg cone).
  for (int v = n * n; v < closed.VertexCount(); ++v) {
    EXPECT_EQ(ac.points[v].status, SurfaceStatus::kNotSelected) << v;
  }
  EXPECT_EQ(ac.status_counts[static_cast<int>(SurfaceStatus::kOk)], n * n);
}

// A scan's mesh: WP2's top over 100 x 100 mm at 1 mm with 0.01 mm of Gaussian noise on the heights.
// The mesh check allows for the noise measured over the part (mesh_noise_m): before, 76 % of such a
// mesh's points were fit_off_mesh (the quadric cannot predict its neighbours' noise). An exact
// tessellation's noise is float rounding, and its check as strict as ever.
TEST(SurfaceAnalysis, NoisyMeshIsFittedNotFlagged) {
  const test::HeightFn f = test::WorkpieceTop(Workpiece::kWp2);
  SurfaceSamples mesh = test::SampleHeightField(f, 0.05, 101, true);
  const SurfaceAnalysis exact = AnalyzeSurface(mesh, {});
  EXPECT_LT(exact.mesh_noise_m, 1e-8);
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0, 1e-5);
  for (Eigen::Vector3d& p : mesh.positions_m) p.z() += noise(rng);
  const SurfaceAnalysis a = AnalyzeSurface(mesh, {});
  EXPECT_NEAR(a.mesh_noise_m, 1e-5, 2e-6);  // the fits' residual per degree of freedom
  EXPECT_LT(a.status_counts[static_cast<int>(SurfaceStatus::kFitOffMesh)], mesh.VertexCount() / 100);
  const Errors e = Compare(mesh, a, f, 0.05, 0.005);
  Report("wp2 1 mm, 0.01 mm noise", e);
  EXPECT_GT(e.compared, 8000);
  EXPECT_LT(e.median_H, 5e-3);  // measured 3.3e-3 (the noise's error, not the check's)
}

// A crease that fades out (test::FadingCrease: both sides planar, one sheet): every vertex on it is
// `crease` or has one side's values (that side's normal, H of a plane), never a fold fitted across
// it. Before vertices took their fan's sector, the rings crossed the crease inside the sheet.
TEST(SurfaceAnalysis, FadingCreaseIsNeverBlended) {
  SurfaceAnalysisOptions options;
  options.selection = Selection::kAll;
  const SurfaceSamples m = test::FadingCrease();
  const SurfaceAnalysis a = AnalyzeSurface(m, options);
  int ok = 0;
  for (int j = 2; j < 17; ++j) {  // x = 0, y from -6 to 8 mm: on the crease (sharp or continuing it)
    const SurfacePoint& p = a.points[8 + 17 * j];
    if (p.status == SurfaceStatus::kCrease) continue;
    ASSERT_EQ(p.status, SurfaceStatus::kOk) << "y " << j - 8 << " mm";
    ++ok;
    EXPECT_GT(p.frame.normal.z(), std::cos(5 * M_PI / 180)) << "y " << j - 8 << " mm: the flat side's normal";
    EXPECT_LT(std::abs(p.frame.mean_curvature_per_m), 0.5) << "y " << j - 8 << " mm: a plane's H";
  }
  EXPECT_GT(ok, 0);
}

// Translated, rotated and rescaled copies give the same SI curvatures; threads do not matter.
TEST(SurfaceAnalysis, InvarianceAndDeterminism) {
  const SurfaceSamples base = MakeWorkpieceMesh(Workpiece::kWp1, {0.005, true});
  SurfaceAnalysisOptions opt;
  opt.threads = 1;
  const SurfaceAnalysis a = AnalyzeSurface(base, opt);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  SurfaceSamples moved = base;
  for (Eigen::Vector3d& p : moved.positions_m) p = R * p + Eigen::Vector3d(0.3, -1.2, 2.0);
  SurfaceAnalysisOptions moved_opt = opt;
  moved_opt.approach = R * Eigen::Vector3d::UnitZ();
  const SurfaceAnalysis b = AnalyzeSurface(moved, moved_opt);
  SurfaceAnalysisOptions two = opt;
  two.threads = 2;
  const SurfaceAnalysis c = AnalyzeSurface(base, two);
  for (int v = 0; v < base.VertexCount(); ++v) {
    ASSERT_EQ(a.points[v].status, b.points[v].status);
    ASSERT_EQ(a.points[v].status, c.points[v].status);
    if (a.points[v].status != SurfaceStatus::kOk) continue;
    const MongeFrame& fa = a.points[v].frame;
    EXPECT_NEAR(fa.mean_curvature_per_m, b.points[v].frame.mean_curvature_per_m, 1e-6);
    EXPECT_NEAR(fa.gauss_curvature_per_m2, b.points[v].frame.gauss_curvature_per_m2, 1e-5);
    EXPECT_GT((R * fa.normal).dot(b.points[v].frame.normal), 1 - 1e-12);
    // Bit-identical on 2 threads.
    EXPECT_EQ(fa.mean_curvature_per_m, c.points[v].frame.mean_curvature_per_m);
    EXPECT_EQ(FullFrame(a.points[v]).S_C, FullFrame(c.points[v]).S_C);
  }
}

TEST(SurfaceAnalysis, StatusesForDegenerateInput) {
  SurfaceSamples cloud;
  for (int i = 0; i < 10; ++i) cloud.positions_m.emplace_back(0.001 * i, 0, 0);  // too few for d = 4
  cloud.positions_m.emplace_back(NAN, 0, 0);
  const SurfaceAnalysis a = AnalyzeSurface(cloud, {});
  EXPECT_EQ(a.points.back().status, SurfaceStatus::kNonFiniteInput);
  for (int v = 0; v < 10; ++v) EXPECT_NE(a.points[v].status, SurfaceStatus::kOk);
  EXPECT_EQ(a.status_counts[static_cast<int>(SurfaceStatus::kOk)], 0);
  SurfaceAnalysisOptions bad;
  bad.neighbours = 5;
  EXPECT_THROW(AnalyzeSurface(cloud, bad), std::invalid_argument);
}

}  // namespace
}  // namespace surfcap

namespace surfcap {
namespace {

// A noisy scan: a sphere of radius 50 mm (H = -20 1/m) sampled at 0.25 mm with 0.05 mm Gaussian
// noise along z, fitted with d = 2 on every point within a radius, subsampled to 128. Measured here with
// CGAL 5.5.1 (every run within 20 %): the median H error is about 14 sigma / (h^2 k^1.5) for spacing h and k
// points, so widening the radius at a fixed k (h grows with it) cuts the error as 1/r^2, until the bias of
// the quadric, ~(r/R)^2, takes over. Measured median relative errors are printed; the scan preset must be
// within 10 %.
TEST(SurfaceAnalysis, NoisyScanPreset) {
  const double R = 0.05, h = 0.00025, sigma = 0.00005;
  std::mt19937 rng(11);
  std::normal_distribution<double> noise(0, sigma);
  SurfaceSamples cloud;
  const int n = 81;  // 20 mm square
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = (i - n / 2) * h, y = (j - n / 2) * h;
      cloud.positions_m.emplace_back(x, y, std::sqrt(R * R - x * x - y * y) + noise(rng));
    }
  }
  // The default preset's fits show the noise in their residuals (what the job's "noisy scan"
  // warning reads, at 0.01 of the spacing); the same sphere without noise does not.
  const SurfaceAnalysis noisy_default = AnalyzeSurface(cloud, SurfaceAnalysisOptions{});
  EXPECT_GT(noisy_default.median_residual_rms_m, 0.1 * noisy_default.median_spacing_m);
  SurfaceSamples clean = cloud;
  for (Eigen::Vector3d& p : clean.positions_m) p.z() = std::sqrt(R * R - p.x() * p.x() - p.y() * p.y());
  const SurfaceAnalysis clean_default = AnalyzeSurface(clean, SurfaceAnalysisOptions{});
  EXPECT_LT(clean_default.median_residual_rms_m, 1e-4 * clean_default.median_spacing_m);
  // The default preset's scale selection sees the noise in the rings' residuals and grows the patches
  // against it: measured 13.8 (fixed rings) -> 0.19 (selected) here. Noise of 0.2 spacings is heavy
  // for a degree-4 jet on 8x the rings' radius: the scan preset's 0.044 below stays better (the job's
  // noisy-scan warning says so).
  auto median_error = [&](const SurfaceAnalysis& a) {
    std::vector<double> err;
    for (int v = 0; v < cloud.VertexCount(); ++v) {
      const Eigen::Vector3d& p = cloud.positions_m[v];
      if (std::abs(p.x()) > 0.005 || std::abs(p.y()) > 0.005 || a.points[v].status != SurfaceStatus::kOk)
        continue;
      err.push_back(std::abs(a.points[v].frame.mean_curvature_per_m + 1 / R) * R);
    }
    std::nth_element(err.begin(), err.begin() + err.size() / 2, err.end());
    return err.empty() ? INFINITY : err[err.size() / 2];
  };
  SurfaceAnalysisOptions fixed;
  fixed.select_scale = false;
  const double fixed_error = median_error(AnalyzeSurface(cloud, fixed));
  const double selected_error = median_error(noisy_default);
  std::printf("noisy sphere, default preset: median |dH|/|H| = %.3f fixed rings, %.3f with scale selection\n",
              fixed_error, selected_error);
  EXPECT_LT(selected_error, 0.3);
  EXPECT_LT(selected_error, fixed_error / 20);
  for (double spacings : {6.0, 10.0, 20.0}) {
    SurfaceAnalysisOptions o = ScanPreset();
    o.radius_in_spacings = spacings;
    const double median = median_error(AnalyzeSurface(cloud, o));
    std::printf("noisy sphere, d = 2, radius %.0f spacings (%.1f mm), 128 points: median |dH|/|H| = %.3f\n",
                spacings, spacings * h * 1e3, median);
    if (spacings == ScanPreset().radius_in_spacings) {
      EXPECT_LT(median, 0.08);  // measured 0.04
    } else if (spacings == 6) {
      EXPECT_GT(median, 0.3);  // what 6 spacings (~113 points, like 128 nearest neighbours) gives
    }
  }
}

// A scan whose noise is correlated over a few spacings (a scanner's, unlike the white noise above): a
// cylinder of R 252 mm (H -1.98 1/m) at 0.5 mm over 75 x 75 mm, its heights moved by white noise
// smoothed by three passes of the five-point average, scaled to 0.0074 spacings RMS (a real scan's
// figure), the border row left white (4x noisier, as a scan's edges are). The rings' jets partly
// follow such noise, so their residual understates it; over the ladder the residual grows, levels off
// at the noise, and grows again where the noisier border comes in: the ladder takes the plateau as the
// noise (PilotNoise). Share of the ok points 10 mm or more inside whose H is off by more than 5 % of
// 1/R + 0.5 1/m (the CAD tests' rule), measured: 1.1 %; before, when the residual's growth stopped the
// ladder at the rings, 87 %, as many as with the fixed rings.
TEST(SurfaceAnalysis, CorrelatedScanNoiseGrowsThePatches) {
  const double R = 0.252, half = 0.0375, h = 0.0005;
  const int n = 151;
  SurfaceSamples mesh = test::SampleHeightField(test::Cylinder(R), half, n, true);
  std::mt19937 rng(5);
  std::normal_distribution<double> normal(0, 1);
  std::vector<double> w(n * n);
  for (double& x : w) x = normal(rng);
  for (int pass = 0; pass < 3; ++pass) {
    std::vector<double> next = w;
    for (int j = 1; j + 1 < n; ++j) {  // the border stays white: 4x noisier, as a scan's edges are
      for (int i = 1; i + 1 < n; ++i) {
        const int k = i + j * n;
        next[k] = (w[k] + w[k - 1] + w[k + 1] + w[k - n] + w[k + n]) / 5;
      }
    }
    w = next;
  }
  double sum2 = 0;
  for (double x : w) sum2 += x * x;
  const double scale = 0.0074 * h / std::sqrt(sum2 / w.size());
  for (int k = 0; k < n * n; ++k) mesh.positions_m[k].z() += scale * w[k];
  auto wrong_share = [&](const SurfaceAnalysis& a) {
    int ok = 0, wrong = 0;
    for (int v = 0; v < mesh.VertexCount(); ++v) {
      const Eigen::Vector3d& p = mesh.positions_m[v];
      if (std::abs(p.x()) > half - 0.01 || std::abs(p.y()) > half - 0.01) continue;
      if (a.points[v].status != SurfaceStatus::kOk) continue;
      ++ok;
      wrong += std::abs(a.points[v].frame.mean_curvature_per_m + 0.5 / R) > 0.05 / R + 0.5;
    }
    return ok > 0 ? double(wrong) / ok : 1.0;
  };
  SurfaceAnalysisOptions fixed;
  fixed.select_scale = false;
  const double selected = wrong_share(AnalyzeSurface(mesh, SurfaceAnalysisOptions{}));
  const double rings = wrong_share(AnalyzeSurface(mesh, fixed));
  std::printf("correlated scan noise: H wrong on %.1f %% of the ok points (fixed rings %.1f %%)\n",
              100 * selected, 100 * rings);
  EXPECT_LT(selected, 0.08);
  EXPECT_GT(rings, 0.5);  // the case is hard: the rings alone are mostly wrong
}

// A sphere cap of radius R sampled as a mesh at spacing h over a square of half-width `half`, then
// moved `offset_m` along x and y and rounded to float32 (as an STL or PLY stores it); the median of
// ||H| - 1/R| R over the central square of half-width half / 2, with and without scale selection.
struct ScaleErrors {
  double fixed = 0, selected = 0;
  int on_selected_patches = 0;
};
ScaleErrors SphereErrorsWithAndWithoutScale(double R, double half, int n, double offset_m) {
  SurfaceSamples mesh = test::SampleHeightField(test::SphereCap(R), half, n, true);
  std::vector<Eigen::Vector2d> xy;
  for (Eigen::Vector3d& p : mesh.positions_m) {
    xy.emplace_back(p.x(), p.y());
    p = (p + Eigen::Vector3d(offset_m, offset_m, 0)).cast<float>().cast<double>();
  }
  ScaleErrors out;
  for (bool select : {false, true}) {
    SurfaceAnalysisOptions o;
    o.select_scale = select;
    const SurfaceAnalysis a = AnalyzeSurface(mesh, o);
    std::vector<double> err;
    for (int v = 0; v < mesh.VertexCount(); ++v) {
      if (std::abs(xy[v].x()) > half / 2 || std::abs(xy[v].y()) > half / 2) continue;
      EXPECT_EQ(a.points[v].status, SurfaceStatus::kOk);
      err.push_back(std::abs(std::abs(a.points[v].frame.mean_curvature_per_m) - 1 / R) * R);
    }
    std::nth_element(err.begin(), err.begin() + err.size() / 2, err.end());
    (select ? out.selected : out.fixed) = err[err.size() / 2];
    if (select) out.on_selected_patches = a.scale_selected_count;
  }
  return out;
}

// Fine float32 mesh (R 20 mm at 0.2 mm, 0.2 m from the origin, so the rounding is ~1e-8 m): the
// rings' fits see the rounding as curvature, and scale selection's larger patches cut the median
// error by more than 4 (measured: 8.7e-5 -> 1.4e-5).
TEST(SurfaceAnalysis, ScaleSelectionBeatsRoundingOnAFineFloatMesh) {
  const ScaleErrors e = SphereErrorsWithAndWithoutScale(0.02, 0.008, 81, 0.2);
  std::printf("fine float32 sphere: median relative H error %.2e fixed, %.2e with scale selection\n", e.fixed,
              e.selected);
  EXPECT_GT(e.on_selected_patches, 3000);
  EXPECT_LT(e.selected, e.fixed / 4);
}
// What tiles need: a cloud's results depend on its points near each point, not on the others nor on
// the search tree over them. A noisy sphere cap on a regular grid (its selected patches' subsamples)
// and a flat grid (distance ties everywhere, for the k nearest) are analysed alone and with 8 copies
// of themselves appended 0.5 m around them (another kd-tree, whose first cuts go through the
// original); their points' records are bit-identical. The grid and the shifts are dyadic (2^-12 m,
// 0.5 m, in x and y only) so that the copies' distances, and so the median spacing, are exactly the
// original's; under 2,000 points it is measured on every point. The original lies 0.7 m up, so that
// the largest coordinate (whose float32 rounding the fits allow for) is the same: a global value a
// tile must be given, as the median spacing.
class FarPoints : public testing::TestWithParam<double> {};  // the noise, in spacings

TEST_P(FarPoints, DoNotChangeACloudsResults) {
  const double R = 0.05, h = std::ldexp(1.0, -12), sigma = GetParam() * h;
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, sigma);
  SurfaceSamples alone;
  constexpr int n = 14;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x = (i - n / 2) * h, y = (j - n / 2) * h;
      alone.positions_m.emplace_back(x, y,
                                     0.7 + (sigma > 0 ? std::sqrt(R * R - x * x - y * y) + noise(rng) : 0.0));
    }
  }
  SurfaceSamples with_copy = alone;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      if (dx == 0 && dy == 0) continue;
      for (const Eigen::Vector3d& p : alone.positions_m)
        with_copy.positions_m.push_back(p + Eigen::Vector3d(0.5 * dx, 0.5 * dy, 0));
    }
  }
  const SurfaceAnalysis a = AnalyzeSurface(alone, SurfaceAnalysisOptions{});
  const SurfaceAnalysis b = AnalyzeSurface(with_copy, SurfaceAnalysisOptions{});
  ASSERT_EQ(a.median_spacing_m, b.median_spacing_m);
  if (sigma > 0) EXPECT_GT(a.scale_selected_count, n * n / 2);  // the selected patches are exercised
  int differing = 0;
  for (int v = 0; v < alone.VertexCount(); ++v) {
    const SurfacePoint &p = a.points[v], &q = b.points[v];
    differing += p.status != q.status || p.frame.mean_curvature_per_m != q.frame.mean_curvature_per_m ||
                 p.frame.normal != q.frame.normal || p.patch_radius_m != q.patch_radius_m ||
                 p.neighbour_count != q.neighbour_count;
  }
  EXPECT_EQ(differing, 0);
}

INSTANTIATE_TEST_SUITE_P(SurfaceAnalysis, FarPoints, testing::Values(0.05, 0.0));

// The pilots, the spread radii and the shared jets do not depend on the thread count.
TEST(SurfaceAnalysis, ScaleSelectionIsDeterministic) {
  SurfaceSamples mesh = test::SampleHeightField(test::WorkpieceTop(Workpiece::kWp2), 0.01, 81, true);
  for (Eigen::Vector3d& p : mesh.positions_m)
    p = (p + Eigen::Vector3d(0.1, 0.1, 0)).cast<float>().cast<double>();
  SurfaceAnalysisOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const SurfaceAnalysis a = AnalyzeSurface(mesh, one), b = AnalyzeSurface(mesh, two);
  EXPECT_GT(a.scale_selected_count, 1000);
  EXPECT_EQ(a.scale_selected_count, b.scale_selected_count);
  for (int v = 0; v < mesh.VertexCount(); ++v) {
    ASSERT_EQ(a.points[v].status, b.points[v].status);
    EXPECT_EQ(a.points[v].patch_radius_m, b.points[v].patch_radius_m);
    EXPECT_EQ(a.points[v].frame.mean_curvature_per_m, b.points[v].frame.mean_curvature_per_m);
  }
}

// A convex edge rounded with r 6.5 mm between two planes, tessellated as CAD systems do a fillet: long
// strips (rows about 20 mm apart, not straight) with 15 deg between the profile's vertices. The jet on
// rings of >= 32 points reaches over the tangent lines onto the planes; on this exact circle the
// one-ring's chords across the strip fit one form and replace it, so every inside vertex is right
// (the B-spline fillets of tests/cad's CrankArm.brep, whose chords fit no single form, are where
// Euler's check flags the jet instead). Right: normal within 5 deg, H within 5 % of 1/r + 0.5 1/m.
TEST(SurfaceAnalysis, CoarseFilletStripsAreRightOrFlagged) {
  const double r = 0.0065;
  struct ProfilePoint {
    double x, z, theta_deg;  // theta: the angle on the fillet, -1 on the planes
  };
  std::vector<ProfilePoint> profile = {{-0.02, 0, -1}, {-0.01, 0, -1}};
  for (int deg = 0; deg <= 90; deg += 15)
    profile.push_back({r * std::sin(deg * M_PI / 180), -r + r * std::cos(deg * M_PI / 180), double(deg)});
  profile.push_back({r, -r - 0.01, -1});
  profile.push_back({r, -r - 0.02, -1});
  constexpr int kRows = 6;  // y = 0, 20, ..., 100 mm
  SurfaceSamples mesh;
  const int n = static_cast<int>(profile.size());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> along(-0.008, 0.008);  // the tessellator's rows are not straight
  for (int j = 0; j < kRows; ++j) {
    for (const ProfilePoint& q : profile)
      mesh.positions_m.emplace_back(q.x, 0.02 * j + (j > 0 && j + 1 < kRows ? along(rng) : 0.0), q.z);
  }
  for (int j = 0; j + 1 < kRows; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i, b = a + 1, c = b + n, d = a + n;
      mesh.faces.push_back({a, b, c});
      mesh.faces.push_back({a, c, d});
    }
  }
  SurfaceAnalysisOptions options;
  options.selection = Selection::kAll;
  const SurfaceAnalysis a = AnalyzeSurface(mesh, options);
  int judged = 0, right = 0, wrong = 0;
  for (int j = 1; j + 1 < kRows; ++j) {
    for (int i = 0; i < n; ++i) {
      const double theta = profile[i].theta_deg * M_PI / 180;
      if (!(profile[i].theta_deg > 0 && profile[i].theta_deg < 90))
        continue;  // the planes, the tangent lines
      ++judged;
      const SurfacePoint& p = a.points[j * n + i];
      if (p.status != SurfaceStatus::kOk) continue;
      const Eigen::Vector3d normal(std::sin(theta), 0, std::cos(theta));
      const bool is_right = p.frame.normal.dot(normal) >= std::cos(5 * M_PI / 180) &&
                            std::abs(p.frame.mean_curvature_per_m + 0.5 / r) <= 0.05 / r + 0.5;
      (is_right ? right : wrong) += 1;
      if (!is_right)
        std::printf("  wrong: theta %.0f deg, H %.1f 1/m (exact %.1f)\n", profile[i].theta_deg,
                    p.frame.mean_curvature_per_m, -0.5 / r);
    }
  }
  std::printf("coarse fillet strips: %d judged, %d right, %d wrong but ok\n", judged, right, wrong);
  EXPECT_EQ(judged, 20);
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(right, judged);
}

// The per-point loops split into blocks (scale selection's pilots and shared jets, the points' fits)
// give every point the same bytes as one loop, on a noisy cloud (scale selection's ladders, k nearest)
// and on a coarse mesh (rings, the one-ring check, recognised primitives).
TEST(SurfaceAnalysis, BlocksOfPointsGiveTheSameResultAsOneLoop) {
  SurfaceSamples cloud = test::SampleHeightField(test::WorkpieceTop(Workpiece::kWp2), 0.02, 101, false, 0.2);
  std::mt19937 rng(3);
  std::normal_distribution<double> noise(0, 2e-5);
  for (Eigen::Vector3d& p : cloud.positions_m) p.z() += noise(rng);
  const SurfaceSamples mesh = test::SampleHeightField(test::SphereCap(0.01), 0.006, 13, true);
  for (const SurfaceSamples* samples : {static_cast<const SurfaceSamples*>(&cloud), &mesh}) {
    SurfaceAnalysisOptions options;
    const SurfaceAnalysis one = AnalyzeSurface(*samples, options);
    for (int parts : {2, 3, 7}) {
      options.share = test::SimulatedProcesses(parts);
      const SurfaceAnalysis blocks = AnalyzeSurface(*samples, options);
      EXPECT_EQ(blocks.status_counts, one.status_counts);
      EXPECT_EQ(blocks.scale_shared_jet_count, one.scale_shared_jet_count);
      EXPECT_EQ(blocks.median_residual_rms_m, one.median_residual_rms_m);
      for (int v = 0; v < samples->VertexCount(); ++v) {
        const SurfacePoint &a = one.points[v], &b = blocks.points[v];
        ASSERT_EQ(a.status, b.status) << parts << " parts, point " << v;
        EXPECT_EQ(a.frame.mean_curvature_per_m, b.frame.mean_curvature_per_m);
        EXPECT_EQ(a.frame.normal, b.frame.normal);
        EXPECT_EQ(a.patch_radius_m, b.patch_radius_m);
        EXPECT_EQ(a.on_primitive, b.on_primitive);
      }
    }
    EXPECT_GT(one.status_counts[static_cast<int>(SurfaceStatus::kOk)], samples->VertexCount() / 2);
  }
}

// Coarse mesh (R 5 mm at 0.5 mm: the rings span +-40 deg): larger patches would be truncation, and
// the ladder stops at once, so the result is the fixed one's.
TEST(SurfaceAnalysis, ScaleSelectionKeepsTheRingsOnACoarseMesh) {
  const ScaleErrors e = SphereErrorsWithAndWithoutScale(0.005, 0.003, 13, 0);
  std::printf("coarse sphere: median relative H error %.2e fixed, %.2e with scale selection\n", e.fixed,
              e.selected);
  EXPECT_LE(e.selected, e.fixed * 1.001);
}

}  // namespace
}  // namespace surfcap
