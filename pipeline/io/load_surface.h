// Loads a workpiece: binary STL through surfcap's own reader (pipeline/io/stl_reader.h), other meshes
// through assimp (ASCII STL, PLY with faces, OBJ, OFF), point clouds through PCL (PCD, PLY without
// faces) or surfcap's own reader (XYZ text). Every file is validated first
// (pipeline/io/input_validation.h); assimp and PCL then parse it in a child process
// (pipeline/io/isolated_parse.h), so a file that still crashes them is refused, not fatal. Converted once to
// SI.
#pragma once

#include <string>
#include <vector>

#include "geometry/surface/surface_samples.h"
#include "pipeline/io/input_validation.h"

namespace surfcap {

/// How a CAD model (STEP, IGES, BREP) becomes points: OpenCASCADE's BRepMesh_IncrementalMesh.
struct CadMeshOptions {
  /// Chord tolerance: the mesh is within this of the surface. 0.015 gives the reference workpieces as
  /// STEP (surfcap workpiece wp1 -o wp1.step) about as many points as their STL meshes have: WP1 8,288
  /// and WP2 27,218, geometric mean 15,000, against 16,377.
  double deflection_mm = 0.015;
  double angular_deflection_deg = 28.6;  ///< Largest angle between neighbouring facets' normals (0.5 rad).
  /// > 0: instead of the tessellator, an even grid in each face's (u, v), about this far apart on the
  /// surface (mm), the nodes inside the face's boundary, two triangles per cell inside.
  double spacing_mm = 0;
  void Check() const;  ///< Throws std::invalid_argument.
};

/// CAD nodes at one position whose exact normals differ by less than this are one vertex (the
/// analysis's default sharp-edge angle: what it would not split, the loader does not either).
constexpr double kCadSeamAngleDeg = 30;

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
/// A CAD model (STEP, IGES, BREP) is read in its own length unit (OpenCASCADE converts to mm; `unit`
/// is ignored), tessellated as `cad` says, and every vertex gets the exact values of its face
/// (SurfaceSamples::exact, cad_face); nodes where faces meet smoothly are one vertex, across creases
/// each face keeps its own (WeldSmoothSeams).
LoadedSurface LoadSurface(const std::string& path, LengthUnit unit, const CadMeshOptions& cad = {});
/// The same for a file already read: `data` is its whole content (ReadWholeFile(path)).
LoadedSurface LoadSurface(const std::string& path, const std::string& data, LengthUnit unit,
                          const CadMeshOptions& cad = {});

// The two library-backed readers (each in its own translation unit; heavy headers).
// Every reader returns metres: the file's coordinates times `metres_per_unit`.
SurfaceSamples LoadMeshWithAssimp(const std::string& path, const std::string& data, const InputInfo& info,
                                  double metres_per_unit);
SurfaceSamples LoadCloudWithPcl(const std::string& path, const InputInfo& info, double metres_per_unit);
/// The CAD module (load_cad_occt.cc), in the parser's child: metres, exact values per vertex.
SurfaceSamples LoadCadWithOcct(const std::string& path, const InputInfo& info, const CadMeshOptions& options);
/// Plain text: one point per line, "x y z" or "x y z nx ny nz", separated by spaces, tabs or commas;
/// '#' starts a comment.
SurfaceSamples ParseXyz(const std::string& path, const std::string& data, double metres_per_unit);

}  // namespace surfcap
