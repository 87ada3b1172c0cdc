#include "geometry/surface/surface_frame.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <random>

#include "geometry/surface/workpiece.h"
#include "tests/geometry/test_surfaces.h"

namespace surfcap {
namespace {

// Reference values computed independently of this code from the closed forms of
// geometry/surface/workpiece.h (~9 significant digits): tolerance 1e-6 relative.
TEST(SurfaceFrame, WorkpieceReferenceCurvatures) {
  struct Row {
    Workpiece w;
    double x, y, z, H, K, k1, k2;
  };
  const Row rows[] = {
      {Workpiece::kWp1, 0, 0, 65.241765932, -5.1376856, 24.06326, -3.6104158, -6.6649554},
      {Workpiece::kWp1, 30, -40, 47.226974331, -1.2834256, -5.4369907, 1.3781852, -3.9450363},
      {Workpiece::kWp1, -60, 20, 58.697333089, -3.5157555, 8.0035561, -1.4284174, -5.6030935},
      {Workpiece::kWp1, 100, -110, 23.407855423, 0.9316468, -1.2678909, 2.3931038, -0.52981024},
      {Workpiece::kWp2, 0, 0, 40.971731577, 1.6169229, -94.219238, 11.457333, -8.2234876},
      {Workpiece::kWp2, 30, -40, 30.289516040, 4.4566269, -126.08001, 16.537253, -7.6239995},
      {Workpiece::kWp2, -60, 20, 23.699475452, 20.932887, 403.91194, 26.78727, 15.078504},
      {Workpiece::kWp2, 100, -110, 36.276408122, -0.10661756, -0.0064573404, 0.026891408, -0.24012653},
  };
  for (const Row& r : rows) {
    const SurfaceFrame s = WorkpieceSurfaceFrame(r.w, r.x * 1e-3, r.y * 1e-3);
    const double scale = std::abs(r.k1) + std::abs(r.k2);
    EXPECT_NEAR(s.position_m.z() * 1e3, r.z, 1e-8);
    EXPECT_NEAR(s.mean_curvature_per_m, r.H, 1e-6 * scale);
    EXPECT_NEAR(s.gauss_curvature_per_m2, r.K, 1e-6 * scale * scale);
    EXPECT_NEAR(s.k1_per_m, r.k1, 1e-6 * scale);
    EXPECT_NEAR(s.k2_per_m, r.k2, 1e-6 * scale);
  }
}

// The paper's explicit parametrisation and the local Monge one give the same S_C, S_v S_v^+ and
// curvatures to rounding (1e-12 relative): the choice of parametrisation does not matter.
TEST(SurfaceFrame, MongeAndExplicitParametrisationsAgree) {
  for (Workpiece w : {Workpiece::kWp1, Workpiece::kWp2}) {
    for (int i = -4; i <= 4; ++i) {
      for (int j = -4; j <= 4; ++j) {
        const SurfaceFrame e = WorkpieceSurfaceFrame(w, i * 0.03, j * 0.03);
        const SurfaceFrame m =
            SurfaceFrameFromMonge(e.position_m, e.d1, e.d2, e.normal, e.k1_per_m, e.k2_per_m);
        const double scale = e.S_C.norm() + 1;
        EXPECT_LT((m.S_C - e.S_C).norm(), 1e-12 * scale);
        EXPECT_LT((m.S_v * m.S_v_pinv - e.S_v * e.S_v_pinv).norm(), 1e-12);
        EXPECT_NEAR(m.mean_curvature_per_m, e.mean_curvature_per_m, 1e-12 * scale);
        EXPECT_NEAR(m.gauss_curvature_per_m2, e.gauss_curvature_per_m2, 1e-12 * scale * scale);
        // In the Monge frame the forms are trivial: E = G = 1, F = M = 0, W = diag(k1, k2).
        EXPECT_NEAR(m.E, 1, 1e-15);
        EXPECT_NEAR(m.F, 0, 1e-15);
        EXPECT_NEAR(m.weingarten(0, 1), 0, 1e-12);
        // S_C's singular values are |k1| and |k2| (paper Fig. 7).
        const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3d>(e.S_C).singularValues();
        EXPECT_NEAR(sv[0], std::max(std::abs(e.k1_per_m), std::abs(e.k2_per_m)), 1e-12 * scale);
        EXPECT_NEAR(sv[1], std::min(std::abs(e.k1_per_m), std::abs(e.k2_per_m)), 1e-12 * scale);
        EXPECT_LT(sv[2], 1e-12 * scale);
      }
    }
  }
}

// First principles for S_C: moving along the surface at unit speed v, the normal turns with
// omega = n x dn/dt (eq. 35). Central differences of the exact normal, h = 1e-6 m: error ~ (h k)^2.
TEST(SurfaceFrame, SCMapsVelocityToNormalRotation) {
  for (Workpiece w : {Workpiece::kWp1, Workpiece::kWp2}) {
    for (double x : {-0.1, 0.0, 0.05}) {
      for (double y : {-0.07, 0.02, 0.11}) {
        const SurfaceFrame s = WorkpieceSurfaceFrame(w, x, y);
        for (double phi : {0.0, 1.0, 2.0}) {
          const Eigen::Vector3d v = std::cos(phi) * s.d1 + std::sin(phi) * s.d2;
          const Eigen::Vector2d step = 1e-6 * s.S_v_pinv * v;
          const Eigen::Vector3d np = WorkpieceSurfaceFrame(w, x + step.x(), y + step.y()).normal;
          const Eigen::Vector3d nm = WorkpieceSurfaceFrame(w, x - step.x(), y - step.y()).normal;
          const Eigen::Vector3d omega = s.normal.cross((np - nm) / 2e-6);
          EXPECT_LT((s.S_C * v - omega).norm(), 1e-6 * (1 + omega.norm()));
        }
      }
    }
  }
}

TEST(SurfaceFrame, SphereCylinderSaddleClosedForms) {
  for (double r : {0.01, 0.1, 1.0}) {
    const SurfaceFrame s = test::ExactFrame(test::SphereCap(r), 0.3 * r, -0.2 * r);
    EXPECT_NEAR(s.mean_curvature_per_m, -1 / r, 1e-12 / r);  // convex bump, outward normal: H < 0
    EXPECT_NEAR(s.gauss_curvature_per_m2, 1 / (r * r), 1e-12 / (r * r));
    const SurfaceFrame c = test::ExactFrame(test::Cylinder(r), 0.4 * r, 0.1);
    EXPECT_NEAR(c.k1_per_m, 0, 1e-12 / r);
    EXPECT_NEAR(c.k2_per_m, -1 / r, 1e-12 / r);
    EXPECT_NEAR(std::abs(c.d1.y()), 1, 1e-12);  // the ruling direction has k = 0
  }
  const SurfaceFrame s = test::ExactFrame(test::Saddle(0.2), 0, 0);
  EXPECT_NEAR(s.k1_per_m, 5, 1e-12);
  EXPECT_NEAR(s.k2_per_m, -5, 1e-12);
  EXPECT_NEAR(s.mean_curvature_per_m, 0, 1e-12);
}

TEST(SurfaceFrame, ParallelTangentsThrow) {
  EXPECT_THROW(SurfaceFrameFromDerivatives(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(),
                                           2 * Eigen::Vector3d::UnitX(), Eigen::Vector3d::Zero(),
                                           Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()),
               std::invalid_argument);
}

}  // namespace
}  // namespace surfcap
