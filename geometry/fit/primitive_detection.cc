#include "geometry/fit/primitive_detection.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Random.h>
#include <CGAL/Shape_detection/Efficient_RANSAC.h>

#include <algorithm>
#include <tuple>

namespace surfcap {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
// CGAL's octree reorders the input range in place: each point carries its index.
using PointWithNormal = std::tuple<Kernel::Point_3, Kernel::Vector_3, int>;
using PointVector = std::vector<PointWithNormal>;
using Traits =
    CGAL::Shape_detection::Efficient_RANSAC_traits<Kernel, PointVector,
                                                   CGAL::Nth_of_tuple_property_map<0, PointWithNormal>,
                                                   CGAL::Nth_of_tuple_property_map<1, PointWithNormal>>;
using Ransac = CGAL::Shape_detection::Efficient_RANSAC<Traits>;
using ShapeBase = CGAL::Shape_detection::Shape_base<Traits>;

Eigen::Vector3d ToEigen(const Kernel::Point_3& p) { return {p.x(), p.y(), p.z()}; }
Eigen::Vector3d ToEigen(const Kernel::Vector_3& v) { return {v.x(), v.y(), v.z()}; }

// The shape's parameters as a Primitive (false for a kind not asked for).
bool ToPrimitive(const ShapeBase& shape, Primitive& q) {
  using namespace CGAL::Shape_detection;
  if (const auto* plane = dynamic_cast<const Plane<Traits>*>(&shape)) {
    q.kind = PrimitiveKind::kPlane;
    q.axis = ToEigen(plane->plane_normal()).normalized();
    q.point_m = -plane->d() * q.axis;  // CGAL's plane: n . p + d = 0
    return true;
  }
  if (const auto* sphere = dynamic_cast<const Sphere<Traits>*>(&shape)) {
    q.kind = PrimitiveKind::kSphere;
    q.point_m = ToEigen(sphere->center());
    q.radius_m = sphere->radius();
    return true;
  }
  if (const auto* cylinder = dynamic_cast<const Cylinder<Traits>*>(&shape)) {
    q.kind = PrimitiveKind::kCylinder;
    q.point_m = ToEigen(cylinder->axis().point(0));
    q.axis = ToEigen(cylinder->axis().to_vector()).normalized();
    q.radius_m = cylinder->radius();
    return true;
  }
  if (const auto* cone = dynamic_cast<const Cone<Traits>*>(&shape)) {
    q.kind = PrimitiveKind::kCone;
    q.point_m = ToEigen(cone->apex());
    q.axis = ToEigen(cone->axis()).normalized();
    q.half_angle_rad = cone->angle();
    return true;
  }
  if (const auto* torus = dynamic_cast<const Torus<Traits>*>(&shape)) {
    q.kind = PrimitiveKind::kTorus;
    q.point_m = ToEigen(torus->center());
    q.axis = ToEigen(torus->axis()).normalized();
    q.radius_m = torus->major_radius();
    q.minor_radius_m = torus->minor_radius();
    return true;
  }
  return false;
}

}  // namespace

std::vector<DetectedPrimitive> DetectPrimitives(const std::vector<Eigen::Vector3d>& points_m,
                                                const std::vector<Eigen::Vector3d>& normals,
                                                const PrimitiveDetectionOptions& options) {
  std::vector<DetectedPrimitive> found;
  if (points_m.size() < static_cast<size_t>(options.min_points) || normals.size() != points_m.size()) {
    return found;
  }
  PointVector input;
  input.reserve(points_m.size());
  for (size_t i = 0; i < points_m.size(); ++i) {
    input.emplace_back(Kernel::Point_3(points_m[i].x(), points_m[i].y(), points_m[i].z()),
                       Kernel::Vector_3(normals[i].x(), normals[i].y(), normals[i].z()), static_cast<int>(i));
  }
  CGAL::get_default_random() = CGAL::Random(options.seed);
  Ransac ransac;
  ransac.set_input(input);
  ransac.add_shape_factory<CGAL::Shape_detection::Plane<Traits>>();
  ransac.add_shape_factory<CGAL::Shape_detection::Sphere<Traits>>();
  ransac.add_shape_factory<CGAL::Shape_detection::Cylinder<Traits>>();
  ransac.add_shape_factory<CGAL::Shape_detection::Cone<Traits>>();
  ransac.add_shape_factory<CGAL::Shape_detection::Torus<Traits>>();
  Ransac::Parameters parameters;
  parameters.probability = options.probability;
  parameters.min_points = static_cast<size_t>(options.min_points);
  parameters.epsilon = options.tolerance_m;
  parameters.normal_threshold = options.normal_cos;
  if (options.cluster_m > 0) parameters.cluster_epsilon = options.cluster_m;
  ransac.detect(parameters);
  for (const auto& shape : ransac.shapes()) {
    DetectedPrimitive d;
    if (!ToPrimitive(*shape, d.primitive)) continue;
    const std::vector<std::size_t>& held = shape->indices_of_assigned_points();
    std::vector<Eigen::Vector3d> held_points;
    held_points.reserve(held.size());
    for (std::size_t i : held) d.points.push_back(std::get<2>(input[i]));
    std::sort(d.points.begin(), d.points.end());
    for (int i : d.points) held_points.push_back(points_m[i]);
    d.primitive = RefinePrimitive(d.primitive, held_points);
    d.rms_distance_m = RmsDistance(d.primitive, held_points);

    found.push_back(std::move(d));
  }
  return found;
}

}  // namespace surfcap
