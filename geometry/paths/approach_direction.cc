#include "geometry/paths/approach_direction.h"

#include <Eigen/Geometry>
#include <vector>

#include "geometry/mesh/mesh_sheets.h"

namespace surfcap {
namespace {

constexpr double kWeakMean = 0.3;

// The axis direction that sees the most of the faces' area (each face counts n . a times its area).
Eigen::Vector3d AxisSeeingMost(const std::vector<Eigen::Vector3d>& area_normals) {
  Eigen::Vector3d best = Eigen::Vector3d::UnitZ();
  double best_seen = -1;
  for (int axis = 0; axis < 3; ++axis) {
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d a = sign * Eigen::Vector3d::Unit(axis);
      double seen = 0;
      for (const Eigen::Vector3d& n : area_normals) seen += std::max(0.0, n.dot(a));
      if (seen > best_seen) {
        best_seen = seen;
        best = a;
      }
    }
  }
  return best;
}

std::optional<Eigen::Vector3d> MeshApproach(const SurfaceSamples& mesh, double sharp_edge_angle_deg) {
  MeshSheetsOptions options;
  options.sharp_edge_angle_deg = sharp_edge_angle_deg;
  const MeshSheets sheets = ComputeMeshSheets(mesh, options);
  if (sheets.sheet_count == 0) return std::nullopt;
  std::vector<double> area(sheets.sheet_count, 0);
  std::vector<Eigen::Vector3d> area_normal(mesh.faces.size(), Eigen::Vector3d::Zero());
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    if (sheets.face_sheet[f] < 0) continue;
    const auto& t = mesh.faces[f];
    const Eigen::Vector3d& p = mesh.positions_m[t[0]];
    area_normal[f] = 0.5 * (mesh.positions_m[t[1]] - p).cross(mesh.positions_m[t[2]] - p);
    area[sheets.face_sheet[f]] += area_normal[f].norm();
  }
  const int largest = static_cast<int>(std::max_element(area.begin(), area.end()) - area.begin());
  std::vector<Eigen::Vector3d> on_sheet;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (size_t f = 0; f < mesh.faces.size(); ++f) {
    if (sheets.face_sheet[f] != largest) continue;
    on_sheet.push_back(area_normal[f]);
    sum += area_normal[f];
  }
  if (!(area[largest] > 0)) return std::nullopt;
  if (sum.norm() >= kWeakMean * area[largest]) return Eigen::Vector3d(sum.normalized());
  return AxisSeeingMost(on_sheet);
}

}  // namespace

std::optional<Eigen::Vector3d> DominantApproach(const SurfaceSamples& samples, double sharp_edge_angle_deg) {
  if (samples.IsMesh()) return MeshApproach(samples, sharp_edge_angle_deg);
  if (samples.normals.size() != samples.positions_m.size() || samples.normals.empty()) return std::nullopt;
  std::vector<Eigen::Vector3d> normals;
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& n : samples.normals) {
    if (!n.allFinite() || !(n.norm() > 0)) continue;
    normals.push_back(n.normalized());
    sum += normals.back();
  }
  if (normals.empty()) return std::nullopt;
  if (sum.norm() >= kWeakMean * normals.size()) return Eigen::Vector3d(sum.normalized());
  return AxisSeeingMost(normals);
}

}  // namespace surfcap
