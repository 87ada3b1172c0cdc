#include "kinematics/chain/numerical_inverse_kinematics.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

#include "kinematics/chain/halton_sequence.h"

namespace surfcap {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

double WrapToPi(double x) { return std::remainder(x, 2 * M_PI); }

// Flange pose error, base axes: position (m) and rotation vector of R_target R^T (rad).
Vector6d PoseError(const Eigen::Isometry3d& target, const Eigen::Isometry3d& actual) {
  Vector6d e;
  e.head<3>() = target.translation() - actual.translation();
  const Eigen::AngleAxisd aa(target.linear() * actual.linear().transpose());
  e.tail<3>() = aa.angle() * aa.axis();
  return e;
}

bool Converged(const Vector6d& e, double tolerance) {
  return e.head<3>().norm() <= tolerance && e.tail<3>().norm() <= tolerance;
}

// Levenberg-Marquardt from q: true with q the solution if it converges.
bool Solve(const JointChain& chain, const Eigen::Isometry3d& target, const NumericalIkOptions& options,
           Vector6d& q) {
  ChainFrames f = EvaluateChain(chain, q);
  Vector6d e = PoseError(target, f.base_from_flange);
  double cost = e.squaredNorm(), lambda = 1e-3;
  for (int it = 0; it < options.max_iterations; ++it) {
    if (Converged(e, options.tolerance)) return true;
    if (it == options.stall_iterations && cost > options.stall_error_m * options.stall_error_m) return false;
    const Matrix6d J = JacobianAtPoint(f.axis_in_base, f.point_in_base, f.base_from_flange.translation());
    const Matrix6d JtJ = J.transpose() * J;
    const Vector6d g = J.transpose() * e;
    for (int attempt = 0; attempt < 8; ++attempt) {
      Matrix6d A = JtJ;
      A.diagonal().array() += lambda * (1 + JtJ.diagonal().array());
      Vector6d dq = A.ldlt().solve(g);
      const double step = dq.cwiseAbs().maxCoeff();
      if (step > 0.5) dq *= 0.5 / step;  // at most 0.5 rad per joint and step
      const Vector6d trial = q + dq;
      const ChainFrames ft = EvaluateChain(chain, trial);
      const Vector6d et = PoseError(target, ft.base_from_flange);
      if (et.squaredNorm() < cost) {
        q = trial;
        f = ft;
        e = et;
        cost = et.squaredNorm();
        lambda = std::max(lambda * 0.1, 1e-12);
        break;
      }
      lambda *= 10;
    }
  }
  return Converged(e, options.tolerance);
}

bool SameJoints(const Vector6d& a, const Vector6d& b, double tolerance) {
  for (int i = 0; i < 6; ++i)
    if (std::abs(WrapToPi(a[i] - b[i])) > tolerance) return false;
  return true;
}

}  // namespace

int NumericalIkLabel(const ChainFrames& f) {
  const auto& A = f.axis_in_base;
  const auto& P = f.point_in_base;
  const Eigen::Vector3d& W = P[4];
  int label = 0;
  if (A[0].cross(A[1]).dot(W - P[0]) > 0) label |= 1;
  if ((P[2] - P[1]).cross(W - P[2]).dot(A[1]) < 0) label |= 2;
  if (A[3].cross(A[5]).dot(A[4]) < 0) label |= 4;
  return label;
}

std::vector<NumericalIkSolution> NumericalInverseKinematics(
    const JointChain& chain, const Eigen::Isometry3d& base_from_flange,
    const std::array<double, 6>& lower_rad, const std::array<double, 6>& upper_rad,
    const NumericalIkOptions& options,
    const std::function<bool(const std::vector<NumericalIkSolution>&)>& done) {
  std::vector<NumericalIkSolution> out;
  if (!base_from_flange.matrix().allFinite()) return out;
  static constexpr int kPrimes[6] = {2, 3, 5, 7, 11, 13};
  for (int s = 0; s < options.seeds; ++s) {
    Vector6d q;
    for (int i = 0; i < 6; ++i) {
      const double lo = std::max(lower_rad[i], -M_PI), hi = std::min(upper_rad[i], M_PI);
      q[i] = lo + (hi - lo) * Halton(s + 1, kPrimes[i]);
    }
    if (!Solve(chain, base_from_flange, options, q)) continue;
    for (int i = 0; i < 6; ++i) q[i] = WrapToPi(q[i]);
    const bool known = std::any_of(out.begin(), out.end(), [&](const NumericalIkSolution& o) {
      return SameJoints(o.q, q, options.distinct_rad);
    });
    if (known) continue;
    out.push_back({q, NumericalIkLabel(EvaluateChain(chain, q))});
    if (done && done(out)) break;
  }
  return out;
}

}  // namespace surfcap
