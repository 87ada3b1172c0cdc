// Loads a workpiece: binary STL through surfcap's own reader (pipeline/io/stl_reader.h), other meshes
// through assimp (ASCII STL, PLY with faces, OBJ, OFF), point clouds through PCL (PCD, PLY without
// faces) or surfcap's own reader (XYZ text). Every file is validated first
// (pipeline/io/input_validation.h); assimp and PCL then parse it in a child process
// (pipeline/io/isolated_parse.h), so a file that still crashes them is refused, not fatal. Converted once to
// SI.
#pragma once

#include <string>
#include <vector>

#include "geometry/surface_samples.h"
#include "pipeline/io/input_validation.h"

namespace surfcap {

/// Length units of input files.
enum class LengthUnit { kMillimetre, kMetre, kInch };
/// "mm", "m", "in"; throws std::invalid_argument saying what is expected.
LengthUnit ParseLengthUnit(const std::string& s);
const char* LengthUnitName(LengthUnit u);
double MetresPerUnit(LengthUnit u);

struct LoadedSurface {
  SurfaceSamples samples;  ///< In metres, part frame. Meshes are welded.
  InputInfo info;
  std::vector<std::string> warnings;  ///< Plausibility warnings (size, duplicates, dropped faces).
  int dropped_faces = 0;              ///< Degenerate faces removed by the weld (repeated corners).
};

/// Throws SurfcapError(kExitBadInput) with "<path>: <problem>" for any file it cannot use: missing,
/// empty, unknown extension, malformed, truncated, no faces/points, NaN or infinite coordinates.
LoadedSurface LoadSurface(const std::string& path, LengthUnit unit);
/// The same for a file already read: `data` is its whole content (ReadWholeFile(path)).
LoadedSurface LoadSurface(const std::string& path, const std::string& data, LengthUnit unit);

// The two library-backed readers (each in its own translation unit; heavy headers).
// Every reader returns metres: the file's coordinates times `metres_per_unit`.
SurfaceSamples LoadMeshWithAssimp(const std::string& path, const std::string& data, const InputInfo& info,
                                  double metres_per_unit);
SurfaceSamples LoadCloudWithPcl(const std::string& path, const InputInfo& info, double metres_per_unit);
/// Plain text: one point per line, "x y z" or "x y z nx ny nz", separated by spaces, tabs or commas;
/// '#' starts a comment.
SurfaceSamples ParseXyz(const std::string& path, const std::string& data, double metres_per_unit);

}  // namespace surfcap
