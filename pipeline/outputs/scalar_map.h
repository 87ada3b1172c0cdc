// A coloured copy of the input (mesh or cloud) for one per-point scalar: the layers MeshLab shows
// (colour and quality per vertex), with comment lines that tell its user what they see.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "geometry/analysis/surface_analysis.h"
#include "geometry/surface/surface_samples.h"
#include "pipeline/io/ply_writer.h"
#include "pipeline/outputs/colormap.h"
#include "pipeline/outputs/figure.h"
#include "pipeline/outputs/glyphs.h"
#include "pipeline/outputs/map_statistics.h"

namespace surfcap {

/// What every map and picture of a run is drawn from.
struct MapSources {
  const SurfaceSamples& samples;    ///< Part frame, m.
  const SurfaceAnalysis& analysis;  ///< One record per sample.
  double metres_per_unit = 1e-3;    ///< Of the input's unit, in which the outputs' positions are.
  std::string unit;                 ///< The input unit's name, e.g. "mm".
  std::string part_name;            ///< For the pictures' captions.
  Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();  ///< Part frame: glyph subsets and views along it.
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();   ///< The part's bounding-box size.
  GlyphOptions glyphs;
  bool write_png = true;              ///< The map pictures, as files.
  PlotFormat plot_format = PlotFormat::kPng;
  bool report_pictures = false;       ///< Keep PNGs of the pictures and histograms for the report.
};

/// Glyph spacing, ribbon width and lift, m (shared by every glyph file so that they overlay).
struct GlyphLayout {
  double spacing_m = 0, width_m = 0, lift_m = 0;
};
GlyphLayout LayOutGlyphs(const GlyphOptions& options, const Eigen::Vector3d& extent_m);

/// How a map describes itself in its PLY comments.
struct ScalarMapText {
  std::string title;       ///< e.g. "mean curvature H"
  std::string quality;     ///< What the quality property holds, e.g. "H in 1/m".
  std::string value_unit;  ///< e.g. "1/m"
  std::vector<std::string> notes;
  double min_half_range = 0;  ///< Diverging maps: the range is at least [-this, this] (RobustRange).
};

/// The smallest curvature worth a colour on this part, 1/m: a radius 100 times the part's diagonal
/// (it bends the part by 1/800 of its size). Flat faces' rounding noise stays white below it.
double CurvatureColourFloor(const Eigen::Vector3d& extent_m);

/// Fills `mesh` (its storage reused: fresh memory is slow to touch on virtual machines) with the input
/// coloured by `value` where `ok` (grey elsewhere); returns the colour range: robust percentiles of
/// `ok_values`, the values where ok, which it reorders and overwrites.
std::array<double, 2> MakeScalarMap(PlyMesh& mesh, const MapSources& sources, const Values& value,
                                    const std::vector<bool>& ok, Values& ok_values, ColourMap map,
                                    const ScalarMapText& text);

}  // namespace surfcap
