#include "geometry/analysis/curvature_agreement.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace surfcap {
namespace {

double Rank(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

}  // namespace

CurvatureAgreement CompareCurvature(const SurfaceAnalysis& analysis, const SurfaceAnalysis& reference) {
  CurvatureAgreement out;
  std::vector<double> dH, angle_deg;
  const size_t n = std::min(analysis.points.size(), reference.points.size());
  for (size_t v = 0; v < n; ++v) {
    const SurfacePoint &a = analysis.points[v], &r = reference.points[v];
    if (r.status != SurfaceStatus::kOk) continue;
    if (a.status != SurfaceStatus::kOk) {
      ++out.failed;
      continue;
    }
    out.max_abs_H_per_m = std::max(out.max_abs_H_per_m, std::abs(r.frame.mean_curvature_per_m));
    dH.push_back(std::abs(a.frame.mean_curvature_per_m - r.frame.mean_curvature_per_m));
    const double c = std::clamp(a.frame.normal.dot(r.frame.normal), -1.0, 1.0);
    angle_deg.push_back(std::acos(c) * 180 / M_PI);
  }
  out.points = static_cast<int>(dH.size());
  const double scale = out.max_abs_H_per_m > 0 ? out.max_abs_H_per_m : 1;
  for (double& d : dH) d /= scale;
  out.H_median = Rank(dH, 0.5);
  out.H_p95 = Rank(dH, 0.95);
  out.normal_median_deg = Rank(angle_deg, 0.5);
  out.normal_p95_deg = Rank(angle_deg, 0.95);
  return out;
}

WorkpieceCurvatureError CompareWithWorkpiece(Workpiece w, const std::vector<Eigen::Vector3d>& positions_m,
                                             const std::vector<double>& H_per_m, double margin_m) {
  WorkpieceCurvatureError out;
  std::vector<double> dH;
  const double inside = kWorkpieceHalfWidth_m - margin_m;
  for (size_t v = 0; v < positions_m.size() && v < H_per_m.size(); ++v) {
    const Eigen::Vector3d& p = positions_m[v];
    if (!(std::abs(p.x()) <= inside && std::abs(p.y()) <= inside)) continue;
    if (!(std::abs(p.z() - WorkpieceHeight(w, p.x(), p.y()).z_m) < 1e-6)) continue;  // a side or the bottom
    if (!std::isfinite(H_per_m[v])) {
      ++out.missing;
      continue;
    }
    const double exact = WorkpieceSurfaceFrame(w, p.x(), p.y()).mean_curvature_per_m;
    out.max_abs_H_per_m = std::max(out.max_abs_H_per_m, std::abs(exact));
    dH.push_back(std::abs(H_per_m[v] - exact));
  }
  out.points = static_cast<int>(dH.size());
  const double scale = out.max_abs_H_per_m > 0 ? out.max_abs_H_per_m : 1;
  for (double& d : dH) d /= scale;
  out.H_median = Rank(dH, 0.5);
  out.H_p95 = Rank(dH, 0.95);
  return out;
}

}  // namespace surfcap
