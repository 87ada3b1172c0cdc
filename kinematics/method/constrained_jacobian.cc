#include "kinematics/method/constrained_jacobian.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>

namespace surfcap {
namespace {

template <typename M>
Eigen::Matrix<double, M::ColsAtCompileTime, M::RowsAtCompileTime> PseudoInverse(const M& m) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto& s = svd.singularValues();
  const double tol = 1e-12 * std::max(m.rows(), m.cols()) * (s.size() ? s[0] : 0.0);
  Eigen::VectorXd inv(s.size());
  for (int i = 0; i < s.size(); ++i) inv[i] = s[i] > tol ? 1 / s[i] : 0;
  return svd.matrixV() * inv.asDiagonal() * svd.matrixU().transpose();
}

}  // namespace

StrongJacobians ComputeStrongJacobians(const Matrix6d& J) {
  const Matrix36d J_T = J.topRows<3>(), J_R = J.bottomRows<3>();
  const Matrix6d I = Matrix6d::Identity();
  StrongJacobians s;
  s.J_T_strong = J_T * (I - PseudoInverse(J_R) * J_R);  // eq. 48
  s.J_R_strong = J_R * (I - PseudoInverse(J_T) * J_T);  // eq. 49
  return s;
}

Matrix6d BlockInverseFromStrongJacobians(const Matrix6d& J) {
  const StrongJacobians s = ComputeStrongJacobians(J);
  Matrix6d inv;
  inv.leftCols<3>() = PseudoInverse(s.J_T_strong);
  inv.rightCols<3>() = PseudoInverse(s.J_R_strong);
  return inv;
}

Matrix63d AugmentedInverseJacobian(const Matrix6d& J, const Matrix32d& S_v_base, const Matrix32d& S_w_base) {
  // S_v^+ = (S_v^T S_v)^-1 S_v^T; projector P = S_v S_v^+ and S_C = S_w S_v^+.
  const Eigen::Matrix<double, 2, 3> S_v_pinv =
      (S_v_base.transpose() * S_v_base).inverse() * S_v_base.transpose();
  Eigen::Matrix<double, 6, 3> rhs;
  rhs.topRows<3>() = S_v_base * S_v_pinv;
  rhs.bottomRows<3>() = S_w_base * S_v_pinv;
  // J_C# = [J~_T^+ J~_R^+] [P; S_C] = J^-1 [P; S_C] (eq. 50).
  // Column by column: Eigen's triangular solves of a 6x3 right-hand side take its blocked (large-matrix)
  // path, 1.3x slower than three vector solves here.
  const Eigen::PartialPivLU<Matrix6d> lu(J);
  Matrix63d JC;
  for (int k = 0; k < 3; ++k) JC.col(k) = lu.solve(rhs.col(k));
  return JC;
}

VelocityEllipse ComputeVelocityEllipse(const Matrix63d& JC, const Eigen::Vector3d& normal_in_base) {
  // J_C# maps the normal to zero (eq. 58), so its non-zero singular values are those of J_C#
  // restricted to the tangent plane: B = J_C# [t1 t2] (6x2), whose Gram matrix G = B^T B is 2x2 and
  // has a closed-form eigen-decomposition.
  const Eigen::Vector3d n = normal_in_base.normalized();
  Eigen::Vector3d t1 = (std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY()).cross(n);
  t1.normalize();
  const Eigen::Vector3d t2 = n.cross(t1);
  const Eigen::Matrix<double, 6, 1> b1 = JC * t1, b2 = JC * t2;
  const double a = b1.squaredNorm(), b = b1.dot(b2), c = b2.squaredNorm();
  const double mean = 0.5 * (a + c), radius = std::hypot(0.5 * (a - c), b);
  const double l1 = mean + radius, l2 = std::max(0.0, mean - radius);
  // Eigenvector of l1 in (t1, t2) coordinates: the better conditioned of two equivalent forms.
  Eigen::Vector2d v(b, l1 - a);
  const Eigen::Vector2d w(l1 - c, b);
  if (w.squaredNorm() > v.squaredNorm()) v = w;
  if (!(v.squaredNorm() > 0)) v = Eigen::Vector2d(1, 0);  // a circle: any direction
  v.normalize();
  VelocityEllipse e;
  e.sigma1 = std::sqrt(l1);
  e.sigma2 = std::sqrt(l2);
  e.sigma3 = (JC * n).norm();
  e.minor_axis = v.x() * t1 + v.y() * t2;
  // Canonical signs: minor axis with a non-negative largest component, major = normal x minor.
  int k;
  e.minor_axis.cwiseAbs().maxCoeff(&k);
  if (e.minor_axis[k] < 0) e.minor_axis = -e.minor_axis;
  e.major_axis = n.cross(e.minor_axis);
  return e;
}

}  // namespace surfcap
