#include "geometry/fit/fit_plausibility.h"

#include <algorithm>
#include <cmath>

namespace surfcap {
namespace {

double Angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

bool NormalOffMesh(const JetFitResult& fit, const FitContext& c, const FitPlausibilityOptions& options) {
  if (!(c.vertex_normal.squaredNorm() > 0) || c.face_normals.empty()) return false;
  double spread = 0;  // the widest incident face's angle from the vertex normal
  for (const Eigen::Vector3d& f : c.face_normals) spread = std::max(spread, Angle(f, c.vertex_normal));
  return Angle(fit.normal, c.vertex_normal) > spread + options.normal_margin_deg * M_PI / 180;
}

// Along each principal direction, how many of its curvature radii the points reach (a strip may be
// long along a ruling, where the radius is infinite).
double Reach(const JetFitResult& fit, const Eigen::Vector3d& origin,
             const std::vector<Eigen::Vector3d>& points) {
  double reach = 0;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d d = p - origin;
    reach = std::max({reach, std::abs(d.dot(fit.d1) * fit.k1_per_m), std::abs(d.dot(fit.d2) * fit.k2_per_m)});
  }
  return reach;
}

bool ShapeOffMesh(const JetFitResult& fit, const FitContext& c, const FitPlausibilityOptions& options) {
  const double k_max = std::max(std::abs(fit.k1_per_m), std::abs(fit.k2_per_m));
  for (const Eigen::Vector3d& q : c.mesh_neighbours_m) {
    const Eigen::Vector3d d = q - c.position_m;
    const double x1 = d.dot(fit.d1), x2 = d.dot(fit.d2), height = d.dot(fit.normal);
    const double fitted = 0.5 * (fit.k1_per_m * x1 * x1 + fit.k2_per_m * x2 * x2);
    const double allowed = options.height_mismatch * std::max(std::abs(height), std::abs(fitted)) +
                           options.height_floor * 0.5 * k_max * (x1 * x1 + x2 * x2) +
                           options.height_floor_slope * d.norm() + options.noise_sigmas * c.noise_m;
    if (std::abs(height - fitted) > allowed) return true;
  }
  return false;
}

}  // namespace

FitDoubt CheckFitPlausibility(const JetFitResult& fit, const FitContext& context,
                              const FitPlausibilityOptions& options) {
  if (NormalOffMesh(fit, context, options)) return FitDoubt::kNormalOffMesh;
  if (context.neighbourhood_m &&
      Reach(fit, context.position_m, *context.neighbourhood_m) > options.max_reach_in_radii)
    return FitDoubt::kPatchBeyondRadius;
  if (ShapeOffMesh(fit, context, options)) return FitDoubt::kShapeOffMesh;
  return FitDoubt::kNone;
}

}  // namespace surfcap
