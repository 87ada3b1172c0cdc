#include "export_judge.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <unordered_map>

#include "geometry/surface/surface_samples.h"
#include "pipeline/io/file_io.h"
#include "pipeline/io/input_validation.h"
#include "pipeline/io/ply_reader.h"
#include "pipeline/io/stl_writer.h"

namespace surfcap::test {
namespace {

double Mean(const ExactCurvature& e) { return 0.5 * (e.k1_per_m + e.k2_per_m); }

// One coordinate, mm, as the export writes it and a float32 reader reads it back.
double Written(double mm, StlExport how) {
  if (how == StlExport::kBinary) return static_cast<float>(mm);
  char text[40];
  std::snprintf(text, sizeof text, how == StlExport::kAsciiOcct ? "%e" : "%g", mm);
  return static_cast<float>(std::strtod(text, nullptr));
}

std::string AsciiStl(const SurfaceSamples& cad, StlExport how) {
  const char* vertex = how == StlExport::kAsciiOcct ? "     vertex %e %e %e\n" : "     vertex %g %g %g\n";
  std::string out = "solid export\n";
  char line[160];
  for (const auto& f : cad.faces) {
    const Eigen::Vector3d n = (cad.positions_m[f[1]] - cad.positions_m[f[0]])
                                  .cross(cad.positions_m[f[2]] - cad.positions_m[f[0]])
                                  .normalized();
    std::snprintf(line, sizeof line, " facet normal %e %e %e\n   outer loop\n", n.x(), n.y(), n.z());
    out += line;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d mm = 1e3 * cad.positions_m[f[k]];
      std::snprintf(line, sizeof line, vertex, mm.x(), mm.y(), mm.z());
      out += line;
    }
    out += "   endloop\n endfacet\n";
  }
  return out + "endsolid export\n";
}

// For each query point, the index of the nearest target within `cell_m`, or -1 (a hash grid of such
// cells over the targets).
std::vector<int> NearestWithin(const std::vector<Eigen::Vector3d>& targets,
                               const std::vector<Eigen::Vector3d>& queries, double cell_m) {
  auto key = [](long long x, long long y, long long z) {
    return (x * 73856093LL) ^ (y * 19349663LL) ^ (z * 83492791LL);
  };
  std::unordered_multimap<long long, int> grid;
  for (size_t v = 0; v < targets.size(); ++v) {
    const Eigen::Vector3d& p = targets[v];
    grid.emplace(key(std::floor(p.x() / cell_m), std::floor(p.y() / cell_m), std::floor(p.z() / cell_m)),
                 int(v));
  }
  std::vector<int> nearest(queries.size(), -1);
  for (size_t n = 0; n < queries.size(); ++n) {
    const Eigen::Vector3d& p = queries[n];
    const long long cx = std::floor(p.x() / cell_m), cy = std::floor(p.y() / cell_m),
                    cz = std::floor(p.z() / cell_m);
    double best = cell_m;
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy)
        for (long long dz = -1; dz <= 1; ++dz) {
          auto range = grid.equal_range(key(cx + dx, cy + dy, cz + dz));
          for (auto it = range.first; it != range.second; ++it) {
            const double d = (targets[it->second] - p).norm();
            if (d < best) best = d, nearest[n] = it->second;
          }
        }
  }
  return nearest;
}

// The loaded vertex nearest to each CAD node's written position (within 20 um).
std::vector<int> MapNodes(const SurfaceSamples& cad, StlExport how, const SurfaceSamples& loaded) {
  std::vector<Eigen::Vector3d> written;
  written.reserve(cad.positions_m.size());
  for (const Eigen::Vector3d& p : cad.positions_m) {
    const Eigen::Vector3d mm = 1e3 * p;
    written.push_back(1e-3 * Eigen::Vector3d(Written(mm.x(), how), Written(mm.y(), how), Written(mm.z(), how)));
  }
  return NearestWithin(loaded.positions_m, written, 2e-5);
}

// Right: the normal within 5 deg of an adjacent face's, H within the range of the faces whose normal
// agrees (a smooth junction lies between its faces' values), widened by the tolerance.
bool IsRight(const SurfacePoint& p, const std::vector<ExactCurvature>& truth) {
  const double cos_5 = std::cos(5 * M_PI / 180);
  double lo = 1e300, hi = -1e300, scale = 0;
  for (const ExactCurvature& e : truth) {
    if (e.normal.dot(p.frame.normal) < cos_5) continue;
    lo = std::min(lo, Mean(e));
    hi = std::max(hi, Mean(e));
    scale = std::max({scale, std::abs(e.k1_per_m), std::abs(e.k2_per_m)});
  }
  if (lo > hi) return false;
  const double h = p.frame.mean_curvature_per_m, tolerance = 0.05 * scale + 0.5;
  return h >= lo - tolerance && h <= hi + tolerance;
}

// Within 2 % of max|k| of one adjacent face's H, with its normal (the strip target).
bool IsWithin2Percent(const SurfacePoint& p, const std::vector<ExactCurvature>& truth) {
  for (const ExactCurvature& e : truth) {
    if (e.normal.dot(p.frame.normal) < std::cos(5 * M_PI / 180)) continue;
    const double scale = std::max(std::abs(e.k1_per_m), std::abs(e.k2_per_m));
    if (std::abs(p.frame.mean_curvature_per_m - Mean(e)) <= 0.02 * scale) return true;
  }
  return false;
}

bool IsCrease(const std::vector<ExactCurvature>& truth) {
  for (const ExactCurvature& a : truth) {
    for (const ExactCurvature& b : truth) {
      if (a.normal.dot(b.normal) < std::cos(30 * M_PI / 180)) return true;
    }
  }
  return false;
}

// On a smooth junction: on faces of different curvature whose normals agree (a fillet's tangent line).
bool IsSmoothJunction(const std::vector<ExactCurvature>& truth) {
  if (IsCrease(truth)) return false;
  for (const ExactCurvature& a : truth) {
    if (std::abs(Mean(a) - Mean(truth.front())) > 1e-6 * (1 + std::abs(Mean(a)))) return true;
  }
  return false;
}

const char* SurfaceTypeName(int type) {
  switch (static_cast<CadSurfaceType>(type)) {
    case CadSurfaceType::kPlane:
      return "plane";
    case CadSurfaceType::kCylinder:
      return "cylinder";
    case CadSurfaceType::kCone:
      return "cone";
    case CadSurfaceType::kSphere:
      return "sphere";
    case CadSurfaceType::kTorus:
      return "torus";
    case CadSurfaceType::kBSpline:
      return "b-spline";
    default:
      return "other surface";
  }
}

std::string KindOf(const ExportedMesh& exported, size_t v) {
  const std::vector<ExactCurvature>& truth = exported.truth[v];
  if (IsCrease(truth)) return "crease";
  if (IsSmoothJunction(truth)) return "smooth junction";
  if (exported.cad_faces[v].size() > 1) return "seam";
  return std::string("interior ") + SurfaceTypeName(exported.cad_face_types[exported.cad_faces[v][0]]);
}

// One line on a wrong-but-ok vertex (with SURFCAP_PRINT_WRONG set: where the judge's figures come
// from): position in mm, the fit's H and normal, every adjacent CAD face's exact values.
void PrintWrong(const ExportedMesh& exported, const SurfacePoint& p, size_t v) {
  const Eigen::Vector3d mm = 1e3 * exported.loaded.samples.positions_m[v];
  std::printf(
      "  wrong v%zu at (%.3f %.3f %.3f) mm: H %.3f 1/m, n (%.3f %.3f %.3f), %d points, degree %d, "
      "patch %.3f mm, primitive %d; faces:",
      v, mm.x(), mm.y(), mm.z(), p.frame.mean_curvature_per_m, p.frame.normal.x(), p.frame.normal.y(),
      p.frame.normal.z(), p.neighbour_count, p.fit_degree, 1e3 * p.patch_radius_m, p.on_primitive);
  for (const ExactCurvature& e : exported.truth[v]) {
    std::printf(" [H %.3f, k %.2f %.2f, n (%.3f %.3f %.3f)]", Mean(e), e.k1_per_m, e.k2_per_m, e.normal.x(),
                e.normal.y(), e.normal.z());
  }
  std::printf("\n");
}

}  // namespace

const char* StlExportName(StlExport how) {
  switch (how) {
    case StlExport::kBinary:
      return "binary";
    case StlExport::kAsciiOcct:
      return "ascii %e";
    case StlExport::kAscii6Digits:
      return "ascii %g";
  }
  return "?";
}

ExportedMesh ExportAsStl(const SurfaceSamples& cad, StlExport how, const std::string& stl_path) {
  {
    std::ofstream out(stl_path, std::ios::binary);
    out << (how == StlExport::kBinary ? EncodeBinaryStl(cad, 1e-3, "surfcap cad export judge")
                                      : AsciiStl(cad, how));
  }
  ExportedMesh out;
  out.loaded = LoadSurface(stl_path, LengthUnit::kMillimetre);
  const std::vector<int> to_loaded = MapNodes(cad, how, out.loaded.samples);
  const size_t n = out.loaded.samples.positions_m.size();
  out.truth.resize(n);
  out.cad_faces.resize(n);
  out.cad_face_types = cad.cad_face_types;
  for (size_t v = 0; v < cad.positions_m.size(); ++v) {
    const int w = to_loaded[v];
    if (w < 0) continue;
    if (cad.exact[v].defined) out.truth[w].push_back(cad.exact[v]);
    std::vector<int>& faces = out.cad_faces[w];
    if (std::find(faces.begin(), faces.end(), cad.cad_face[v]) == faces.end())
      faces.push_back(cad.cad_face[v]);
  }
  // A sphere's pole has no exact values (OpenCASCADE's), but the sphere's curvature is the same
  // everywhere: where the pole is a junction, the sphere joins the other faces' truth with their normal.
  std::vector<const ExactCurvature*> sphere_curvature(cad.cad_face_types.size(), nullptr);
  for (size_t v = 0; v < cad.positions_m.size(); ++v) {
    const int f = cad.cad_face[v];
    if (cad.exact[v].defined && cad.cad_face_types[f] == static_cast<int>(CadSurfaceType::kSphere))
      sphere_curvature[f] = &cad.exact[v];
  }
  for (size_t v = 0; v < cad.positions_m.size(); ++v) {
    if (to_loaded[v] < 0) continue;
    std::vector<ExactCurvature>& truth = out.truth[to_loaded[v]];
    const ExactCurvature* sphere = sphere_curvature[cad.cad_face[v]];
    if (cad.exact[v].defined || !sphere || truth.empty()) continue;
    ExactCurvature pole = *sphere;
    pole.normal = truth.front().normal;
    truth.push_back(pole);
  }
  return out;
}

double Judgement::MedianHError() const {
  if (h_errors_per_m.empty()) return 0;
  std::vector<double> e = h_errors_per_m;
  std::nth_element(e.begin(), e.begin() + e.size() / 2, e.end());
  return e[e.size() / 2];
}

Judgement Judge(const ExportedMesh& exported, const SurfaceAnalysis& analysis) {
  Judgement j;
  const size_t face_count = exported.cad_face_types.size();
  std::vector<int> interior(face_count, 0), interior_right(face_count, 0);
  for (size_t v = 0; v < exported.truth.size(); ++v) {
    if (exported.cad_faces[v].size() != 1 || exported.truth[v].empty()) continue;
    const int f = exported.cad_faces[v][0];
    ++interior[f];
    const SurfacePoint& p = analysis.points[v];
    interior_right[f] += p.status == SurfaceStatus::kOk && IsRight(p, exported.truth[v]);
  }
  for (size_t f = 0; f < face_count; ++f) {
    if (interior[f] < 10) continue;
    ++j.judged_faces;
    j.worst_face_interior_right =
        std::min(j.worst_face_interior_right, double(interior_right[f]) / interior[f]);
  }
  for (size_t v = 0; v < exported.truth.size(); ++v) {
    const std::vector<ExactCurvature>& truth = exported.truth[v];
    if (truth.empty()) continue;  // a pole, or a vertex of no CAD node: no exact value to judge by
    const SurfacePoint& p = analysis.points[v];
    ++j.vertices;
    KindCount& kind = j.kinds[KindOf(exported, v)];
    ++kind.vertices;
    const bool crease = IsCrease(truth), junction = IsSmoothJunction(truth);
    j.creases += crease;
    j.junctions += junction;
    if (p.status != SurfaceStatus::kOk) {
      ++j.flagged;
      j.creases_flagged_otherwise += crease && p.status != SurfaceStatus::kCrease;
      continue;
    }
    ++j.ok;
    ++kind.ok;
    j.within_2_percent += IsWithin2Percent(p, truth);
    if (truth.size() == 1) {
      j.h_errors_per_m.push_back(std::abs(p.frame.mean_curvature_per_m - Mean(truth[0])));
      j.h_error_vertices.push_back(static_cast<int>(v));
    }
    if (!IsRight(p, truth)) {
      if (std::getenv("SURFCAP_PRINT_WRONG")) PrintWrong(exported, p, v);
      ++j.wrong_ok;
      ++kind.wrong_ok;
      j.wrong_creases += crease;
    } else {
      j.right_junctions += junction;
    }
    bool flat = true;
    for (const ExactCurvature& e : truth) flat &= e.k1_per_m == 0 && e.k2_per_m == 0;
    if (flat) {
      ++j.flat_ok;
      j.flat_max_h = std::max(j.flat_max_h, std::abs(p.frame.mean_curvature_per_m));
    }
  }
  return j;
}

bool HaveMeshLab() {
  return std::system("command -v meshlabserver > /dev/null && command -v xvfb-run > /dev/null") == 0;
}

void MeasureMeshLab(const ExportedMesh& exported, const std::string& stl_path, const std::string& dir,
                    Judgement& j) {
  const std::string script = dir + "/mean_curvature.mlx", out = dir + "/meshlab.ply";
  std::ofstream(script) << "<!DOCTYPE FilterScript>\n<FilterScript>\n <filter name=\"Discrete Curvatures\">\n"
                           "  <Param type=\"RichEnum\" value=\"0\" name=\"CurvatureType\"/>\n </filter>\n"
                           "</FilterScript>\n";
  const std::string command = "xvfb-run -a -s '-screen 0 640x480x24' meshlabserver -i '" + stl_path +
                              "' -o '" + out + "' -m vq -s '" + script + "' > '" + dir + "/meshlab.log' 2>&1";
  if (std::system(command.c_str()) != 0) return;
  const std::string data = ReadWholeFile(out);
  int dropped = 0;
  const SurfaceSamples mesh = ReadPly(out, data, 1e-3, &dropped);
  const std::vector<double> quality = ReadPlyVertexProperty(out, data, "quality");  // H, 1/mm, inward
  // MeshLab's vertex at each of surfcap's (both read the same digits): the nearest within 20 um.
  std::vector<Eigen::Vector3d> judged;
  for (int v : j.h_error_vertices) judged.push_back(exported.loaded.samples.positions_m[v]);
  const std::vector<int> at = NearestWithin(mesh.positions_m, judged, 2e-5);
  std::vector<double> errors;
  for (size_t k = 0; k < at.size(); ++k) {
    if (at[k] >= 0)
      errors.push_back(std::abs(-1e3 * quality[at[k]] - Mean(exported.truth[j.h_error_vertices[k]][0])));
  }
  if (errors.empty() || errors.size() < j.h_error_vertices.size() / 2) {  // matched too few to compare
    std::printf("  MeshLab: %zu of %zu vertices matched\n", errors.size(), j.h_error_vertices.size());
    return;
  }
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  j.meshlab_median_h_error = errors[errors.size() / 2];
}

Judgement Measure(const std::string& path, const std::string& name, const std::string& dir,
                  double deflection_mm, double angular_deg, StlExport how, bool meshlab) {
  CadMeshOptions cad;
  cad.deflection_mm = deflection_mm;
  cad.angular_deflection_deg = angular_deg;
  // Every face's own nodes, read in-process (LoadSurface would weld them where faces meet smoothly
  // and keep the first face's values); the STL reader welds them by position: a vertex on a junction
  // knows every face it lies on.
  InputInfo info = ValidateInput(path, ReadWholeFile(path));
  const ExportedMesh exported = ExportAsStl(LoadCadWithOcct(path, info, cad), how, dir + "/export.stl");
  SurfaceAnalysisOptions options;
  options.selection = Selection::kAll;
  const SurfaceAnalysis analysis = AnalyzeSurface(exported.loaded.samples, options);
  Judgement j = Judge(exported, analysis);
  if (meshlab) MeasureMeshLab(exported, dir + "/export.stl", dir, j);
  std::string statuses;
  for (int k = 0; k < kSurfaceStatusCount; ++k) {
    if (analysis.status_counts[k] && k != static_cast<int>(SurfaceStatus::kOk))
      statuses += std::string(" ") + SurfaceStatusName(static_cast<SurfaceStatus>(k)) + " " +
                  std::to_string(analysis.status_counts[k]);
  }
  std::printf(
      "%-28s %-8s vertices %5d  ok %5d  wrong-but-ok %4d (%.1f %%; creases %d of %d)  flagged %4d (%s)  "
      "smooth "
      "junctions right %d of %d  interiors right >= %.1f %% (%d faces)  flat max |H| %.3g  median |H err| "
      "%.3g 1/m%s\n",
      name.c_str(), StlExportName(how), j.vertices, j.ok, j.wrong_ok, 100.0 * j.WrongShare(), j.wrong_creases,
      j.creases, j.flagged, statuses.c_str(), j.right_junctions, j.junctions,
      100 * j.worst_face_interior_right, j.judged_faces, j.flat_max_h, j.MedianHError(),
      std::isnan(j.meshlab_median_h_error)
          ? ""
          : (" (MeshLab's on the same vertices " + std::to_string(j.meshlab_median_h_error) + ")").c_str());
  return j;
}

void PrintKinds(const Judgement& j) {
  for (const auto& [kind, c] : j.kinds) {
    std::printf("    %-22s %6d vertices  right %5.1f %%  flagged %5.1f %%  wrong-but-ok %5.2f %%\n",
                kind.c_str(), c.vertices, 100.0 * (c.ok - c.wrong_ok) / c.vertices,
                100.0 * c.Flagged() / c.vertices, 100.0 * c.wrong_ok / c.vertices);
  }
}

}  // namespace surfcap::test
