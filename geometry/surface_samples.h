// The input surface as the geometry library sees it: points, optional triangles, optional normals.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace surfcap {

/// A triangle mesh (faces non-empty) or a point cloud (faces empty), in the part frame, metres.
struct SurfaceSamples {
  std::vector<Eigen::Vector3d> positions_m;  ///< #V points, m.
  std::vector<std::array<int, 3>> faces;     ///< #F triangles, counter-clockwise seen from outside.
  std::vector<Eigen::Vector3d> normals;      ///< Empty, or #V outward unit normals from the file.

  bool IsMesh() const { return !faces.empty(); }
  int VertexCount() const { return static_cast<int>(positions_m.size()); }
};

}  // namespace surfcap
