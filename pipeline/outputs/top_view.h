// The rendering behind the map pictures: an orthographic view of a coloured PLY mesh (and glyph
// overlays in front of it) along a view direction, z-buffered and lit by the normals, as a raster.
#pragma once

#include <vector>

#include "pipeline/io/ply_writer.h"
#include "pipeline/outputs/figure.h"

namespace surfcap {

struct TopViewOptions {
  int size_px = 800;                                           ///< The raster is size_px square.
  Eigen::Vector3d view_direction = -Eigen::Vector3d::UnitZ();  ///< Looking along this (part frame).
};

struct TopView {
  Raster raster;             ///< Transparent where nothing is seen.
  Eigen::Vector3d right, up;  ///< Part-frame unit vectors of the raster's x (right) and y (up).
  /// What the raster covers along `right` and `up`, in the meshes' unit (one scale on both: the
  /// surface's extent, centred).
  double right_lo = 0, right_hi = 1, up_lo = 0, up_hi = 1;
};

/// Renders `surface` (faces with per-vertex colours; a cloud is drawn as 3 px dots) and the overlays
/// in front of it. The view's right is the part's x projected on the view plane (y where x is the
/// view direction), its up completes a right-handed frame with the direction towards the viewer.
TopView RenderTopView(const PlyMesh& surface, const std::vector<const PlyMesh*>& overlays,
                      const TopViewOptions& options);

}  // namespace surfcap
