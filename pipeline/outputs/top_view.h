// A picture for people who would rather look than read: an orthographic view of a coloured PLY mesh
// (and glyph overlays) along the approach direction, with a colour bar, as PNG.
#pragma once

#include <string>
#include <vector>

#include "pipeline/io/ply_writer.h"
#include "pipeline/outputs/colormap.h"

namespace surfcap {

struct TopViewOptions {
  int size_px = 900;                                           ///< Image width of the map area.
  Eigen::Vector3d view_direction = -Eigen::Vector3d::UnitZ();  ///< Looking along this (part frame).
  ColourMap map = ColourMap::kCoolWarm;                        ///< For the colour bar.
  std::array<double, 2> range{0, 1};  ///< Colour bar range (the mesh's colours already encode it).
  std::string caption;                ///< In the PNG's tEXt chunk.
  bool colour_bar = true;             ///< False when no point has a value (the map is all grey).
};

/// Renders `surface` (faces with per-vertex colours; a cloud is drawn as 3 px dots) and the overlays
/// in front of it, and returns PNG bytes.
std::string RenderTopView(const PlyMesh& surface, const std::vector<const PlyMesh*>& overlays,
                          const TopViewOptions& options);

}  // namespace surfcap
