#include "kinematics/chain/opw_detection.h"

#include <cmath>
#include <random>

namespace surfcap {
namespace {

using Vec = Eigen::Vector3d;

// Signed angle from u to v about the unit axis a (u, v perpendicular to a).
double SignedAngle(const Vec& u, const Vec& v, const Vec& a) {
  return std::atan2(u.cross(v).dot(a), u.dot(v));
}

// Closest point of line (p, a) to line (q, b), and the lines' distance; lines not parallel.
Vec ClosestPoint(const Vec& p, const Vec& a, const Vec& q, const Vec& b, double* distance) {
  const Vec n = a.cross(b);
  const Vec r = q - p;
  *distance = std::abs(r.dot(n.normalized()));
  const double t = r.cross(b).dot(n) / n.squaredNorm();  // p + t a is the closest point on line (p, a)
  return p + t * a;
}

double LineDistance(const Vec& point, const Vec& p, const Vec& a) { return (point - p).cross(a).norm(); }

}  // namespace

double ChainDifference(const JointChain& a, const JointChain& b, int samples) {
  std::mt19937 rng(20240531);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  double worst = 0;
  for (int k = 0; k < samples; ++k) {
    Eigen::Matrix<double, 6, 1> q;
    for (int i = 0; i < 6; ++i) q[i] = k == 0 ? 0 : angle(rng);
    const Eigen::Matrix4d d =
        EvaluateChain(a, q).base_from_flange.matrix() - EvaluateChain(b, q).base_from_flange.matrix();
    worst = std::max(worst, d.cwiseAbs().maxCoeff());
  }
  return worst;
}

std::optional<OpwGeometry> DetectOpwGeometry(const JointChain& chain, const OpwDetectionOptions& options) {
  const double tol = options.geometry_tolerance;
  const ChainFrames f = EvaluateChain(chain, Eigen::Matrix<double, 6, 1>::Zero());
  const auto& A = f.axis_in_base;
  const auto& P = f.point_in_base;
  // Joints 2 and 3 parallel, perpendicular to joint 1; joint 5 perpendicular to 4 and 6.
  if (std::abs(A[1].dot(A[0])) > tol || A[2].cross(A[1]).norm() > tol) return std::nullopt;
  if (std::abs(A[4].dot(A[3])) > tol || std::abs(A[4].dot(A[5])) > tol) return std::nullopt;

  // The OPW base: z along joint 1 (upwards), y along joint 2, origin on joint 1 nearest the base origin.
  OpwGeometry g;
  g.sign[0] = A[0].z() >= 0 ? 1 : -1;
  const Vec z = g.sign[0] * A[0], y = A[1], x = y.cross(z);
  const Vec origin = P[0] - P[0].dot(z) * z;
  Eigen::Isometry3d base_from_opw = Eigen::Isometry3d::Identity();
  base_from_opw.linear() << x, y, z;
  base_from_opw.translation() = origin;
  g.base_from_opw_base = base_from_opw;
  const Eigen::Isometry3d opw_from_base = base_from_opw.inverse();
  Vec a[6], p[6];
  for (int i = 0; i < 6; ++i) {
    a[i] = opw_from_base.linear() * A[i];
    p[i] = opw_from_base * P[i];
  }
  // The arm plane: joint 2's line at (a1, c1), joint 3's c2 from it.
  g.a1_m = p[1].x();
  g.c1_m = p[1].z();
  g.sign[1] = 1;
  g.sign[2] = a[2].y() >= 0 ? 1 : -1;
  const double dx = p[2].x() - g.a1_m, dz = p[2].z() - g.c1_m;
  g.c2_m = std::hypot(dx, dz);
  if (!(g.c2_m > tol)) return std::nullopt;
  const double theta2 = std::atan2(dx, dz);  // g2 at q = 0

  // The spherical wrist: joints 4, 5, 6 meet in W.
  if (std::abs(a[3].y()) > tol || a[3].cross(a[4]).norm() < tol) return std::nullopt;
  double d45 = 0;
  const Vec W = ClosestPoint(p[3], a[3], p[4], a[4], &d45);
  if (d45 > tol || LineDistance(W, p[5], a[5]) > tol) return std::nullopt;
  g.b_m = W.y();
  // Forearm direction (joint 4's geometric axis) pointing from joint 3 to W: c3 > 0.
  const Eigen::Vector2d v(W.x() - p[2].x(), W.z() - p[2].z());
  g.sign[3] = v.dot(Eigen::Vector2d(a[3].x(), a[3].z())) >= 0 ? 1 : -1;
  const Vec forearm = g.sign[3] * a[3];
  const double phi = std::atan2(forearm.x(), forearm.z());  // g2 + g3 at q = 0
  g.a2_m = v.x() * std::cos(phi) - v.y() * std::sin(phi);
  g.c3_m = v.x() * std::sin(phi) + v.y() * std::cos(phi);
  // Joint 5 is y turned by g4 about the forearm; joint 6 the forearm turned by g5 about joint 5, its
  // direction the one pointing from W to the flange (c4 > 0).
  const double g4 = SignedAngle(Vec::UnitY(), a[4], forearm);
  const Vec flange_in_opw = opw_from_base * f.base_from_flange.translation();
  g.sign[5] = (flange_in_opw - W).dot(a[5]) >= 0 ? 1 : -1;
  const double g5 = SignedAngle(forearm, g.sign[5] * a[5], a[4]);
  g.offset_rad = {0, -theta2, -(phi - theta2), -g4, -g5, 0};

  // The flange: c4 along joint 6 from W, the rest a fixed transform in the last link.
  OpwGeometry at_wrist = g;
  at_wrist.c4_m = 0;
  const Eigen::Isometry3d wrist0 =
      EvaluateChain(OpwChain(at_wrist), Eigen::Matrix<double, 6, 1>::Zero()).base_from_flange;
  const Eigen::Isometry3d flange0 = f.base_from_flange;
  g.c4_m = (flange0.translation() - wrist0.translation()).dot(wrist0.linear().col(2));
  g.opw_flange_from_flange = (wrist0 * Eigen::Translation3d(0, 0, g.c4_m)).inverse() * flange0;

  if (!(ChainDifference(chain, OpwChain(g), options.check_samples) <= options.check_tolerance_m))
    return std::nullopt;
  return g;
}

}  // namespace surfcap
