#include "pipeline/outputs/top_view.h"

#include <algorithm>
#include <cmath>
#include <limits>


namespace surfcap {
namespace {

struct Image {
  int w, h;
  std::vector<std::uint32_t> argb;
  std::vector<float> depth;
  Image(int w_, int h_)
      : w(w_),
        h(h_),
        argb(static_cast<size_t>(w_) * h_, 0),
        depth(static_cast<size_t>(w_) * h_, -std::numeric_limits<float>::infinity()) {}
  void Set(int x, int y, const std::array<double, 3>& c) {
    if (x < 0 || y < 0 || x >= w || y >= h) return;
    std::uint32_t pixel = 0xff000000u;
    for (int k = 0; k < 3; ++k)
      pixel |= static_cast<std::uint32_t>(std::clamp(c[k], 0.0, 255.0)) << (16 - 8 * k);
    argb[static_cast<size_t>(y) * w + x] = pixel;
  }
};

struct Projector {
  Eigen::Vector3d e1, e2, towards_viewer;
  double scale = 1, u0 = 0, v0 = 0;
  int size = 800;
  Eigen::Vector3d Project(const Eigen::Vector3f& p) const {
    const Eigen::Vector3d q = p.cast<double>();
    return {(q.dot(e1) - u0) * scale, size - (q.dot(e2) - v0) * scale,
            q.dot(towards_viewer)};
  }
};

// Fills the pixels whose centres lie in the triangle (barycentric colour, depth test). The barycentric
// weights are affine in the pixel centre: evaluated as w = A x + B y + C, with the bounding box
// limited to the pixel centres it contains (a dense mesh has about one triangle per pixel).
void FillTriangle(Image& img, const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                  const std::array<std::array<double, 3>, 3>& colour) {
  const double area = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
  if (!(std::abs(area) >= 1e-12)) return;
  const double lo_x = std::min({a.x(), b.x(), c.x()}), hi_x = std::max({a.x(), b.x(), c.x()});
  const double lo_y = std::min({a.y(), b.y(), c.y()}), hi_y = std::max({a.y(), b.y(), c.y()});
  // Pixel x has its centre at x + 0.5 (a margin of 1e-9 px keeps centres on an edge, as below).
  const int x0 = std::max(0, static_cast<int>(std::ceil(lo_x - 0.5 - 1e-9)));
  const int x1 = std::min(img.w - 1, static_cast<int>(std::floor(hi_x - 0.5 + 1e-9)));
  const int y0 = std::max(0, static_cast<int>(std::ceil(lo_y - 0.5 - 1e-9)));
  const int y1 = std::min(img.h - 1, static_cast<int>(std::floor(hi_y - 0.5 + 1e-9)));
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
      const float z = static_cast<float>(w0 * a.z() + w1 * b.z() + w2 * c.z());
      float& d = img.depth[static_cast<size_t>(y) * img.w + x];
      if (z < d) continue;
      d = z;
      img.Set(x, y,
              {w0 * colour[0][0] + w1 * colour[1][0] + w2 * colour[2][0],
               w0 * colour[0][1] + w1 * colour[1][1] + w2 * colour[2][1],
               w0 * colour[0][2] + w1 * colour[1][2] + w2 * colour[2][2]});
    }
  }
}

void Draw(Image& img, const Projector& pr, const PlyMesh& m, bool shade) {
  std::vector<Eigen::Vector3d> p(m.positions.size());
  std::vector<std::array<double, 3>> c(m.positions.size());
  for (size_t i = 0; i < m.positions.size(); ++i) {
    p[i] = pr.Project(m.positions[i]);
    const double light =
        shade ? 0.55 + 0.45 * std::abs(m.normals[i].cast<double>().dot(pr.towards_viewer)) : 1.0;
    for (int k = 0; k < 3; ++k) c[i][k] = m.colours[i][k] * light;
  }
  if (m.faces.empty()) {
    for (size_t i = 0; i < p.size(); ++i) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx)
          img.Set(static_cast<int>(p[i].x()) + dx, static_cast<int>(p[i].y()) + dy, c[i]);
      }
    }
    return;
  }
  for (const auto& f : m.faces) FillTriangle(img, p[f[0]], p[f[1]], p[f[2]], {c[f[0]], c[f[1]], c[f[2]]});
}

}  // namespace

TopView RenderTopView(const PlyMesh& surface, const std::vector<const PlyMesh*>& overlays,
                      const TopViewOptions& options) {
  Projector pr;
  pr.size = options.size_px;
  const Eigen::Vector3d d = options.view_direction.normalized();
  pr.towards_viewer = -d;
  Eigen::Vector3d x = Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(d) * d;
  if (x.norm() < 1e-6) x = Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitY().dot(d) * d;
  pr.e1 = x.normalized();
  pr.e2 = pr.towards_viewer.cross(pr.e1);
  double umin = 1e300, umax = -1e300, vmin = 1e300, vmax = -1e300;
  for (const Eigen::Vector3f& p : surface.positions) {
    const Eigen::Vector3d q = p.cast<double>();
    umin = std::min(umin, q.dot(pr.e1));
    umax = std::max(umax, q.dot(pr.e1));
    vmin = std::min(vmin, q.dot(pr.e2));
    vmax = std::max(vmax, q.dot(pr.e2));
  }
  if (surface.positions.empty()) umin = vmin = 0, umax = vmax = 1;
  // A 4 % border so that the part does not touch the axes.
  const double extent = 1.04 * std::max({umax - umin, vmax - vmin, 1e-12});
  pr.scale = pr.size / extent;
  pr.u0 = umin - 0.5 * (extent - (umax - umin));
  pr.v0 = vmin - 0.5 * (extent - (vmax - vmin));
  Image img(pr.size, pr.size);
  Draw(img, pr, surface, true);
  for (const PlyMesh* o : overlays) Draw(img, pr, *o, false);
  TopView view;
  view.raster = {img.w, img.h, std::move(img.argb)};
  view.right = pr.e1;
  view.up = pr.e2;
  view.right_lo = pr.u0;
  view.right_hi = pr.u0 + extent;
  view.up_lo = pr.v0;
  view.up_hi = pr.v0 + extent;
  return view;
}

}  // namespace surfcap
