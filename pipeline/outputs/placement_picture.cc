#include "pipeline/outputs/placement_picture.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace surfcap {
namespace {

constexpr double kDeg = M_PI / 180;

const char* ObjectiveLabel(PlacementObjective o) {
  switch (o) {
    case PlacementObjective::kMinFeed: return "min feed over the part (m/s)";
    case PlacementObjective::kMeanCapability: return "mean velocity capability (m/s per rad/s)";
    case PlacementObjective::kCoverage: return "coverage (share of the points ok)";
  }
  return "";
}

std::uint32_t Argb(const Rgba& c) {
  return 0xff000000u | static_cast<std::uint32_t>(c[0]) << 16 | static_cast<std::uint32_t>(c[1]) << 8 | c[2];
}

}  // namespace

MapFigure PlacementFigure(const PlacementPicture& in) {
  const PlacementGrid& g = in.grid;
  double lo = 1e300, hi = -1e300;
  int infeasible = 0;
  for (const PlacementScore& s : g.scores) {
    if (!s.feasible) {
      ++infeasible;
      continue;
    }
    lo = std::min(lo, s.objective);
    hi = std::max(hi, s.objective);
  }
  const bool any = lo <= hi;
  if (any && !(hi > lo)) hi = lo + 1e-12 * std::max(1.0, std::abs(lo));
  // One block of pixels per cell, about 640 px in all; y up, so the raster's first row is the top one.
  const int cell = std::max(1, 640 / std::max(g.nx, g.ny));
  MapFigure f;
  f.raster.width = g.nx * cell;
  f.raster.height = g.ny * cell;
  f.raster.argb.assign(static_cast<size_t>(f.raster.width) * f.raster.height, 0);
  for (int iy = 0; iy < g.ny; ++iy) {
    for (int ix = 0; ix < g.nx; ++ix) {
      const PlacementScore& s = g.scores[iy * g.nx + ix];
      const std::uint32_t c = Argb(s.feasible ? MapColour(ColourMap::kViridis, (s.objective - lo) / (hi - lo))
                                              : kNeutralGrey);
      for (int py = (g.ny - 1 - iy) * cell; py < (g.ny - iy) * cell; ++py)
        std::fill_n(f.raster.argb.begin() + py * f.raster.width + ix * cell, cell, c);
    }
  }
  const double dx = g.nx > 1 ? (g.x_m.hi - g.x_m.lo) / (g.nx - 1) : 1e-3;
  const double dy = g.ny > 1 ? (g.y_m.hi - g.y_m.lo) / (g.ny - 1) : 1e-3;
  f.x = {"x of the part's bottom-face centre, base frame (mm)", (g.x_m.lo - dx / 2) * 1e3, (g.x_m.hi + dx / 2) * 1e3};
  f.y = {"y (mm)", (g.y_m.lo - dy / 2) * 1e3, (g.y_m.hi + dy / 2) * 1e3};
  char line[256];
  std::snprintf(line, sizeof line, "%s: placement objective %s, robot %s", in.part_name.c_str(),
                PlacementObjectiveName(in.objective), in.robot_name.c_str());
  f.title.push_back(line);
  const PlacementParameters& b = in.best;
  std::snprintf(line, sizeof line,
                "over x-y at the optimum's z = %.0f mm, yaw %.1f deg, roll %.1f deg, pitch %.1f deg, tool roll "
                "%.1f deg",
                b.bottom_centre_in_base_m.z() * 1e3, b.yaw_rad / kDeg, b.roll_rad / kDeg, b.pitch_rad / kDeg,
                b.tool_roll_rad / kDeg);
  f.title.push_back(line);
  std::snprintf(line, sizeof line, "%d x %d positions, each scored on the same %d surface points as the search",
                g.nx, g.ny, in.sample_points);
  f.title.push_back(line);
  if (any) {
    f.colour_bar = ColourBar{ColourMap::kViridis, {lo, hi}, ObjectiveLabel(in.objective)};
  } else {
    f.centre_note = "no feasible placement at this z and yaw";
  }
  const Rgba red{220, 30, 30, 255}, black{0, 0, 0, 255}, orange{255, 140, 0, 255};
  f.markers.push_back({b.bottom_centre_in_base_m.x() * 1e3, b.bottom_centre_in_base_m.y() * 1e3, "optimum", red});
  if (in.start) {
    f.markers.push_back({in.start->bottom_centre_in_base_m.x() * 1e3, in.start->bottom_centre_in_base_m.y() * 1e3,
                         "start", orange});
  }
  const bool base_inside = f.x.lo <= 0 && 0 <= f.x.hi && f.y.lo <= 0 && 0 <= f.y.hi;
  if (base_inside) f.markers.push_back({0, 0, "robot base", black});
  f.legend.push_back({LegendEntry::Mark::kSwatch, kNeutralGrey,
                      std::to_string(infeasible) + " of " + std::to_string(g.nx * g.ny) +
                          " cells infeasible (grey: coverage below --min-coverage)"});
  f.legend.push_back({LegendEntry::Mark::kCross, red, "optimum of the search (NAME_placement.json)"});
  if (in.start) {
    std::snprintf(line, sizeof line, "start: the job's own placement (z = %.0f mm, yaw %.1f deg)",
                  in.start->bottom_centre_in_base_m.z() * 1e3, in.start->yaw_rad / kDeg);
    f.legend.push_back({LegendEntry::Mark::kCross, orange, line});
  }
  if (base_inside) f.legend.push_back({LegendEntry::Mark::kCross, black, "robot base origin"});
  f.footnote = "seen from above: base-frame x to the right, y up; each cell scored on the best of the allowed branches";
  return f;
}

}  // namespace surfcap
