#include "geometry/paths/blended_frame.h"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace surfcap {

std::optional<SurfaceFrame> BlendedFrame(const Eigen::Vector3d& p, const std::vector<SurfaceFrame>& frames,
                                         const std::vector<int>& near, int nearest, const BlendOptions& options) {
  const double r2 = options.radius_m * options.radius_m;
  const double min_cos = std::cos(options.max_normal_angle_deg * M_PI / 180);
  const Eigen::Vector3d& reference = frames[nearest].normal;
  double weight = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero(), normal = Eigen::Vector3d::Zero();
  Eigen::Matrix3d shape = Eigen::Matrix3d::Zero();
  for (int i : near) {
    const SurfaceFrame& f = frames[i];
    const Eigen::Vector3d delta = p - f.position_m;
    const double d2 = delta.squaredNorm();
    if (d2 >= r2 || f.normal.dot(reference) < min_cos) continue;
    const double w = (1 - d2 / r2) * (1 - d2 / r2);
    // The sample's quadric above p: tangent coordinates u, v; height and normal there.
    const double u = delta.dot(f.d1), v = delta.dot(f.d2);
    const double height = 0.5 * (f.k1_per_m * u * u + f.k2_per_m * v * v);
    position += w * (f.position_m + u * f.d1 + v * f.d2 + height * f.normal);
    normal += w * (f.normal - f.k1_per_m * u * f.d1 - f.k2_per_m * v * f.d2).normalized();
    shape += w * (f.k1_per_m * f.d1 * f.d1.transpose() + f.k2_per_m * f.d2 * f.d2.transpose());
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
  Eigen::Vector3d d1 = (tangent * eigen.eigenvectors().col(first)).normalized();
  const Eigen::Vector3d d2 = normal.cross(d1);
  return SurfaceFrameFromMonge(position, d1, d2, normal, eigen.eigenvalues()[first], eigen.eigenvalues()[second]);
}

}  // namespace surfcap
