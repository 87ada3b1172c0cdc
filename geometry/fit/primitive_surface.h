// The surfaces a CAD model is mostly made of (plane, sphere, cylinder, cone, torus) in closed form:
// a point's distance to one, and the exact frame there (normal, principal directions and curvatures),
// so that a vertex of a coarse tessellation that lies on a recognised primitive gets the primitive's
// curvature however long its facets' chords (geometry/fit/primitive_detection.h finds them), and a
// least-squares refinement of a primitive's parameters on the points it holds.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace surfcap {

enum class PrimitiveKind { kPlane, kSphere, kCylinder, kCone, kTorus };
/// "plane", "sphere", "cylinder", "cone", "torus".
const char* PrimitiveKindName(PrimitiveKind kind);

/// One primitive, part frame, m. Which fields mean something depends on `kind`:
/// plane: `point_m` on it, `axis` its unit normal; sphere: `point_m` its centre, `radius_m`;
/// cylinder: `point_m` on its axis, `axis` the axis' unit direction, `radius_m`;
/// cone: `point_m` its apex, `axis` the unit direction from the apex into the cone, `half_angle_rad`;
/// torus: `point_m` its centre, `axis` the unit axis, `radius_m` the major and `minor_radius_m` the
/// tube's radius.
struct Primitive {
  PrimitiveKind kind = PrimitiveKind::kPlane;
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  double radius_m = 0;
  double minor_radius_m = 0;
  double half_angle_rad = 0;
};

/// The exact surface at the point of a primitive nearest to a query point.
struct PrimitiveFrame {
  bool defined = false;   ///< False on the axis of a surface of revolution, at a cone's apex.
  double distance_m = 0;  ///< From the query point to the primitive.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< Unit, on the side of the caller's `towards`.
  Eigen::Vector3d d1 = Eigen::Vector3d::UnitX(), d2 = Eigen::Vector3d::UnitY();  ///< d1 x d2 = normal.
  double k1_per_m = 0, k2_per_m = 0;  ///< k1 >= k2, > 0 where the surface bends towards the normal.
};

/// The frame at the primitive's point nearest `p_m`, its normal turned to the side of `towards` (a
/// unit vector: the outward normal known from the mesh).
PrimitiveFrame PrimitiveFrameAt(const Primitive& primitive, const Eigen::Vector3d& p_m,
                                const Eigen::Vector3d& towards);

/// The distance from `p_m` to the primitive, m (infinite where undefined).
double DistanceToPrimitive(const Primitive& primitive, const Eigen::Vector3d& p_m);

/// `primitive` refined to the least-squares fit of the distances of `points_m` (Levenberg-Marquardt
/// from the given parameters, at most `iterations` steps); the kind stays. Returns the refined
/// primitive, or the given one where the refinement did not lower the RMS distance.
Primitive RefinePrimitive(const Primitive& primitive, const std::vector<Eigen::Vector3d>& points_m,
                          int iterations = 20);

/// The least-squares plane of the points (through their centroid, normal along the least principal
/// axis of their scatter).
Primitive PlaneThrough(const std::vector<Eigen::Vector3d>& points_m);

/// RMS distance of `points_m` to the primitive, m.
double RmsDistance(const Primitive& primitive, const std::vector<Eigen::Vector3d>& points_m);

}  // namespace surfcap
