// A map picture: the part rendered along the view direction (pipeline/outputs/top_view.h) and drawn
// as a figure (pipeline/outputs/figure.h) with axes in the part's unit named after the part-frame
// directions they run along, the view direction in a footnote and an arrow towards the robot base.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/io/parallel_writer.h"
#include "pipeline/io/ply_writer.h"
#include "pipeline/outputs/figure.h"
#include "pipeline/outputs/html_report.h"
#include "pipeline/outputs/map_statistics.h"
#include "pipeline/outputs/scalar_map.h"
#include "pipeline/outputs/top_view.h"

namespace surfcap {

struct MapPicture {
  std::vector<std::string> title;
  std::optional<ColourBar> colour_bar;  ///< Absent when no point has a value.
  std::vector<LegendEntry> legend;
  std::optional<Eigen::Vector3d> base_in_part_m;  ///< The robot base's origin in the part frame, m.
  std::string centre_note;                        ///< MapFigure::centre_note.
};

/// The rasterised surface (pipeline/outputs/top_view.h) in `colours` (one per vertex) with `overlays`
/// (positions in `unit`, `metres_per_unit` m each), ready to draw. The view is from the approach side.
MapFigure MapPictureFigure(const SurfaceView& view, const std::vector<Rgba>& colours,
                           const std::vector<const PlyMesh*>& overlays, const std::string& unit,
                           double metres_per_unit, const MapPicture& picture);

/// With sources.write_png, draws what `make` returns into `path` + "." + the plot format's name through
/// `writer`; with `report`, keeps a PNG of the same figure there, captioned `caption`, for
/// NAME_report.html. `make` runs on the writer's thread: what it reads must stay unchanged until
/// writer.Flush().
void WriteMapPicture(ParallelWriter& writer, const std::string& path, const MapSources& sources,
                     ReportPicture* report, const std::string& caption, std::function<MapFigure()> make);

/// The histogram of `value` where ok over the colour range `range`, 60 bins coloured by `map`, as a PNG
/// for the report: captioned `caption`, titled `title`, its x axis `axis_label`.
ReportPicture HistogramPicture(const std::string& caption, const std::string& title,
                               const std::string& axis_label, const Values& value, const std::vector<bool>& ok,
                               const std::array<double, 2>& range, ColourMap map);

/// A legend line for the grey of the points without a value: "`count` points `what`".
LegendEntry NotOkLegend(int count, const std::string& what);

/// An axis direction's name: "x", "-y", or "(0.71, 0, 0.71)".
std::string DirectionName(const Eigen::Vector3d& direction);

}  // namespace surfcap
