// Writing CAD models (STEP) through the CAD module: surfcap's own generated parts, never user data.
#pragma once

#include <string>
#include <vector>

namespace surfcap {

/// A height field over the square [-half_width, half_width]^2 (m), as a STEP solid: its top a C2
/// bicubic B-spline interpolating the heights at an n x n grid of nodes, walls and a flat bottom at
/// z = 0 (or the top face alone). The grid may reach beyond the part (grid_half_width_m): the spline
/// is then trimmed to the part, which keeps the interpolation's end effects out of it (without a
/// margin, WP1's top was 15 deg off in its normal 1 mm from the edge).
struct HeightFieldSolid {
  double half_width_m = 0.125;       ///< The part's.
  double grid_half_width_m = 0.125;  ///< The grid's, >= half_width_m.
  int nodes_per_side = 0;
  std::vector<double> heights_m;  ///< Node i + j n at (-g + i h, -g + j h), h = 2 g / (n - 1), g the grid's.
  bool closed = true;
};

/// Writes `field` to `path` (via a temporary file, renamed). Throws SurfcapError: kExitIo when the file
/// cannot be written, kExitInternal when the CAD module is missing or OpenCASCADE fails.
void WriteHeightFieldStep(const HeightFieldSolid& field, const std::string& path);

/// The entry point the CAD module exports: 0, or an ExitCode with the message in `error`.
using HeightFieldStepWriter = int (*)(const HeightFieldSolid& field, const std::string& path,
                                      std::string& error);
inline constexpr char kHeightFieldStepWriter[] = "surfcap_write_height_field_step";

}  // namespace surfcap
