#include "pipeline/outputs/top_view.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace surfcap {
namespace {

// Part-frame point -> pixel x, pixel y (down), depth (towards the viewer).
struct Projector {
  Eigen::Vector3d e1, e2, towards_viewer;
  double scale = 1, u0 = 0, v0 = 0;
  int size = 800;
  Eigen::Vector3d Project(const Eigen::Vector3f& p) const {
    const Eigen::Vector3d q = p.cast<double>();
    return {(q.dot(e1) - u0) * scale, size - (q.dot(e2) - v0) * scale, q.dot(towards_viewer)};
  }
};

// Calls pixel(x, y, w0, w1, w2, z) for the pixels of a w x h image whose centres lie in the
// triangle, with their barycentric weights and interpolated depth. The weights are affine in the pixel
// centre: evaluated as w = A x + B y + C, with the bounding box limited to the pixel centres it contains
// (a dense mesh has about one triangle per pixel).
template <typename Pixel>
void ScanTriangle(int w, int h, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  const Pixel& pixel) {
  const double area = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
  if (!(std::abs(area) >= 1e-12)) return;
  const double lo_x = std::min({a.x(), b.x(), c.x()}), hi_x = std::max({a.x(), b.x(), c.x()});
  const double lo_y = std::min({a.y(), b.y(), c.y()}), hi_y = std::max({a.y(), b.y(), c.y()});
  // Pixel x has its centre at x + 0.5 (a margin of 1e-9 px keeps centres on an edge, as below).
  const int x0 = std::max(0, static_cast<int>(std::ceil(lo_x - 0.5 - 1e-9)));
  const int x1 = std::min(w - 1, static_cast<int>(std::floor(hi_x - 0.5 + 1e-9)));
  const int y0 = std::max(0, static_cast<int>(std::ceil(lo_y - 0.5 - 1e-9)));
  const int y1 = std::min(h - 1, static_cast<int>(std::floor(hi_y - 0.5 + 1e-9)));
  if (x0 > x1 || y0 > y1) return;
  const double inv = 1 / area;
  // w0 = ((b - p) x (c - p)) / area and w1 = ((c - p) x (a - p)) / area, expanded in p = (px, py).
  const double A0 = (b.y() - c.y()) * inv, B0 = (c.x() - b.x()) * inv,
               C0 = (b.x() * c.y() - c.x() * b.y()) * inv;
  const double A1 = (c.y() - a.y()) * inv, B1 = (a.x() - c.x()) * inv,
               C1 = (c.x() * a.y() - a.x() * c.y()) * inv;
  const double A[3] = {A0, A1, -A0 - A1};
  for (int y = y0; y <= y1; ++y) {
    const double py = y + 0.5;
    // On this row each weight is affine in px: w_i = A_i px + R_i >= -1e-9 bounds px on one side. The
    // span of pixel centres inside the triangle is the intersection (long thin triangles, such as a
    // fan-triangulated bottom seen edge-on, would otherwise cost their whole bounding box).
    const double R[3] = {B0 * py + C0, B1 * py + C1, 1 - (B0 + B1) * py - C0 - C1};
    double lo = x0 + 0.5, hi = x1 + 0.5;
    for (int i = 0; i < 3; ++i) {
      if (A[i] > 0) {
        lo = std::max(lo, (-1e-9 - R[i]) / A[i]);
      } else if (A[i] < 0) {
        hi = std::min(hi, (-1e-9 - R[i]) / A[i]);
      } else if (R[i] < -1e-9) {
        hi = lo - 1;  // this row is outside
      }
    }
    if (!(lo <= hi)) continue;
    // Pixel centres x + 0.5 in [lo, hi], widened by one pixel each side against rounding: the test
    // below decides.
    const int xs = std::max(x0, static_cast<int>(std::ceil(lo - 0.5)) - 1);
    const int xe = std::min(x1, static_cast<int>(std::floor(hi - 0.5)) + 1);
    for (int x = xs; x <= xe; ++x) {
      const double px = x + 0.5;
      const double w0 = A0 * px + B0 * py + C0, w1 = A1 * px + B1 * py + C1, w2 = 1 - w0 - w1;
      if (w0 < -1e-9 || w1 < -1e-9 || w2 < -1e-9) continue;
      pixel(x, y, w0, w1, w2, static_cast<float>(w0 * a.z() + w1 * b.z() + w2 * c.z()));
    }
  }
}

std::uint32_t Argb(double r, double g, double b) {
  const auto channel = [](double v) { return static_cast<std::uint32_t>(std::clamp(v, 0.0, 255.0)); };
  return 0xff000000u | channel(r) << 16 | channel(g) << 8 | channel(b);
}

Projector ProjectorOf(const SurfaceView& v) {
  Projector pr;
  pr.e1 = v.right;
  pr.e2 = v.up;
  pr.towards_viewer = v.towards_viewer;
  pr.size = v.size;
  pr.scale = v.size / (v.right_hi - v.right_lo);
  pr.u0 = v.right_lo;
  pr.v0 = v.up_lo;
  return pr;
}

// An overlay in its own colours, unlit, where it is nearer than what `depth` holds.
void DrawOverlay(std::vector<std::uint32_t>& argb, std::vector<float>& depth, int size, const Projector& pr,
                 const PlyMesh& m) {
  std::vector<Eigen::Vector3d> p(m.positions.size());
  for (size_t i = 0; i < p.size(); ++i) p[i] = pr.Project(m.positions[i]);
  for (const auto& f : m.faces) {
    const Rgba &ca = m.colours[f[0]], &cb = m.colours[f[1]], &cc = m.colours[f[2]];
    ScanTriangle(size, size, p[f[0]], p[f[1]], p[f[2]],
                 [&](int x, int y, double w0, double w1, double w2, float z) {
                   const size_t at = static_cast<size_t>(y) * size + x;
                   if (z < depth[at]) return;
                   depth[at] = z;
                   argb[at] = Argb(w0 * ca[0] + w1 * cb[0] + w2 * cc[0], w0 * ca[1] + w1 * cb[1] + w2 * cc[1],
                                   w0 * ca[2] + w1 * cb[2] + w2 * cc[2]);
                 });
  }
}

}  // namespace

SurfaceView RasteriseSurface(const PlyMesh& surface, const TopViewOptions& options) {
  SurfaceView v;
  v.size = options.size_px;
  const Eigen::Vector3d d = options.view_direction.normalized();
  v.towards_viewer = -d;
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(d) * d;
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY().dot(d) * d;
  v.right = x.normalized();
  v.up = v.towards_viewer.cross(v.right);
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Eigen::Vector3f& p : surface.positions) {
    const Eigen::Vector3d q = p.cast<double>();
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
    umin = std::min(umin, q.dot(v.right));
    umax = std::max(umax, q.dot(v.right));
    vmin = std::min(vmin, q.dot(v.up));
    vmax = std::max(vmax, q.dot(v.up));
  }
  if (surface.positions.empty()) umin = vmin = 0, umax = vmax = 1, lo = hi = Eigen::Vector3d::Zero();
  v.centre = 0.5 * (lo + hi);
  // A 4 % border so that the part does not touch the axes.
  const double extent = 1.04 * std::max({umax - umin, vmax - vmin, 1e-12});
  v.right_lo = umin - 0.5 * (extent - (umax - umin));
  v.right_hi = v.right_lo + extent;
  v.up_lo = vmin - 0.5 * (extent - (vmax - vmin));
  v.up_hi = v.up_lo + extent;
  const Projector pr = ProjectorOf(v);

  const size_t pixels = static_cast<size_t>(v.size) * v.size;
  v.element.assign(pixels, -1);
  v.w0.assign(pixels, 0);
  v.w1.assign(pixels, 0);
  v.depth.assign(pixels, -std::numeric_limits<float>::infinity());
  v.vertex_count = static_cast<int>(surface.positions.size());
  v.light.resize(surface.positions.size());
  std::vector<Eigen::Vector3d> p(surface.positions.size());
  for (size_t i = 0; i < p.size(); ++i) {
    p[i] = pr.Project(surface.positions[i]);
    v.light[i] = static_cast<float>(0.55 + 0.45 * std::abs(surface.normals[i].cast<double>().dot(v.towards_viewer)));
  }
  v.faces = surface.faces;
  v.cloud = surface.faces.empty();
  if (v.cloud) {
    for (size_t i = 0; i < p.size(); ++i) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int px = static_cast<int>(p[i].x()) + dx, py = static_cast<int>(p[i].y()) + dy;
          if (px < 0 || py < 0 || px >= v.size || py >= v.size) continue;
          const size_t at = static_cast<size_t>(py) * v.size + px;
          if (p[i].z() < v.depth[at]) continue;
          v.depth[at] = static_cast<float>(p[i].z());
          v.element[at] = static_cast<int>(i);
        }
      }
    }
    return v;
  }
  for (size_t f = 0; f < surface.faces.size(); ++f) {
    const auto& t = surface.faces[f];
    ScanTriangle(v.size, v.size, p[t[0]], p[t[1]], p[t[2]], [&](int x, int y, double w0, double w1, double, float z) {
      const size_t at = static_cast<size_t>(y) * v.size + x;
      if (z < v.depth[at]) return;
      v.depth[at] = z;
      v.element[at] = static_cast<int>(f);
      v.w0[at] = static_cast<float>(w0);
      v.w1[at] = static_cast<float>(w1);
    });
  }
  return v;
}

TopView ShadeTopView(const SurfaceView& v, const std::vector<Rgba>& colours,
                     const std::vector<const PlyMesh*>& overlays) {
  TopView out;
  out.raster.width = out.raster.height = v.size;
  out.raster.argb.assign(static_cast<size_t>(v.size) * v.size, 0);
  std::vector<std::uint32_t>& argb = out.raster.argb;
  for (size_t at = 0; at < argb.size(); ++at) {
    const int e = v.element[at];
    if (e < 0) continue;
    if (v.cloud) {
      const Rgba& c = colours[e];
      argb[at] = Argb(c[0] * v.light[e], c[1] * v.light[e], c[2] * v.light[e]);
      continue;
    }
    const auto& f = v.faces[e];
    const double w[3] = {v.w0[at], v.w1[at], 1.0 - v.w0[at] - v.w1[at]};
    double rgb[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      const Rgba& c = colours[f[k]];
      const double lit = w[k] * v.light[f[k]];
      for (int ch = 0; ch < 3; ++ch) rgb[ch] += lit * c[ch];
    }
    argb[at] = Argb(rgb[0], rgb[1], rgb[2]);
  }
  if (!overlays.empty()) {
    std::vector<float> depth = v.depth;
    const Projector pr = ProjectorOf(v);
    for (const PlyMesh* o : overlays) DrawOverlay(argb, depth, v.size, pr, *o);
  }
  out.right = v.right;
  out.up = v.up;
  out.right_lo = v.right_lo;
  out.right_hi = v.right_hi;
  out.up_lo = v.up_lo;
  out.up_hi = v.up_hi;
  return out;
}

TopView RenderTopView(const PlyMesh& surface, const std::vector<const PlyMesh*>& overlays,
                      const TopViewOptions& options) {
  return ShadeTopView(RasteriseSurface(surface, options), surface.colours, overlays);
}

}  // namespace surfcap
