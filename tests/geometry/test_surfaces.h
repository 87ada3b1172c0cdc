// Analytic test surfaces with closed-form derivatives, sampled as meshes or clouds (tests only).
#pragma once

#include <cmath>
#include <functional>
#include <random>

#include "geometry/surface/surface_frame.h"
#include "geometry/surface/surface_samples.h"
#include "geometry/surface/workpiece.h"

namespace surfcap::test {

/// z = f(x, y) with f and its partials to second order (SI).
using HeightFn = std::function<HeightDerivatives(double x, double y)>;

inline HeightFn SphereCap(double r) {
  return [r](double x, double y) {
    const double f = std::sqrt(r * r - x * x - y * y), f3 = f * f * f;
    return HeightDerivatives{f, -x / f, -y / f, -(r * r - y * y) / f3, -x * y / f3, -(r * r - x * x) / f3};
  };
}
inline HeightFn Cylinder(double r) {  // axis along y
  return [r](double x, double) {
    const double f = std::sqrt(r * r - x * x);
    return HeightDerivatives{f, -x / f, 0, -r * r / (f * f * f), 0, 0};
  };
}
inline HeightFn Saddle(double a) {
  return [a](double x, double y) {
    return HeightDerivatives{(x * x - y * y) / (2 * a), x / a, -y / a, 1 / a, 0, -1 / a};
  };
}
inline HeightFn WorkpieceTop(Workpiece w) {
  return [w](double x, double y) { return WorkpieceHeight(w, x, y); };
}
inline SurfaceFrame ExactFrame(const HeightFn& f, double x, double y) {
  const HeightDerivatives h = f(x, y);
  return SurfaceFrameFromHeightField(x, y, h.z_m, h.fx, h.fy, h.fxx, h.fxy, h.fyy);
}

/// Two triangles per cell of an n x n grid of points numbered row by row.
inline void TriangulateGrid(int n, SurfaceSamples& s) {
  for (int j = 0; j + 1 < n; ++j) {
    for (int i = 0; i + 1 < n; ++i) {
      const int a = i + j * n;
      s.faces.push_back({a, a + 1, a + 1 + n});
      s.faces.push_back({a, a + 1 + n, a + n});
    }
  }
}

/// A grid of n x n points over [-half, half]^2 at spacing 2 half / (n - 1), optionally jittered in
/// x, y by up to `jitter` spacings; triangulated when `mesh`.
inline SurfaceSamples SampleHeightField(const HeightFn& f, double half, int n, bool mesh, double jitter = 0,
                                        unsigned seed = 1) {
  SurfaceSamples s;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  const double h = 2 * half / (n - 1);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      double x = -half + i * h, y = -half + j * h;
      if (jitter > 0 && i > 0 && j > 0 && i < n - 1 && j < n - 1) {
        x += jitter * h * u(rng);
        y += jitter * h * u(rng);
      }
      s.positions_m.emplace_back(x, y, f(x, y).z_m);
    }
  }
  if (mesh) TriangulateGrid(n, s);
  return s;
}

/// A crease that fades out: a grid of 1 mm over [-8, 8]^2 mm, flat for x <= 0, and for x > 0 a plane
/// through the y axis tilted by 40 deg where y >= 0, the tilt falling linearly to 10 deg at y = -8 mm.
/// The edges along x = 0 turn by more than 30 deg for y above about -2.7 mm, by 20-30 deg (near
/// sharp, continuing the crease) down to about -5.3 mm, and by less below, so the two sides are one
/// sheet, joined round the crease's end (at y = -6 mm).
inline SurfaceSamples FadingCrease() {
  auto tilt_rad = [](double y_mm) { return (y_mm >= 0 ? 40 : 40 + 30 * y_mm / 8) * M_PI / 180; };
  SurfaceSamples s;
  const int n = 17;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const double x_mm = i - 8.0, y_mm = j - 8.0;
      const double z_mm = x_mm > 0 ? x_mm * std::tan(tilt_rad(y_mm)) : 0;
      s.positions_m.emplace_back(1e-3 * x_mm, 1e-3 * y_mm, 1e-3 * z_mm);
    }
  }
  TriangulateGrid(n, s);
  return s;
}

}  // namespace surfcap::test
