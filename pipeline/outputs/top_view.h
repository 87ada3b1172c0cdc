// The rendering behind the map pictures: an orthographic view of the part (and glyph overlays in front
// of it) along a view direction, z-buffered and lit by the normals, as a raster. Every map of a run
// shows the same surface in other colours, so the surface is rasterised once (SurfaceView: per pixel
// the visible face and its barycentric weights) and each map only shades those pixels with its
// colours and draws its overlays (ShadeTopView).
#pragma once

#include <vector>

#include "pipeline/io/ply_writer.h"
#include "pipeline/outputs/figure.h"

namespace surfcap {

struct TopViewOptions {
  int size_px = 800;                                           ///< The raster is size_px square.
  Eigen::Vector3d view_direction = -Eigen::Vector3d::UnitZ();  ///< Looking along this (part frame).
};

/// The surface rasterised along the view: which face (or, for a cloud, which point) each pixel sees.
struct SurfaceView {
  int size = 0;
  Eigen::Vector3d right, up, towards_viewer;  ///< Part-frame unit vectors of the raster's x, y and depth.
  /// What the raster covers along `right` and `up`, in the meshes' unit (one scale on both: the
  /// surface's extent plus a 4 % border, centred).
  double right_lo = 0, right_hi = 1, up_lo = 0, up_hi = 1;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< Of the surface's bounding box, the meshes' unit.
  bool cloud = false;        ///< No faces: `element` holds point indices, drawn as 3 px dots.
  std::vector<int> element;  ///< Per pixel, row by row from the top: the face (or point); -1 none.
  std::vector<float> w0, w1;  ///< Per pixel: the barycentric weights of the face's first two corners.
  std::vector<float> depth;   ///< Per pixel: towards the viewer, larger is nearer; -inf where empty.
  std::vector<float> light;   ///< Per vertex: 0.55 + 0.45 |n . towards_viewer|.
  std::vector<std::array<int, 3>> faces;  ///< The surface's faces (empty for a cloud).
  int vertex_count = 0;
};

/// Rasterises `surface`'s positions, normals and faces. The view's right is the part's x projected on
/// the view plane (y where x is the view direction), its up completes a right-handed frame with the
/// direction towards the viewer.
SurfaceView RasteriseSurface(const PlyMesh& surface, const TopViewOptions& options);

struct TopView {
  Raster raster;  ///< Transparent where nothing is seen.
  Eigen::Vector3d right, up;
  double right_lo = 0, right_hi = 1, up_lo = 0, up_hi = 1;  ///< As in SurfaceView.
};

/// The view in `colours` (one per surface vertex), lit by the normals, with `overlays` (unlit, in their
/// own vertex colours) drawn where they are in front of the surface.
TopView ShadeTopView(const SurfaceView& view, const std::vector<Rgba>& colours,
                     const std::vector<const PlyMesh*>& overlays);

/// RasteriseSurface then ShadeTopView with `surface`'s colours.
TopView RenderTopView(const PlyMesh& surface, const std::vector<const PlyMesh*>& overlays,
                      const TopViewOptions& options);

}  // namespace surfcap
