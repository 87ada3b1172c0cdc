#include "geometry/paths/blended_frame.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace surfcap {

namespace {

// A sample's surface above p: the point, its normal and its shape operator k1 d1 d1^T + k2 d2 d2^T.
struct LocalSurface {
  Eigen::Vector3d position, normal;
  Eigen::Matrix3d shape;
};

LocalSurface Quadric(const SurfaceFrame& f, const Eigen::Vector3d& p) {
  const Eigen::Vector3d delta = p - f.position_m;
  const double u = delta.dot(f.d1), v = delta.dot(f.d2);
  const double height = 0.5 * (f.k1_per_m * u * u + f.k2_per_m * v * v);
  return {f.position_m + u * f.d1 + v * f.d2 + height * f.normal,
          (f.normal - f.k1_per_m * u * f.d1 - f.k2_per_m * v * f.d2).normalized(),
          f.k1_per_m * f.d1 * f.d1.transpose() + f.k2_per_m * f.d2 * f.d2.transpose()};
}

// The weighted average of `local(i)` over the samples within the radius (and facing like the nearest),
// as a frame on the averaged tangent plane.
template <typename Local>
std::optional<SurfaceFrame> Blend(const Eigen::Vector3d& p, const std::vector<SurfaceFrame>& frames,
                                  const std::vector<int>& near, int nearest, const BlendOptions& options, Local local) {
  const double r2 = options.radius_m * options.radius_m;
  const double min_cos = std::cos(options.max_normal_angle_deg * M_PI / 180);
  const Eigen::Vector3d& reference = frames[nearest].normal;
  double weight = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
  Eigen::Matrix3d shape = Eigen::Matrix3d::Zero();
  for (int i : near) {
    const SurfaceFrame& f = frames[i];
    const double d2 = (p - f.position_m).squaredNorm();
    if (d2 >= r2 || f.normal.dot(reference) < min_cos) continue;
    const double w = (1 - d2 / r2) * (1 - d2 / r2);
    const LocalSurface s = local(i);
    position += w * s.position;
    normal += w * s.normal;
    shape += w * s.shape;
    weight += w;
  }
  if (!(weight > 0)) return std::nullopt;
  position /= weight;
  normal.normalize();
  // The averaged shape operator on the blended tangent plane: its two eigenpairs there.
  const Eigen::Matrix3d tangent = Eigen::Matrix3d::Identity() - normal * normal.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(tangent * (shape / weight) * tangent);
  int along_normal = 0;
  (eigen.eigenvectors().transpose() * normal).cwiseAbs().maxCoeff(&along_normal);
  int first = -1, second = -1;
  for (int k = 2; k >= 0; --k) {  // eigenvalues ascend: the larger first
    if (k == along_normal) continue;
    (first < 0 ? first : second) = k;
  }
  const Eigen::Vector3d d1 = (tangent * eigen.eigenvectors().col(first)).normalized();
  const Eigen::Vector3d d2 = normal.cross(d1);
  return SurfaceFrameFromMonge(position, d1, d2, normal, eigen.eigenvalues()[first], eigen.eigenvalues()[second]);
}

}  // namespace

std::optional<SurfaceFrame> BlendedFrame(const Eigen::Vector3d& p, const std::vector<SurfaceFrame>& frames,
                                         const std::vector<int>& near, int nearest, const BlendOptions& options) {
  return Blend(p, frames, near, nearest, options, [&](int i) { return Quadric(frames[i], p); });
}

std::optional<SurfaceFrame> BlendedJetFrame(const Eigen::Vector3d& p, const std::vector<SurfaceFrame>& frames,
                                            const std::vector<const JetPolynomial*>& jets, const std::vector<int>& near,
                                            int nearest, const BlendOptions& options) {
  // A jet evaluated off its patch (at a boundary of the analysed surface, where its samples lie on one
  // side) can run away from the surface (on WP2's mesh, by metres at the top's rim): where it leaves the
  // sample's own quadric by more than a quarter of the blending radius or turns its normal by more
  // than 10 deg, the quadric stands. (Inside, the two differ by the quadric's own error: up to ~3 deg
  // and 50 um 1.5 spacings from a sample where WP2's curvature changes fastest.)
  const double max_apart_m = 0.25 * options.radius_m, min_cos = std::cos(10 * M_PI / 180);
  return Blend(p, frames, near, nearest, options, [&](int i) {
    const LocalSurface quadric = Quadric(frames[i], p);
    const JetPolynomial* jet = jets[i];
    if (!jet || jet->at_origin.status != JetFitStatus::kOk) return quadric;
    const JetFitResult r = EvaluateJet(*jet, p, frames[i].normal);
    if (r.status != JetFitStatus::kOk || !r.normal.allFinite() || !r.origin_m.allFinite() ||
        (r.origin_m - quadric.position).norm() > max_apart_m || r.normal.dot(quadric.normal) < min_cos)
      return quadric;
    return LocalSurface{r.origin_m, r.normal,
                        r.k1_per_m * r.d1 * r.d1.transpose() + r.k2_per_m * r.d2 * r.d2.transpose()};
  });
}

JetPolynomial SampleJet(const std::vector<Eigen::Vector3d>& positions_m, const std::vector<Eigen::Vector3d>& normals,
                        const NearestSurfacePoint& index, int i, double radius_m) {
  constexpr int kMaxPoints = 48;
  const double min_cos = std::cos(35 * M_PI / 180);
  std::vector<std::pair<double, int>> near;
  for (int j : index.AllWithin(positions_m[i], radius_m)) {
    if (j != i && normals[j].dot(normals[i]) >= min_cos) near.emplace_back((positions_m[j] - positions_m[i]).squaredNorm(), j);
  }
  std::sort(near.begin(), near.end());
  std::vector<Eigen::Vector3d> points{positions_m[i]};
  for (size_t k = 0; k < near.size() && points.size() < kMaxPoints; ++k) points.push_back(positions_m[near[k].second]);
  JetFitOptions options;
  options.fitter = JetFitter::kNative;
  options.jet_degree = 4;
  if (static_cast<int>(points.size()) < 2 * JetCoefficientCount(options.jet_degree)) {
    JetPolynomial none;  // too few points to trust the jet between them: the quadric stands
    none.at_origin.status = JetFitStatus::kTooFewNeighbours;
    return none;
  }
  return FitJetPolynomial(points, normals[i], options);
}

}  // namespace surfcap
