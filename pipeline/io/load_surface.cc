#include "pipeline/io/load_surface.h"

#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

#include "geometry/cad/cad_seams.h"
#include "geometry/mesh/weld_vertices.h"
#include "pipeline/io/errors.h"
#include "pipeline/io/file_io.h"
#include "pipeline/io/isolated_parse.h"
#include "pipeline/io/ply_reader.h"
#include "pipeline/io/stl_reader.h"
#include "pipeline/io/text_precision.h"

namespace surfcap {

LengthUnit ParseLengthUnit(const std::string& s) {
  if (s == "mm") return LengthUnit::kMillimetre;
  if (s == "m") return LengthUnit::kMetre;
  if (s == "in") return LengthUnit::kInch;
  throw std::invalid_argument("expected mm, m or in, got '" + s + "'");
}

const char* LengthUnitName(LengthUnit u) {
  switch (u) {
    case LengthUnit::kMillimetre:
      return "mm";
    case LengthUnit::kMetre:
      return "m";
    case LengthUnit::kInch:
      return "in";
  }
  return "?";
}

double MetresPerUnit(LengthUnit u) {
  switch (u) {
    case LengthUnit::kMillimetre:
      return 1e-3;
    case LengthUnit::kMetre:
      return 1.0;
    case LengthUnit::kInch:
      return 0.0254;
  }
  return 1.0;
}

SurfaceSamples ParseXyz(const std::string& path, const std::string& data, double metres_per_unit) {
  SurfaceSamples s;
  size_t pos = 0;
  int line_no = 0;
  bool normals_known = false, with_normals = false;
  while (pos < data.size()) {
    size_t end = data.find('\n', pos);
    if (end == std::string::npos) end = data.size();
    ++line_no;
    std::string_view line(data.data() + pos, end - pos);
    pos = end + 1;
    const size_t hash = line.find('#');
    if (hash != std::string_view::npos) line = line.substr(0, hash);
    double v[7];
    int n = 0;
    size_t i = 0;
    bool bad = false;
    while (i < line.size()) {
      const char c = line[i];
      if (c == ' ' || c == '\t' || c == ',' || c == '\r') {
        ++i;
        continue;
      }
      if (n == 7) {
        bad = true;
        break;
      }
      const char* first = line.data() + i;
      const auto [ptr, ec] = std::from_chars(first, line.data() + line.size(), v[n]);
      if (ec != std::errc()) {
        // from_chars rejects "nan"/"inf" spellings with a sign or case it does not know; treat as bad.
        bad = true;
        break;
      }
      ++n;
      i += static_cast<size_t>(ptr - first);
    }
    if (n == 0 && !bad) continue;
    if (bad || (n != 3 && n != 6)) {
      throw InputError(path,
                       "line " + std::to_string(line_no) + ": expected 3 or 6 numbers (x y z [nx ny nz])");
    }
    if (!normals_known) {
      normals_known = true;
      with_normals = n == 6;
    } else if (with_normals != (n == 6)) {
      throw InputError(path, "line " + std::to_string(line_no) + ": mixes points with and without normals");
    }
    s.positions_m.push_back(Eigen::Vector3d(v[0], v[1], v[2]) * metres_per_unit);
    if (with_normals) s.normals.emplace_back(v[3], v[4], v[5]);
  }
  if (s.positions_m.empty()) throw InputError(path, "no points");
  return s;
}

namespace {

// Refuses coordinates no workpiece has: beyond kMaxCoordinateM from the origin (a corrupt file's 1e38,
// or a wrong --unit), where float32 files cannot even resolve millimetres.
void CheckCoordinateRange(const std::string& path, const std::vector<Eigen::Vector3d>& positions_m,
                          double metres_per_unit) {
  constexpr double kMaxCoordinateM = 1e8;  // beyond any georeferenced scan (UTM northing < 1e7 m)
  int far = 0, first = -1;
  for (size_t i = 0; i < positions_m.size(); ++i) {
    if (positions_m[i].cwiseAbs().maxCoeff() > kMaxCoordinateM && far++ == 0) first = static_cast<int>(i);
  }
  if (far == 0) return;
  char text[220];
  std::snprintf(text, sizeof text,
                "%d point%s coordinates beyond %.0e m (first: point %d, at %.3g in the file's unit): a "
                "corrupt file, or the wrong --unit",
                far, far == 1 ? " has" : "s have", kMaxCoordinateM, first,
                positions_m[first].cwiseAbs().maxCoeff() / metres_per_unit);
  throw InputError(path, text);
}

}  // namespace

void CadMeshOptions::Check() const {
  if (!(deflection_mm >= 0) || !std::isfinite(deflection_mm))
    throw std::invalid_argument("the deflection must be > 0 mm (or 0: the default for the part's size)");
  if (!(angular_deflection_deg > 0 && angular_deflection_deg <= 90))
    throw std::invalid_argument("the angular deflection must be in (0, 90] degrees");
  if (!(spacing_mm >= 0) || !std::isfinite(spacing_mm))
    throw std::invalid_argument("the spacing must be >= 0 mm");
}

SurfaceSamples ProjectOntoCadFile(const std::string& path, const InputInfo& info,
                                  const std::vector<Eigen::Vector3d>& queries_m,
                                  const std::vector<int>& face_hints) {
  // Reading the shape again, then a few projections per point (each ~10-100 us).
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  const size_t bytes = error ? 0 : static_cast<size_t>(size);
  IsolationLimits limits;
  limits.seconds = 60 + 2.0 * bytes / (1 << 20) + 1e-3 * queries_m.size();
  limits.megabytes = 4096 + 64 * static_cast<long>(bytes >> 20);
  return ParseIsolated(
      path, bytes, "OpenCASCADE", [&] { return ProjectWithOcct(path, info, queries_m, face_hints); }, limits);
}

namespace {

// A text file's coordinates' rounding, m (0 for binary and CAD input: float32's, or exact).
double TextCoordinatePrecision(const InputInfo& info, const std::string& data, const SurfaceSamples& samples,
                               double metres_per_unit) {
  const InputFormat f = info.format;
  const bool text = f == InputFormat::kStlAscii || f == InputFormat::kObj || f == InputFormat::kOff ||
                    f == InputFormat::kXyz ||
                    (f == InputFormat::kPly && ParsePlyHeader("", data).format == PlyFormat::kAscii);
  if (!text) return 0;
  double largest = 0;
  for (const Eigen::Vector3d& p : samples.positions_m) largest = std::max(largest, p.cwiseAbs().maxCoeff());
  const std::string word = f == InputFormat::kStlAscii ? "vertex" : f == InputFormat::kObj ? "v" : "";
  return DecimalRounding(largest / metres_per_unit, TextSignificantDigits(data, word)) * metres_per_unit;
}

}  // namespace

LoadedSurface LoadSurface(const std::string& path, LengthUnit unit, const CadMeshOptions& cad) {
  return LoadSurface(path, ReadWholeFile(path), unit, cad);
}

LoadedSurface LoadSurface(const std::string& path, const std::string& data, LengthUnit unit,
                          const CadMeshOptions& cad) {
  LoadedSurface out;
  out.info = ValidateInput(path, data);
  const bool is_cad = IsCadFormat(out.info.format);
  const double scale = is_cad ? 1e-3 : MetresPerUnit(unit);  // OpenCASCADE gives millimetres
  if (is_cad) {
    // Tessellating takes time and memory in proportion to the points the deflection asks for, not to
    // the file's size: a minute and 4 GB more than a mesh file of its size gets.
    IsolationLimits limits;
    limits.seconds = 60 + 2.0 * data.size() / (1 << 20);
    limits.megabytes = 4096 + 64 * static_cast<long>(data.size() >> 20);
    limits.hint = cad.spacing_mm > 0 ? ": give a larger --spacing"
                                     : ": give a larger --deflection (mm; surfcap faces prints the one used)";
    CadMeshOptions child = cad;
    child.progress_fd = cad.progress ? ::dup(2) : -1;
    try {
      out.samples = ParseIsolated(
          path, data.size(), "OpenCASCADE", [&] { return LoadCadWithOcct(path, out.info, child); }, limits);
    } catch (...) {
      if (child.progress_fd >= 0) ::close(child.progress_fd);
      throw;
    }
    if (child.progress_fd >= 0) ::close(child.progress_fd);
    out.cad = cad;
    out.cad.progress = false;
    if (cad.spacing_mm <= 0) out.cad.deflection_mm = out.samples.cad_deflection_mm;
    // One vertex where faces meet smoothly (a seam, a tangent edge); creases keep one per face.
    out.dropped_faces = WeldSmoothSeams(out.samples, kCadSeamAngleDeg).dropped_faces;
  } else if (out.info.format == InputFormat::kXyz) {
    out.samples = ParseXyz(path, data, scale);
  } else if (out.info.format == InputFormat::kStlBinary) {
    WeldResult weld;
    out.samples = ReadBinaryStl(path, data, scale, &weld);  // fully validated already; welded as it is read
    out.dropped_faces = weld.dropped_faces;
  } else if (out.info.format == InputFormat::kPly && PlyReaderTakes(ParsePlyHeader(path, data))) {
    int dropped = 0;
    out.samples = ReadPly(path, data, scale, &dropped);  // bounds-checked: no isolation needed
    if (out.info.has_faces && !out.samples.IsMesh())
      throw InputError(path, "PLY with no triangles (every face has fewer than 3 corners)");
    // Exact weld, as for assimp's meshes: exports repeat a vertex where its normals or colours differ.
    out.dropped_faces = dropped + (out.samples.IsMesh() ? WeldIdenticalVertices(out.samples).dropped_faces : 0);
  } else if (out.info.has_faces) {
    out.samples = ParseIsolated(path, data.size(), "assimp",
                                [&] { return LoadMeshWithAssimp(path, data, out.info, scale); });
    // Exact weld: STL is a triangle soup, and assimp's meshes of one file share no vertices.
    out.dropped_faces = WeldIdenticalVertices(out.samples).dropped_faces;
  } else {
    out.samples =
        ParseIsolated(path, data.size(), "PCL", [&] { return LoadCloudWithPcl(path, out.info, scale); });
  }
  if (out.samples.positions_m.empty()) throw InputError(path, "no points");
  int bad = 0, first_bad = -1;
  for (size_t i = 0; i < out.samples.positions_m.size(); ++i) {
    if (!out.samples.positions_m[i].allFinite()) {
      if (bad++ == 0) first_bad = static_cast<int>(i);
    }
  }
  if (bad > 0) {
    throw InputError(path, std::to_string(bad) + " points have NaN or infinite coordinates (first: point " +
                               std::to_string(first_bad) + ")");
  }
  CheckCoordinateRange(path, out.samples.positions_m, scale);
  out.samples.coordinate_precision_m = TextCoordinatePrecision(out.info, data, out.samples, scale);
  if (out.info.has_faces) {       // a mesh, even if the weld left none of its faces
    out.samples.normals.clear();  // mesh normals come from the faces
    if (out.samples.faces.empty()) throw InputError(path, "no usable triangles (all degenerate)");
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Eigen::Vector3d& p : out.samples.positions_m) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  for (Eigen::Vector3d& n : out.samples.normals) {
    if (n.allFinite() && n.norm() > 0) n.normalize();
  }
  const double size_m = (hi - lo).norm();
  if (size_m < 5e-3) {
    // A CAD file carries its own unit (--unit does not apply to it): only say what it declares.
    out.warnings.push_back(
        "the part is only " + std::to_string(size_m / scale) + " " + (is_cad ? "mm" : LengthUnitName(unit)) +
        " across" + (is_cad ? " in the unit its file declares" : ": is the file in metres? (--unit m)"));
  } else if (size_m > 20) {
    out.warnings.push_back("the part is " + std::to_string(size_m) + " m across" +
                           (is_cad ? "" : ": is the file in mm? (--unit mm)"));
  }
  if (out.dropped_faces > 0) {
    out.warnings.push_back(std::to_string(out.dropped_faces) +
                           " degenerate faces (repeated corners) were dropped");
  }
  return out;
}

}  // namespace surfcap
