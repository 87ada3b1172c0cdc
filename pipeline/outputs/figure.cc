#include "pipeline/outputs/figure.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace surfcap {

const char* PlotFormatName(PlotFormat format) {
  switch (format) {
    case PlotFormat::kPng: return "png";
    case PlotFormat::kSvg: return "svg";
    case PlotFormat::kPdf: return "pdf";
  }
  return "png";
}

PlotFormat ParsePlotFormat(const std::string& name) {
  for (PlotFormat f : {PlotFormat::kPng, PlotFormat::kSvg, PlotFormat::kPdf}) {
    if (name == PlotFormatName(f)) return f;
  }
  throw std::invalid_argument("unknown plot format '" + name + "' (expected png, svg or pdf)");
}

std::vector<double> NiceTicks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi < lo) return {};
  if (hi - lo <= 1e-12 * std::max(1.0, std::abs(lo))) return {lo};
  target = std::max(target, 2);
  const double rough = (hi - lo) / target;
  const double decade = std::pow(10.0, std::floor(std::log10(rough)));
  double best_step = decade;
  int best_miss = 1 << 30;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    const double step = m * decade;
    const int count = static_cast<int>(std::floor(hi / step + 1e-9) - std::ceil(lo / step - 1e-9)) + 1;
    if (count < 2) continue;
    const int miss = std::abs(count - target);
    if (miss < best_miss) best_miss = miss, best_step = step;
  }
  std::vector<double> ticks;
  for (double k = std::ceil(lo / best_step - 1e-9); k * best_step <= hi + 1e-9 * best_step; k += 1)
    ticks.push_back(k * best_step);
  return ticks;
}

std::string TickLabel(double value, double step) {
  char text[32];
  if (std::abs(value) < 1e-9 * std::max(std::abs(step), 1e-300)) value = 0;
  const double magnitude = std::max(std::abs(value), std::abs(step));
  if (step > 0 && magnitude < 1e5 && step >= 1e-4) {
    const int decimals = std::max(0, static_cast<int>(std::ceil(-std::log10(step) - 1e-9)));
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
  } else {
    std::snprintf(text, sizeof text, "%.3g", value);
  }
  std::string s = text;
  if (s.find_first_not_of("-0.") == std::string::npos) s = "0";  // "-0", "-0.00"
  return s;
}

namespace {

// Cairo's context and surface, released together.
struct Canvas {
  cairo_surface_t* surface = nullptr;
  cairo_t* cr = nullptr;
  std::string bytes;  // what the SVG and PDF surfaces write
  PlotFormat format;

  Canvas(PlotFormat f, int width, int height) : format(f) {
    if (f == PlotFormat::kPng) {
      surface = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, width, height);
    } else if (f == PlotFormat::kSvg) {
      surface = cairo_svg_surface_create_for_stream(Append, &bytes, width, height);
    } else {
      surface = cairo_pdf_surface_create_for_stream(Append, &bytes, width, height);
    }
    cr = cairo_create(surface);
    if (cairo_status(cr) != CAIRO_STATUS_SUCCESS)
      throw std::runtime_error(std::string("cairo: ") + cairo_status_to_string(cairo_status(cr)));
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_paint(cr);
  }
  ~Canvas() {
    cairo_destroy(cr);
    cairo_surface_destroy(surface);
  }
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  static cairo_status_t Append(void* closure, const unsigned char* data, unsigned int length) {
    static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
    return CAIRO_STATUS_SUCCESS;
  }

  std::string Finish() {
    cairo_destroy(cr);
    cr = nullptr;
    if (format == PlotFormat::kPng) {
      cairo_surface_write_to_png_stream(surface, Append, &bytes);
    } else {
      cairo_surface_finish(surface);
    }
    const cairo_status_t status = cairo_surface_status(surface);
    if (status != CAIRO_STATUS_SUCCESS) throw std::runtime_error(std::string("cairo: ") + cairo_status_to_string(status));
    return std::move(bytes);
  }
};

void SetColour(cairo_t* cr, const Rgba& c) { cairo_set_source_rgb(cr, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0); }

enum class Align { kLeft, kCentre, kRight };

// Text with its baseline at y, aligned about x.
void Text(cairo_t* cr, double x, double y, const std::string& s, double size, Align align = Align::kLeft,
          bool bold = false) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  cairo_text_extents_t e;
  cairo_text_extents(cr, s.c_str(), &e);
  const double shift = align == Align::kLeft ? 0 : align == Align::kCentre ? e.x_advance / 2 : e.x_advance;
  cairo_move_to(cr, x - shift, y);
  cairo_show_text(cr, s.c_str());
}

// Text running upwards, centred on (x, y), its baseline at x.
void VerticalText(cairo_t* cr, double x, double y, const std::string& s, double size) {
  cairo_save(cr);
  cairo_translate(cr, x, y);
  cairo_rotate(cr, -M_PI / 2);
  Text(cr, 0, 0, s, size, Align::kCentre);
  cairo_restore(cr);
}

// A rectangle in the canvas, pixels, y down.
struct Box {
  double left, top, width, height;
  double right() const { return left + width; }
  double bottom() const { return top + height; }
};

// Maps an axis' range onto [from, to] pixels.
double ToPixel(double v, const PlotAxis& a, double from, double to) {
  const double span = a.hi - a.lo;
  return span > 0 ? from + (v - a.lo) / span * (to - from) : 0.5 * (from + to);
}

// The frame, ticks pointing out, tick labels and the axis labels.
void DrawAxes(cairo_t* cr, const Box& box, const PlotAxis& x, const PlotAxis& y) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, box.left, box.top, box.width, box.height);
  cairo_stroke(cr);
  const std::vector<double> xt = NiceTicks(x.lo, x.hi, std::max(2, static_cast<int>(box.width / 110)));
  const double xstep = xt.size() > 1 ? xt[1] - xt[0] : 1;
  for (double t : xt) {
    const double px = ToPixel(t, x, box.left, box.right());
    cairo_move_to(cr, px, box.bottom());
    cairo_line_to(cr, px, box.bottom() + 6);
    cairo_stroke(cr);
    Text(cr, px, box.bottom() + 22, TickLabel(t, xstep), 13, Align::kCentre);
  }
  const std::vector<double> yt = NiceTicks(y.lo, y.hi, std::max(2, static_cast<int>(box.height / 90)));
  const double ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
  for (double t : yt) {
    const double py = ToPixel(t, y, box.bottom(), box.top);
    cairo_move_to(cr, box.left, py);
    cairo_line_to(cr, box.left - 6, py);
    cairo_stroke(cr);
    Text(cr, box.left - 9, py + 5, TickLabel(t, ystep), 13, Align::kRight);
  }
  Text(cr, box.left + box.width / 2, box.bottom() + 44, x.label, 15, Align::kCentre);
  VerticalText(cr, box.left - 62, box.top + box.height / 2, y.label, 15);
}

// The title lines from `top`; returns the y below them.
double DrawTitle(cairo_t* cr, const std::vector<std::string>& title, double left, double top) {
  cairo_set_source_rgb(cr, 0, 0, 0);
  double y = top;
  for (size_t i = 0; i < title.size(); ++i) {
    y += i == 0 ? 20 : 18;
    Text(cr, left, y, title[i], i == 0 ? 17 : 13.5, Align::kLeft, i == 0);
  }
  return y + 12;
}

// A vertical colour bar with ticks and its label along its right side.
void DrawColourBar(cairo_t* cr, const ColourBar& bar, const Box& box) {
  const int steps = 256;
  for (int i = 0; i < steps; ++i) {
    SetColour(cr, MapColour(bar.map, (i + 0.5) / steps));
    const double y0 = box.bottom() - box.height * (i + 1) / steps;
    cairo_rectangle(cr, box.left, y0, box.width, box.height / steps + 0.5);
    cairo_fill(cr);
  }
  PlotAxis axis{bar.label, bar.range[0], bar.range[1]};
  if (!(axis.hi > axis.lo)) axis.hi = axis.lo + 1e-12 * std::max(1.0, std::abs(axis.lo));
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 1);
  cairo_rectangle(cr, box.left, box.top, box.width, box.height);
  cairo_stroke(cr);
  const std::vector<double> ticks = NiceTicks(axis.lo, axis.hi, 7);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : std::abs(axis.lo);
  for (double t : ticks) {
    const double py = ToPixel(t, axis, box.bottom(), box.top);
    cairo_move_to(cr, box.right(), py);
    cairo_line_to(cr, box.right() + 5, py);
    cairo_stroke(cr);
    Text(cr, box.right() + 8, py + 5, TickLabel(t, step), 13);
  }
  VerticalText(cr, box.right() + 85, box.top + box.height / 2, bar.label, 15);
}

void DrawCross(cairo_t* cr, double x, double y, double r) {
  cairo_move_to(cr, x - r, y - r);
  cairo_line_to(cr, x + r, y + r);
  cairo_move_to(cr, x - r, y + r);
  cairo_line_to(cr, x + r, y - r);
  cairo_stroke(cr);
}

// One legend line per entry from (left, top); returns the y below them.
double DrawLegend(cairo_t* cr, const std::vector<LegendEntry>& legend, double left, double top) {
  double y = top;
  for (const LegendEntry& e : legend) {
    y += 20;
    SetColour(cr, e.colour);
    if (e.mark == LegendEntry::Mark::kSwatch) {
      cairo_rectangle(cr, left, y - 11, 24, 12);
      cairo_fill_preserve(cr);
      cairo_set_source_rgb(cr, 0, 0, 0);
      cairo_set_line_width(cr, 0.5);
      cairo_stroke(cr);
    } else if (e.mark == LegendEntry::Mark::kLine) {
      cairo_set_line_width(cr, 2.5);
      cairo_move_to(cr, left, y - 5);
      cairo_line_to(cr, left + 24, y - 5);
      cairo_stroke(cr);
    } else {
      cairo_set_line_width(cr, 2.5);
      DrawCross(cr, left + 12, y - 5, 6);
    }
    cairo_set_source_rgb(cr, 0, 0, 0);
    Text(cr, left + 34, y, e.text, 13);
  }
  return y;
}

// An arrow in the map's top-left corner towards the robot base (or a dot in a circle when the base
// lies along the view), on a white card.
void DrawBaseArrow(cairo_t* cr, const Eigen::Vector2d& towards, const std::string& label, const Box& map) {
  const double cx = map.left + 48, cy = map.top + 48, r = 30;
  cairo_text_extents_t e;
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, 13);
  cairo_text_extents(cr, label.c_str(), &e);
  cairo_set_source_rgba(cr, 1, 1, 1, 0.85);
  cairo_rectangle(cr, map.left + 6, map.top + 6, std::max(84.0, e.x_advance + 14), 104);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0, 0, 0);
  cairo_set_line_width(cr, 2);
  const double n = towards.norm();
  if (n < 1e-9) {
    cairo_arc(cr, cx, cy, 10, 0, 2 * M_PI);
    cairo_stroke(cr);
    cairo_arc(cr, cx, cy, 3, 0, 2 * M_PI);
    cairo_fill(cr);
  } else {
    const Eigen::Vector2d d(towards.x() / n, -towards.y() / n);  // y down on the canvas
    const Eigen::Vector2d tip(cx + r * d.x(), cy + r * d.y()), tail(cx - r * d.x(), cy - r * d.y());
    const Eigen::Vector2d side(-d.y(), d.x());
    cairo_move_to(cr, tail.x(), tail.y());
    cairo_line_to(cr, tip.x() - 10 * d.x(), tip.y() - 10 * d.y());
    cairo_stroke(cr);
    cairo_move_to(cr, tip.x(), tip.y());
    cairo_line_to(cr, tip.x() - 12 * d.x() + 6 * side.x(), tip.y() - 12 * d.y() + 6 * side.y());
    cairo_line_to(cr, tip.x() - 12 * d.x() - 6 * side.x(), tip.y() - 12 * d.y() - 6 * side.y());
    cairo_close_path(cr);
    cairo_fill(cr);
  }
  Text(cr, map.left + 13, map.top + 102, label, 13);
}

// `note` on a white card in the middle of the map.
void DrawCentreNote(cairo_t* cr, const std::string& note, const Box& map) {
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_BOLD);
  cairo_set_font_size(cr, 15);
  cairo_text_extents_t e;
  cairo_text_extents(cr, note.c_str(), &e);
  const double cx = map.left + map.width / 2, cy = map.top + map.height / 2;
  cairo_set_source_rgba(cr, 1, 1, 1, 0.9);
  cairo_rectangle(cr, cx - e.x_advance / 2 - 12, cy - 22, e.x_advance + 24, 34);
  cairo_fill(cr);
  cairo_set_source_rgb(cr, 0.6, 0.1, 0);
  Text(cr, cx, cy, note, 15, Align::kCentre, true);
}

constexpr double kLeftMargin = 95, kSideMargin = 24;

// The width of the widest of `lines` in the font at `size` (bold or not), px.
double WidestText(const std::vector<std::string>& lines, double size, bool bold) {
  cairo_surface_t* s = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t* cr = cairo_create(s);
  cairo_select_font_face(cr, "DejaVu Sans", CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, size);
  double widest = 0;
  for (const std::string& line : lines) {
    cairo_text_extents_t e;
    cairo_text_extents(cr, line.c_str(), &e);
    widest = std::max(widest, e.x_advance);
  }
  cairo_destroy(cr);
  cairo_surface_destroy(s);
  return widest;
}

// Wide enough for the title, the legend and the footnote as they are placed.
double TextWidth(const MapFigure& f) {
  double w = 0;
  if (!f.title.empty()) {
    w = kSideMargin + WidestText({f.title[0]}, 17, true);
    w = std::max(w, kSideMargin + WidestText({f.title.begin() + 1, f.title.end()}, 13.5, false));
  }
  std::vector<std::string> legend;
  for (const LegendEntry& e : f.legend) legend.push_back(e.text);
  w = std::max(w, kLeftMargin + 34 + WidestText(legend, 13, false));
  return std::max(w, kLeftMargin + WidestText({f.footnote}, 12.5, false)) + 16;
}

}  // namespace

std::string DrawMap(const MapFigure& f, PlotFormat format) {
  const int map_w = std::max(f.raster.width, 200), map_h = std::max(f.raster.height, 200);
  const double title_h = 16 + 20 + 18.0 * (std::max<size_t>(f.title.size(), 1) - 1) + 14;
  const double bar_w = f.colour_bar ? 150 : 0;
  const double legend_h = 20.0 * f.legend.size() + (f.footnote.empty() ? 0 : 22);
  const int width = static_cast<int>(std::ceil(std::max(kLeftMargin + map_w + kSideMargin + bar_w + 20, TextWidth(f))));
  const int height = static_cast<int>(title_h + map_h + 62 + legend_h + 14);
  Canvas canvas(format, width, height);
  cairo_t* cr = canvas.cr;
  const double map_top = DrawTitle(cr, f.title, kSideMargin, 10);
  const Box map{kLeftMargin, map_top, static_cast<double>(map_w), static_cast<double>(map_h)};
  if (f.raster.width > 0 && f.raster.height > 0) {
    cairo_surface_t* image = cairo_image_surface_create_for_data(
        reinterpret_cast<unsigned char*>(const_cast<std::uint32_t*>(f.raster.argb.data())), CAIRO_FORMAT_ARGB32,
        f.raster.width, f.raster.height, f.raster.width * 4);
    cairo_set_source_surface(cr, image, map.left, map.top);
    cairo_paint(cr);
    cairo_surface_destroy(image);
  }
  for (const PlotMarker& m : f.markers) {
    const double px = ToPixel(m.x, f.x, map.left, map.right()), py = ToPixel(m.y, f.y, map.bottom(), map.top);
    cairo_set_source_rgb(cr, 1, 1, 1);
    cairo_set_line_width(cr, 5);
    DrawCross(cr, px, py, 8);
    SetColour(cr, m.colour);
    cairo_set_line_width(cr, 2.5);
    DrawCross(cr, px, py, 8);
    Text(cr, px + 12, py - 8, m.label, 13, Align::kLeft, true);
  }
  if (f.towards_base) DrawBaseArrow(cr, *f.towards_base, f.base_label, map);
  if (!f.centre_note.empty()) DrawCentreNote(cr, f.centre_note, map);
  DrawAxes(cr, map, f.x, f.y);
  if (f.colour_bar) DrawColourBar(cr, *f.colour_bar, {map.right() + kSideMargin, map.top, 28, map.height});
  const double below = DrawLegend(cr, f.legend, map.left, map.bottom() + 56);
  if (!f.footnote.empty()) {
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    Text(cr, map.left, below + 22, f.footnote, 12.5);
  }
  return canvas.Finish();
}

std::string DrawHistogram(const HistogramFigure& f, PlotFormat format) {
  const int width = 760, plot_h = 300;
  const bool note = f.below > 0 || f.above > 0;
  const double title_h = 16 + 20 + 18.0 * (std::max<size_t>(f.title.size(), 1) - 1) + 14;
  const int height = static_cast<int>(title_h + plot_h + 62 + (note ? 22 : 0) + 10);
  Canvas canvas(format, width, height);
  cairo_t* cr = canvas.cr;
  const double top = DrawTitle(cr, f.title, kSideMargin, 10);
  const Box box{kLeftMargin, top, width - kLeftMargin - 30, static_cast<double>(plot_h)};
  int highest = 1;
  for (int c : f.counts) highest = std::max(highest, c);
  const PlotAxis y{"points", 0, highest * 1.05};
  const int bins = static_cast<int>(f.counts.size());
  for (int i = 0; i < bins; ++i) {
    const double lo = f.x.lo + (f.x.hi - f.x.lo) * i / bins, hi = f.x.lo + (f.x.hi - f.x.lo) * (i + 1) / bins;
    if (f.bars) {
      const double span = f.bars->range[1] - f.bars->range[0];
      SetColour(cr, MapColour(f.bars->map, span > 0 ? (0.5 * (lo + hi) - f.bars->range[0]) / span : 0.5));
    } else {
      cairo_set_source_rgb(cr, 0.3, 0.45, 0.7);
    }
    const double x0 = ToPixel(lo, f.x, box.left, box.right()), x1 = ToPixel(hi, f.x, box.left, box.right());
    const double y0 = ToPixel(f.counts[i], y, box.bottom(), box.top);
    cairo_rectangle(cr, x0, y0, std::max(0.5, x1 - x0 - 0.5), box.bottom() - y0);
    cairo_fill(cr);
  }
  DrawAxes(cr, box, f.x, y);
  if (note) {
    char text[160];
    std::snprintf(text, sizeof text, "not drawn: %d points below %s, %d above %s", f.below,
                  TickLabel(f.x.lo, std::abs(f.x.hi - f.x.lo) / 100).c_str(), f.above,
                  TickLabel(f.x.hi, std::abs(f.x.hi - f.x.lo) / 100).c_str());
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    Text(cr, box.left, box.bottom() + 70, text, 12.5);
  }
  return canvas.Finish();
}

std::string DrawLinePlot(const LinePlotFigure& f, PlotFormat format) {
  const int width = 1000, plot_h = 420;
  const double title_h = 16 + 20 + 18.0 * (std::max<size_t>(f.title.size(), 1) - 1) + 14;
  const double legend_h = 20.0 * f.legend.size() + (f.footnote.empty() ? 0 : 22);
  const int height = static_cast<int>(title_h + plot_h + 62 + legend_h + 14);
  Canvas canvas(format, width, height);
  cairo_t* cr = canvas.cr;
  const double top = DrawTitle(cr, f.title, kSideMargin, 10);
  const Box box{kLeftMargin, top, width - kLeftMargin - 30, static_cast<double>(plot_h)};
  cairo_save(cr);
  cairo_rectangle(cr, box.left, box.top, box.width, box.height);
  cairo_clip(cr);
  for (const LineSeries& line : f.series) {
    cairo_set_line_width(cr, line.width);
    if (line.dashed) {
      const double dash[2] = {8, 5};
      cairo_set_dash(cr, dash, 2, 0);
    } else {
      cairo_set_dash(cr, nullptr, 0, 0);
    }
    for (size_t i = 0; i + 1 < line.x.size(); ++i) {
      if (!std::isfinite(line.y[i]) || !std::isfinite(line.y[i + 1])) continue;
      SetColour(cr, i < line.segment_colours.size() ? line.segment_colours[i] : line.colour);
      cairo_move_to(cr, ToPixel(line.x[i], f.x, box.left, box.right()), ToPixel(line.y[i], f.y, box.bottom(), box.top));
      cairo_line_to(cr, ToPixel(line.x[i + 1], f.x, box.left, box.right()),
                    ToPixel(line.y[i + 1], f.y, box.bottom(), box.top));
      cairo_stroke(cr);
    }
  }
  cairo_restore(cr);
  DrawAxes(cr, box, f.x, f.y);
  const double below = DrawLegend(cr, f.legend, box.left, box.bottom() + 56);
  if (!f.footnote.empty()) {
    cairo_set_source_rgb(cr, 0.3, 0.3, 0.3);
    Text(cr, box.left, below + 22, f.footnote, 12.5);
  }
  return canvas.Finish();
}

}  // namespace surfcap
