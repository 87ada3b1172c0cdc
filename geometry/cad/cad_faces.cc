#include "geometry/cad/cad_faces.h"

#include <Eigen/Geometry>
#include <cmath>

namespace surfcap {

const char* CadSurfaceTypeName(CadSurfaceType type) {
  static const char* kNames[] = {"plane",    "cylinder",   "cone",      "sphere", "torus", "bezier",
                                 "b-spline", "revolution", "extrusion", "offset", "other"};
  const int i = static_cast<int>(type);
  return i >= 0 && i <= static_cast<int>(CadSurfaceType::kOther) ? kNames[i] : "other";
}

std::vector<CadFaceSummary> SummarizeCadFaces(const SurfaceSamples& samples, const Eigen::Vector3d& approach,
                                              double cone_half_angle_deg) {
  const int faces = static_cast<int>(samples.cad_face_types.size());
  std::vector<CadFaceSummary> out(faces);
  for (int f = 0; f < faces; ++f) {
    out[f].index = f;
    out[f].type = static_cast<CadSurfaceType>(samples.cad_face_types[f]);
    out[f].lo = Eigen::Vector3d::Constant(1e300);
    out[f].hi = -out[f].lo;
  }
  if (samples.cad_face.size() != samples.positions_m.size()) return out;
  for (int v = 0; v < samples.VertexCount(); ++v) {
    CadFaceSummary& s = out.at(samples.cad_face[v]);
    ++s.points;
    s.lo = s.lo.cwiseMin(samples.positions_m[v]);
    s.hi = s.hi.cwiseMax(samples.positions_m[v]);
  }
  const Eigen::Vector3d a = approach.normalized();
  const double cos_cone = std::cos(cone_half_angle_deg * M_PI / 180);
  std::vector<double> facing_area(faces, 0);
  for (const auto& t : samples.faces) {
    const Eigen::Vector3d& p0 = samples.positions_m[t[0]];
    const Eigen::Vector3d c = (samples.positions_m[t[1]] - p0).cross(samples.positions_m[t[2]] - p0);
    const double area = 0.5 * c.norm();
    if (!(area > 0)) continue;
    const int f = samples.cad_face[t[0]];
    out[f].area_m2 += area;
    ++out[f].triangles;
    out[f].mean_normal += 0.5 * c;  // area times the unit normal
    if (c.dot(a) >= cos_cone * c.norm()) facing_area[f] += area;
  }
  for (int f = 0; f < faces; ++f) {
    CadFaceSummary& s = out[f];
    // A closed face (a full cylinder) has no mean direction: its normals cancel.
    s.mean_normal =
        s.mean_normal.norm() > 1e-3 * s.area_m2 ? s.mean_normal.normalized() : Eigen::Vector3d::Zero();
    s.facing_share = s.area_m2 > 0 ? facing_area[f] / s.area_m2 : 0;
    if (s.points == 0) s.lo = s.hi = Eigen::Vector3d::Zero();
  }
  return out;
}

}  // namespace surfcap
