// Ellipse and vector glyphs as thin triangle ribbons (MeshLab does not draw coloured edges), for
// the surface velocity ellipses (paper Figs. 5-7), the manipulability ellipses (Figs. 8-9) and the
// verification vectors of eq. 68 (Fig. 11).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "pipeline/ply_writer.h"

namespace surfcap {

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
