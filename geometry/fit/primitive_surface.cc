#include "geometry/fit/primitive_surface.h"

#include <Eigen/Dense>
#include <cmath>
#include <limits>

namespace surfcap {

const char* PrimitiveKindName(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::kPlane:
      return "plane";
    case PrimitiveKind::kSphere:
      return "sphere";
    case PrimitiveKind::kCylinder:
      return "cylinder";
    case PrimitiveKind::kCone:
      return "cone";
    case PrimitiveKind::kTorus:
      return "torus";
  }
  return "unknown";
}

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Any unit vector perpendicular to the unit n.
Eigen::Vector3d Perpendicular(const Eigen::Vector3d& n) {
  const Eigen::Vector3d other = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(other).normalized();
}

// +1 where `n` points to the side of `towards`, else -1.
double SideOf(const Eigen::Vector3d& n, const Eigen::Vector3d& towards) {
  return n.dot(towards) < 0 ? -1 : 1;
}

// The frame with normal n whose principal curvature along the unit tangent `da` is ka and across it kb.
void SetPrincipal(const Eigen::Vector3d& n, const Eigen::Vector3d& da, double ka, double kb,
                  PrimitiveFrame& f) {
  f.normal = n;
  if (ka >= kb) {
    f.d1 = da;
    f.k1_per_m = ka;
    f.k2_per_m = kb;
  } else {
    f.d1 = n.cross(da);
    f.k1_per_m = kb;
    f.k2_per_m = ka;
  }
  f.d2 = n.cross(f.d1);
  f.defined = true;
}

// The component of v across the unit axis, and its length.
Eigen::Vector3d Radial(const Eigen::Vector3d& v, const Eigen::Vector3d& axis) {
  return v - v.dot(axis) * axis;
}

// Below this share of the primitive's size a point is on its axis (no normal there).
constexpr double kOnAxis = 1e-9;

PrimitiveFrame PlaneFrame(const Primitive& q, const Eigen::Vector3d& p, const Eigen::Vector3d& towards) {
  PrimitiveFrame f;
  f.distance_m = std::abs((p - q.point_m).dot(q.axis));
  const Eigen::Vector3d n = SideOf(q.axis, towards) * q.axis;
  SetPrincipal(n, Perpendicular(n), 0, 0, f);
  return f;
}

PrimitiveFrame SphereFrame(const Primitive& q, const Eigen::Vector3d& p, const Eigen::Vector3d& towards) {
  PrimitiveFrame f;
  const Eigen::Vector3d r = p - q.point_m;
  f.distance_m = std::abs(r.norm() - q.radius_m);
  if (!(r.norm() > kOnAxis * q.radius_m) || !(q.radius_m > 0)) return f;
  const double s = SideOf(r, towards);
  const Eigen::Vector3d n = s * r.normalized();
  SetPrincipal(n, Perpendicular(n), -s / q.radius_m, -s / q.radius_m, f);
  return f;
}

PrimitiveFrame CylinderFrame(const Primitive& q, const Eigen::Vector3d& p, const Eigen::Vector3d& towards) {
  PrimitiveFrame f;
  const Eigen::Vector3d w = Radial(p - q.point_m, q.axis);
  f.distance_m = std::abs(w.norm() - q.radius_m);
  if (!(w.norm() > kOnAxis * q.radius_m) || !(q.radius_m > 0)) return f;
  const double s = SideOf(w, towards);
  const Eigen::Vector3d n = s * w.normalized();
  SetPrincipal(n, q.axis, 0, -s / q.radius_m, f);
  return f;
}

// A cone's nearest point in its axial half-plane: along the generator at `t` from the apex.
PrimitiveFrame ConeFrame(const Primitive& q, const Eigen::Vector3d& p, const Eigen::Vector3d& towards) {
  PrimitiveFrame f;
  const Eigen::Vector3d v = p - q.point_m;
  const double z = v.dot(q.axis);
  const Eigen::Vector3d w = Radial(v, q.axis);
  const double rho = w.norm(), ca = std::cos(q.half_angle_rad), sa = std::sin(q.half_angle_rad);
  const double t = z * ca + rho * sa;  // along the generator
  if (t <= 0) {
    f.distance_m = v.norm();
    return f;
  }
  f.distance_m = std::abs(rho * ca - z * sa);
  const double circle_radius = t * sa;
  if (!(rho > kOnAxis * t) || !(circle_radius > kOnAxis * t)) return f;
  const Eigen::Vector3d radial = w / rho;
  const Eigen::Vector3d outward = ca * radial - sa * q.axis;
  const double s = SideOf(outward, towards);
  const Eigen::Vector3d generator = ca * q.axis + sa * radial;
  SetPrincipal(s * outward, generator, 0, -s * ca / circle_radius, f);
  return f;
}

PrimitiveFrame TorusFrame(const Primitive& q, const Eigen::Vector3d& p, const Eigen::Vector3d& towards) {
  PrimitiveFrame f;
  const Eigen::Vector3d v = p - q.point_m;
  const Eigen::Vector3d w = Radial(v, q.axis);
  const double rho = w.norm();
  const double size = q.radius_m + q.minor_radius_m;
  if (!(rho > kOnAxis * size)) {
    f.distance_m = std::hypot(q.radius_m, v.dot(q.axis)) - q.minor_radius_m;
    f.distance_m = std::abs(f.distance_m);
    return f;
  }
  const Eigen::Vector3d radial = w / rho;
  const Eigen::Vector3d m = p - (q.point_m + q.radius_m * radial);  // from the tube's centre circle
  f.distance_m = std::abs(m.norm() - q.minor_radius_m);
  if (!(m.norm() > kOnAxis * size) || !(q.minor_radius_m > 0)) return f;
  const Eigen::Vector3d tube = m.normalized();
  const double circle_radius = q.radius_m + q.minor_radius_m * tube.dot(radial);  // the parallel's
  if (!(circle_radius > kOnAxis * size)) return f;
  const double s = SideOf(tube, towards);
  const Eigen::Vector3d parallel = q.axis.cross(radial);
  SetPrincipal(s * tube, parallel, -s * tube.dot(radial) / circle_radius, -s / q.minor_radius_m, f);
  return f;
}

// The parameters RefinePrimitive varies: point (3), axis (3, normalised when used), radius, minor
// radius or half-angle.
using Params = Eigen::Matrix<double, 8, 1>;

Params ToParams(const Primitive& q) {
  Params x;
  x << q.point_m, q.axis, q.radius_m, q.kind == PrimitiveKind::kCone ? q.half_angle_rad : q.minor_radius_m;
  return x;
}

Primitive FromParams(PrimitiveKind kind, const Params& x) {
  Primitive q;
  q.kind = kind;
  q.point_m = x.head<3>();
  q.axis = x.segment<3>(3).normalized();
  q.radius_m = x[6];
  if (kind == PrimitiveKind::kCone) {
    q.half_angle_rad = x[7];
  } else {
    q.minor_radius_m = x[7];
  }
  return q;
}

// How many of the parameters mean something for the kind (the rest stay fixed).
int ParamCount(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::kPlane:
      return 6;
    case PrimitiveKind::kSphere:
      return 7;  // point and radius (the axis' 3 are fixed below)
    case PrimitiveKind::kCylinder:
      return 7;
    case PrimitiveKind::kCone:
    case PrimitiveKind::kTorus:
      return 8;
  }
  return 8;
}

bool Varies(PrimitiveKind kind, int i) {
  if (kind == PrimitiveKind::kSphere) return i < 3 || i == 6;
  return i < ParamCount(kind);
}

// Signed distances (the frame's are unsigned; the least squares needs the sign).
double SignedDistance(const Primitive& q, const Eigen::Vector3d& p) {
  const Eigen::Vector3d v = p - q.point_m;
  switch (q.kind) {
    case PrimitiveKind::kPlane:
      return v.dot(q.axis);
    case PrimitiveKind::kSphere:
      return v.norm() - q.radius_m;
    case PrimitiveKind::kCylinder:
      return Radial(v, q.axis).norm() - q.radius_m;
    case PrimitiveKind::kCone:
      return Radial(v, q.axis).norm() * std::cos(q.half_angle_rad) -
             v.dot(q.axis) * std::sin(q.half_angle_rad);
    case PrimitiveKind::kTorus:
      return std::hypot(Radial(v, q.axis).norm() - q.radius_m, v.dot(q.axis)) - q.minor_radius_m;
  }
  return kInf;
}

Eigen::VectorXd Residuals(PrimitiveKind kind, const Params& x, const std::vector<Eigen::Vector3d>& points) {
  const Primitive q = FromParams(kind, x);
  Eigen::VectorXd r(points.size());
  for (size_t i = 0; i < points.size(); ++i) r[static_cast<Eigen::Index>(i)] = SignedDistance(q, points[i]);
  return r;
}

}  // namespace

PrimitiveFrame PrimitiveFrameAt(const Primitive& primitive, const Eigen::Vector3d& p_m,
                                const Eigen::Vector3d& towards) {
  switch (primitive.kind) {
    case PrimitiveKind::kPlane:
      return PlaneFrame(primitive, p_m, towards);
    case PrimitiveKind::kSphere:
      return SphereFrame(primitive, p_m, towards);
    case PrimitiveKind::kCylinder:
      return CylinderFrame(primitive, p_m, towards);
    case PrimitiveKind::kCone:
      return ConeFrame(primitive, p_m, towards);
    case PrimitiveKind::kTorus:
      return TorusFrame(primitive, p_m, towards);
  }
  return {};
}

double DistanceToPrimitive(const Primitive& primitive, const Eigen::Vector3d& p_m) {
  return PrimitiveFrameAt(primitive, p_m, Eigen::Vector3d::UnitZ()).distance_m;
}

Primitive PlaneThrough(const std::vector<Eigen::Vector3d>& points_m) {
  Primitive plane;
  if (points_m.empty()) return plane;
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points_m) centroid += p;
  centroid /= static_cast<double>(points_m.size());
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points_m) scatter += (p - centroid) * (p - centroid).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(scatter);
  plane.point_m = centroid;
  plane.axis = eigen.eigenvectors().col(0).normalized();
  return plane;
}

double RmsDistance(const Primitive& primitive, const std::vector<Eigen::Vector3d>& points_m) {
  if (points_m.empty()) return 0;
  double sum = 0;
  for (const Eigen::Vector3d& p : points_m) sum += std::pow(DistanceToPrimitive(primitive, p), 2);
  return std::sqrt(sum / static_cast<double>(points_m.size()));
}

Primitive RefinePrimitive(const Primitive& primitive, const std::vector<Eigen::Vector3d>& points_m,
                          int iterations) {
  const PrimitiveKind kind = primitive.kind;
  if (points_m.size() < 8) return primitive;
  double size = 0;
  const Eigen::Vector3d first = points_m.front();
  for (const Eigen::Vector3d& p : points_m) size = std::max(size, (p - first).norm());
  if (!(size > 0)) return primitive;
  Params x = ToParams(primitive);
  Eigen::VectorXd r = Residuals(kind, x, points_m);
  double cost = r.squaredNorm(), lambda = 1e-3;
  for (int it = 0; it < iterations; ++it) {
    Eigen::MatrixXd jac = Eigen::MatrixXd::Zero(r.size(), 8);
    for (int i = 0; i < 8; ++i) {
      if (!Varies(kind, i)) continue;
      const double h = (i >= 3 && i < 6) || (kind == PrimitiveKind::kCone && i == 7) ? 1e-7 : 1e-7 * size;
      Params xp = x, xm = x;
      xp[i] += h;
      xm[i] -= h;
      jac.col(i) = (Residuals(kind, xp, points_m) - Residuals(kind, xm, points_m)) / (2 * h);
    }
    const Eigen::MatrixXd jtj = jac.transpose() * jac;
    const Eigen::VectorXd jtr = jac.transpose() * r;
    bool improved = false;
    for (int tries = 0; tries < 8 && !improved; ++tries) {
      Eigen::MatrixXd a = jtj;
      for (int i = 0; i < 8; ++i) a(i, i) += lambda * (jtj(i, i) > 0 ? jtj(i, i) : 1.0);
      const Params step = -a.ldlt().solve(jtr);
      if (!step.allFinite()) break;
      const Params trial = x + step;
      const Eigen::VectorXd rt = Residuals(kind, trial, points_m);
      if (rt.allFinite() && rt.squaredNorm() < cost) {
        x = trial;
        x.segment<3>(3).normalize();
        r = Residuals(kind, x, points_m);
        const double previous = cost;
        cost = r.squaredNorm();
        lambda = std::max(lambda / 10, 1e-12);
        improved = true;
        if (previous - cost <= 1e-14 * previous) it = iterations;
      } else {
        lambda *= 10;
      }
    }
    if (!improved) break;
  }
  const Primitive refined = FromParams(kind, x);
  return RmsDistance(refined, points_m) < RmsDistance(primitive, points_m) ? refined : primitive;
}

}  // namespace surfcap
