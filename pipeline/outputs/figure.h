// Figures drawn with Cairo (anti-aliased, real fonts through fontconfig): a map (a rendered view of
// the part with axes in the part's unit, a colour bar with the quantity and its unit, a legend, an
// arrow towards the robot base and the view direction) and a histogram, as PNG, SVG or PDF bytes.
// The only user of Cairo; what is drawn is decided by the callers (pipeline/outputs/map_picture.h).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/outputs/colormap.h"

namespace surfcap {

enum class PlotFormat { kPng, kSvg, kPdf };
/// "png", "svg", "pdf": also the files' extension.
const char* PlotFormatName(PlotFormat format);
/// Throws std::invalid_argument saying what is expected.
PlotFormat ParsePlotFormat(const std::string& name);

/// Tick values in [lo, hi]: the multiples of one step of 1, 2 or 5 x 10^k that give the count nearest
/// `target` (at least two where lo < hi). Empty when lo or hi is not finite or hi < lo.
std::vector<double> NiceTicks(double lo, double hi, int target = 6);
/// A tick's text: as many decimals as `step` needs ("0.25", "-3", "120"), or 3 significant digits with
/// an exponent for very small or large values ("1.5e-05"); never "-0".
std::string TickLabel(double value, double step);

/// An axis: its label with the unit ("x (mm)") and the range it shows.
struct PlotAxis {
  std::string label;
  double lo = 0, hi = 1;
};

/// Pixels as Cairo's CAIRO_FORMAT_ARGB32 holds them: premultiplied alpha, native-endian 32-bit words,
/// row by row from the top. 0 (transparent) where nothing was drawn.
struct Raster {
  int width = 0, height = 0;
  std::vector<std::uint32_t> argb;
};

struct ColourBar {
  ColourMap map = ColourMap::kViridis;
  std::array<double, 2> range{0, 1};  ///< The values at the bar's bottom and top.
  std::string label;                  ///< Quantity and unit, e.g. "H (1/m)".
};

struct LegendEntry {
  enum class Mark { kSwatch, kLine, kCross };
  Mark mark = Mark::kSwatch;
  Rgba colour{0, 0, 0, 255};
  std::string text;
};

/// A cross with a label at a point given in the axes' values.
struct PlotMarker {
  double x = 0, y = 0;
  std::string label;
  Rgba colour{0, 0, 0, 255};
};

struct MapFigure {
  std::vector<std::string> title;  ///< The first line bold, the others smaller.
  /// The raster covers [x.lo, x.hi] x [y.lo, y.hi] (x to the right, y up), one pixel per raster pixel.
  PlotAxis x, y;
  Raster raster;
  std::optional<ColourBar> colour_bar;  ///< Absent when no point has a value.
  std::vector<LegendEntry> legend;      ///< Below the map, one entry per line.
  std::vector<PlotMarker> markers;
  /// The direction towards the robot base in the plot's axes; (0, 0): the base lies along the view
  /// direction. Absent without a robot.
  std::optional<Eigen::Vector2d> towards_base;
  std::string base_label;  ///< Next to the arrow, e.g. "robot base, 0.53 m away".
  std::string footnote;    ///< The view: direction and projection.
  std::string centre_note;  ///< On a card in the map's middle, e.g. why no point has a value.
};

/// The figure as bytes of `format`. A map whose raster is empty is drawn as an empty frame.
std::string DrawMap(const MapFigure& figure, PlotFormat format);

struct HistogramFigure {
  std::vector<std::string> title;
  PlotAxis x;               ///< The value and its unit; [lo, hi] is split into counts.size() bins.
  std::vector<int> counts;  ///< Points per bin.
  int below = 0, above = 0;        ///< Points outside [x.lo, x.hi] (said in a note, not drawn).
  std::optional<ColourBar> bars;   ///< Bars coloured as the map colours their centre value.
};

/// The histogram as bytes of `format`: bars, axes with ticks (points on y), the title and the note.
std::string DrawHistogram(const HistogramFigure& figure, PlotFormat format);

/// A polyline; a NaN y breaks it. Segment i (from point i to i + 1) in segment_colours[i] where given,
/// else in `colour`.
struct LineSeries {
  std::vector<double> x, y;
  Rgba colour{0, 0, 0, 255};
  std::vector<Rgba> segment_colours;
  bool dashed = false;
  double width = 2;
};

struct LinePlotFigure {
  std::vector<std::string> title;
  PlotAxis x, y;
  std::vector<LineSeries> series;  ///< Drawn in order, clipped to the axes.
  std::vector<LegendEntry> legend;
  std::string footnote;
};

/// The plot as bytes of `format`: axes with ticks, the series, the legend below.
std::string DrawLinePlot(const LinePlotFigure& figure, PlotFormat format);

}  // namespace surfcap
