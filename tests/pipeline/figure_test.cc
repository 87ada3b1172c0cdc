// The Cairo figures: tick choice and labels, and that a map and a histogram come out as valid PNG,
// SVG and PDF with their title, raster, colour bar and bars drawn where the layout puts them.
#include "pipeline/outputs/figure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "pipeline/outputs/map_statistics.h"
#include "test_png.h"

namespace surfcap {
namespace {

TEST(NiceTicks, RoundStepsInsideTheRange) {
  EXPECT_EQ(NiceTicks(0, 1, 6), (std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1}));
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> centre(-1e3, 1e3), exponent(-6, 4);
  for (int trial = 0; trial < 2000; ++trial) {
    const double span = std::pow(10.0, exponent(rng)), lo = centre(rng) * span / 100, hi = lo + span;
    const int target = 2 + trial % 9;
    const std::vector<double> t = NiceTicks(lo, hi, target);
    ASSERT_GE(t.size(), 2u) << lo << " " << hi;
    EXPECT_LE(static_cast<int>(t.size()), 3 * target) << lo << " " << hi;
    const double step = t[1] - t[0];
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 || std::abs(mantissa - 5) < 1e-6)
        << step;
    for (size_t i = 0; i < t.size(); ++i) {
      EXPECT_GE(t[i], lo - 1e-9 * span);
      EXPECT_LE(t[i], hi + 1e-9 * span);
      EXPECT_NEAR(t[i] / step, std::round(t[i] / step), 1e-6);  // multiples of the step
      if (i > 0) EXPECT_NEAR(t[i] - t[i - 1], step, 1e-9 * step);
    }
  }
}

TEST(NiceTicks, DegenerateRanges) {
  EXPECT_EQ(NiceTicks(3, 3), std::vector<double>{3});
  EXPECT_TRUE(NiceTicks(NAN, 1).empty());
  EXPECT_TRUE(NiceTicks(0, INFINITY).empty());
  EXPECT_TRUE(NiceTicks(2, 1).empty());
}

TEST(TickLabel, ShortAndNeverMinusZero) {
  EXPECT_EQ(TickLabel(0.25, 0.05), "0.25");
  EXPECT_EQ(TickLabel(0.2, 0.2), "0.2");
  EXPECT_EQ(TickLabel(120, 20), "120");
  EXPECT_EQ(TickLabel(-1e-17, 0.1), "0");
  EXPECT_EQ(TickLabel(-0.0, 1), "0");
  EXPECT_EQ(TickLabel(1.5e-5, 1e-6), "1.5e-05");
  EXPECT_EQ(TickLabel(2e6, 1e6), "2e+06");
}

TEST(PlotFormat, NamesRoundTrip) {
  for (PlotFormat f : {PlotFormat::kPng, PlotFormat::kSvg, PlotFormat::kPdf})
    EXPECT_EQ(ParsePlotFormat(PlotFormatName(f)), f);
  EXPECT_THROW(ParsePlotFormat("jpg"), std::invalid_argument);
}

// A 300 x 200 raster, red in its middle third, on a map with a title and a colour bar.
MapFigure RedSquareFigure() {
  MapFigure f;
  f.title = {"test part: a quantity", "second line"};
  f.x = {"x (mm)", -150, 150};
  f.y = {"y (mm)", -100, 100};
  f.raster.width = 300;
  f.raster.height = 200;
  f.raster.argb.assign(300 * 200, 0);
  for (int y = 67; y < 133; ++y) {
    for (int x = 100; x < 200; ++x) f.raster.argb[y * 300 + x] = 0xffff0000u;
  }
  f.colour_bar = ColourBar{ColourMap::kViridis, {0, 0.4}, "feed (m/s)"};
  f.legend = {{LegendEntry::Mark::kSwatch, kNeutralGrey, "12 points not ok"}};
  f.towards_base = Eigen::Vector2d(0, 1);
  f.base_label = "robot base, 0.53 m";
  f.footnote = "orthographic view along -z";
  return f;
}

TEST(DrawMap, PngHasTitleRasterAndColourBar) {
  const std::string png = DrawMap(RedSquareFigure(), PlotFormat::kPng);
  const test::PngContent all = test::InspectPng(png);
  ASSERT_TRUE(all.valid);
  // Layout: 95 px left of the map, the map (300 px wide, at least 200 high), 24 px, the bar's 150, 20.
  EXPECT_EQ(all.width, 95 + 300 + 24 + 150 + 20);
  EXPECT_GT(all.height, 200 + 60);
  // The title: dark pixels in its band; the red square where the raster has it (the map starts below
  // the two title lines, 10 + 20 + 18 + 12 = 60 px down; its bottom right, clear of the base arrow's
  // card in the map's top left corner).
  EXPECT_GT(test::InspectPng(png, 20, 10, 300, 36).non_white_share, 0.05);
  const test::PngContent square = test::InspectPng(png, 95 + 150, 60 + 115, 95 + 195, 60 + 130);
  EXPECT_EQ(square.distinct_colours, 1);
  EXPECT_GT(square.colourful_share, 0.99);
  // The colour bar: a gradient of many colours.
  EXPECT_GT(test::InspectPng(png, 95 + 300 + 24 + 4, 70, 95 + 300 + 24 + 24, 250).distinct_colours, 100);
}

TEST(DrawMap, SvgAndPdf) {
  const std::string svg = DrawMap(RedSquareFigure(), PlotFormat::kSvg);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  const std::string pdf = DrawMap(RedSquareFigure(), PlotFormat::kPdf);
  EXPECT_EQ(pdf.rfind("%PDF", 0), 0u);
  EXPECT_NE(pdf.find("%%EOF"), std::string::npos);
}

TEST(DrawMap, EmptyRasterIsAnEmptyFrame) {
  MapFigure f = RedSquareFigure();
  f.raster = {};
  f.colour_bar.reset();
  const test::PngContent c = test::InspectPng(DrawMap(f, PlotFormat::kPng));
  ASSERT_TRUE(c.valid);
  EXPECT_EQ(c.width, 95 + 200 + 24 + 20);
  EXPECT_EQ(c.colourful_share, 0);
}

TEST(DrawHistogram, BarsDrawn) {
  HistogramFigure h{{"title"}, {"H (1/m)", -1, 1}, {1, 5, 10, 5, 1}, 2, 0,
                    ColourBar{ColourMap::kCoolWarm, {-1, 1}, "H (1/m)"}};
  const std::string png = DrawHistogram(h, PlotFormat::kPng);
  const test::PngContent c = test::InspectPng(png);
  ASSERT_TRUE(c.valid);
  EXPECT_EQ(c.width, 760);
  EXPECT_GT(c.colourful_share, 0.02);  // the outer bars are saturated blue and red
  EXPECT_EQ(DrawHistogram(h, PlotFormat::kSvg).rfind("<?xml", 0), 0u);
}

TEST(HistogramOf, EveryOkPointCountedOnce) {
  Values v = {-2, -1, -0.5, 0, 0.5, 1, 2, 7};
  std::vector<bool> ok = {true, true, true, true, true, true, true, false};
  const Histogram h = HistogramOf(v, ok, -1, 1, 4);
  EXPECT_EQ(h.counts, (std::vector<int>{1, 1, 1, 2}));  // 1 (the top edge) in the last bin
  EXPECT_EQ(h.below, 1);
  EXPECT_EQ(h.above, 1);
}

}  // namespace
}  // namespace surfcap
