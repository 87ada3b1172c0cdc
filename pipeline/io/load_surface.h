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
  /// Chord tolerance: the mesh is within this of the surface, mm. 0 (the default): DefaultDeflectionMm
  /// of the part's bounding-box diagonal.
  double deflection_mm = 0;
  double angular_deflection_deg = 28.6;  ///< Largest angle between neighbouring facets' normals (0.5 rad).
  /// > 0: instead of the tessellator, an even grid in each face's (u, v), about this far apart on the
  /// surface (mm), the nodes inside the face's boundary, two triangles per cell inside.
  double spacing_mm = 0;
  bool progress = false;  ///< OpenCASCADE's progress (reading, transferring, tessellating) on stderr.
  /// Where the reader writes that progress: LoadSurface's copy of stderr for the parser's child
  /// process, whose own stderr is silenced; -1: nowhere.
  int progress_fd = -1;
  void Check() const;  ///< Throws std::invalid_argument.
};

/// The default chord tolerance for a part whose bounding box has this diagonal: 0.015 mm, or 4e-5 of
/// the diagonal where that is larger. 0.015 mm gives the reference workpieces (250 x 250 x 75 mm,
/// diagonal 362 mm) as STEP about as many points as their STL meshes have (WP1 8,288 and WP2 27,218
/// against 16,377 geometric mean); a larger part gets a proportional one, which keeps the node count
/// of a shape independent of its scale (a triangle across a radius r spans sqrt(8 r deflection)).
/// OpenCASCADE's hammer.iges (27 m diagonal) gets 1.1 mm instead of 0.015 mm: 2 s, not 10 minutes.
/// The values at the nodes are exact whatever the deflection; it sets how densely they sample.
inline double DefaultDeflectionMm(double diagonal_mm) {
  return diagonal_mm * 4e-5 > 0.015 ? diagonal_mm * 4e-5 : 0.015;
}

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
  CadMeshOptions cad;                 ///< CAD input: the options used, the default deflection resolved.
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
/// The CAD module's projection (reader_modules.h, kCadProjectorEntryPoint), in the calling process.
SurfaceSamples ProjectWithOcct(const std::string& path, const InputInfo& info,
                               const std::vector<Eigen::Vector3d>& queries_m,
                               const std::vector<int>& face_hints);
/// Each of `queries_m` (part frame, m, as LoadSurface gives a CAD file) onto the nearest face of the CAD
/// file at `path` (its `face_hints`, LoadSurface's cad_face of a nearby vertex, tried first): per query
/// the point on the face, its exact values (undefined where no face takes the point) and the face, in
/// the parser's child process (isolated_parse.h). Throws SurfcapError like LoadSurface.
SurfaceSamples ProjectOntoCadFile(const std::string& path, const InputInfo& info,
                                  const std::vector<Eigen::Vector3d>& queries_m,
                                  const std::vector<int>& face_hints);
/// Plain text: one point per line, "x y z" or "x y z nx ny nz", separated by spaces, tabs or commas;
/// '#' starts a comment.
SurfaceSamples ParseXyz(const std::string& path, const std::string& data, double metres_per_unit);

}  // namespace surfcap
