#include "pipeline/outputs/map_picture.h"

#include <cmath>
#include <cstdio>


namespace surfcap {
namespace {

std::string Rounded(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", std::abs(v) < 5e-3 ? 0.0 : v);
  std::string s = text;
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  return s;
}

// Where the base is as seen in the picture, and its distance from the part's centre.
void PointToBase(MapFigure& figure, const SurfaceView& view, double metres_per_unit,
                 const Eigen::Vector3d& base_in_part_m) {
  const Eigen::Vector3d to_base = base_in_part_m - view.centre * metres_per_unit;
  const Eigen::Vector2d in_view(to_base.dot(view.right), to_base.dot(view.up));
  char text[96];
  if (in_view.norm() <= 0.02 * to_base.norm()) {
    figure.towards_base = Eigen::Vector2d::Zero();
    std::snprintf(text, sizeof text, "robot base %s the part, %.2f m",
                  to_base.dot(view.towards_viewer) < 0 ? "behind" : "in front of", to_base.norm());
  } else {
    figure.towards_base = in_view;
    std::snprintf(text, sizeof text, "robot base, %.2f m", to_base.norm());
  }
  figure.base_label = text;
}

}  // namespace

void WriteMapPicture(ParallelWriter& writer, const std::string& path, const MapSources& sources,
                     ReportPicture* report, const std::string& caption, std::function<MapFigure()> make) {
  const PlotFormat format = sources.plot_format;
  const std::string file = path + "." + PlotFormatName(format);
  if (report) report->title = caption;
  if (!sources.write_png) {
    if (report) report->png = DrawMap(make(), PlotFormat::kPng);
    return;
  }
  if (report) report->file = file;
  writer.File(file, [make = std::move(make), format, report] {
    const MapFigure figure = make();
    std::string bytes = DrawMap(figure, format);
    if (report) report->png = format == PlotFormat::kPng ? bytes : DrawMap(figure, PlotFormat::kPng);
    return bytes;
  });
}

ReportPicture HistogramPicture(const std::string& caption, const std::string& title,
                               const std::string& axis_label, const Values& value, const std::vector<bool>& ok,
                               const std::array<double, 2>& range, ColourMap map) {
  const Histogram h = HistogramOf(value, ok, range[0], range[1], 60);
  HistogramFigure figure{{title}, {axis_label, range[0], range[1]}, h.counts, h.below, h.above,
                         ColourBar{map, range, axis_label}};
  return {caption, "", DrawHistogram(figure, PlotFormat::kPng), true};
}

LegendEntry NotOkLegend(int count, const std::string& what) {
  return {LegendEntry::Mark::kSwatch, kNeutralGrey, std::to_string(count) + " points " + what};
}

std::string DirectionName(const Eigen::Vector3d& direction) {
  const Eigen::Vector3d d = direction.normalized();
  for (int axis = 0; axis < 3; ++axis) {
    if (std::abs(d[axis]) > 1 - 1e-9) return std::string(d[axis] < 0 ? "-" : "") + "xyz"[axis];
  }
  return "(" + Rounded(d.x()) + ", " + Rounded(d.y()) + ", " + Rounded(d.z()) + ")";
}

MapFigure MapPictureFigure(const SurfaceView& surface, const std::vector<Rgba>& colours,
                           const std::vector<const PlyMesh*>& overlays, const std::string& unit,
                           double metres_per_unit, const MapPicture& picture) {
  TopView view = ShadeTopView(surface, colours, overlays);
  MapFigure figure;
  figure.title = picture.title;
  figure.x = {DirectionName(view.right) + " (" + unit + ")", view.right_lo, view.right_hi};
  figure.y = {DirectionName(view.up) + " (" + unit + ")", view.up_lo, view.up_hi};
  figure.raster = std::move(view.raster);
  figure.colour_bar = picture.colour_bar;
  figure.legend = picture.legend;
  figure.centre_note = picture.centre_note;
  if (picture.base_in_part_m) PointToBase(figure, surface, metres_per_unit, *picture.base_in_part_m);
  figure.footnote = "orthographic view along " + DirectionName(-surface.towards_viewer) +
                    " of the part frame, from the approach side; shaded by the surface normal";
  return figure;
}

}  // namespace surfcap
