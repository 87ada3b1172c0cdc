// Ellipse and vector glyphs as thin triangle ribbons (MeshLab does not draw coloured edges), for
// the surface velocity ellipses (paper Figs. 5-7), the manipulability ellipses (Figs. 8-9) and the
// verification vectors of eq. 68 (Fig. 11).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "pipeline/io/ply_writer.h"

namespace surfcap {

/// Sizes of the glyph layers (surface and velocity ellipses, verification vectors).
struct GlyphOptions {
  double spacing_m = 0;  ///< Distance between glyphs; 0 = auto (1/20 of the part's largest extent).
  double surface_scale =
      0;  ///< Surface ellipse: metres per 1/m of curvature; 0 = auto (90th percentile glyph = 0.45 spacing).
  double velocity_scale = 0;     ///< Velocity ellipse: metres per (m/s per rad/s); 0 = auto. The paper: 0.05.
  double width_fraction = 0.04;  ///< Ribbon width as a fraction of the glyph spacing.
  void Check() const;            ///< Throws std::invalid_argument.
};

/// Indices of an evenly spaced subset of `positions` (those with `eligible` true), as seen along
/// `view` (the approach direction): in every square of side `spacing` of the plane normal to `view`,
/// the point nearest the square's centre (in projection). Deterministic, sorted by index.
std::vector<int> EvenlySpacedSubset(const std::vector<Eigen::Vector3d>& positions,
                                    const std::vector<bool>& eligible, double spacing,
                                    const Eigen::Vector3d& view = Eigen::Vector3d::UnitZ());

/// Appends to `mesh` a ribbon along the ellipse centre + cos t a + sin t b (a, b: semi-axis vectors in
/// the plane with normal n), of width `width`, lifted by `lift` along n. 48 segments.
void AddEllipseRibbon(PlyMesh& mesh, const Eigen::Vector3d& centre, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b, const Eigen::Vector3d& n, double width, double lift,
                      const Rgba& colour);

/// Appends a straight ribbon from `from` to `to` in the plane with normal n.
void AddSegmentRibbon(PlyMesh& mesh, const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                      const Eigen::Vector3d& n, double width, double lift, const Rgba& colour);

}  // namespace surfcap
