// CAD exports: OpenCASCADE tessellations of parts built by the test, written as an STL would be
// (float32 millimetres, vertices welded by position), fitted by the jet, and every vertex judged
// against the exact curvature of the CAD faces it lies on (issue 15's measurement). A vertex is
// "wrong" when its status is ok but its normal is more than 5 deg from every adjacent face's, or its
// mean curvature is outside the adjacent faces' range (faces whose normal agrees) by more than
// 5 % of their max |k| + 0.5 1/m. SURFCAP_PRINT_WRONG=1 prints every wrong vertex.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "../pipeline/test_files.h"
#include "geometry/analysis/surface_analysis.h"
#include "geometry/mesh/weld_vertices.h"
#include "geometry/surface/workpiece.h"
#include "pipeline/io/cad_writer.h"
#include "pipeline/io/input_validation.h"
#include "pipeline/io/load_surface.h"
#include "test_shapes.h"

namespace surfcap {
namespace {

using test::Primitive;

// A tessellated CAD part as its STL export: welded float32 positions, and per vertex the exact values
// of every CAD node that became it.
struct ExportedMesh {
  SurfaceSamples mesh;
  std::vector<std::vector<ExactCurvature>> truth;
  std::vector<std::vector<int>> cad_faces;  // per vertex, the CAD faces it lies on
  int cad_face_count = 0;
};

ExportedMesh ExportAsStl(const SurfaceSamples& cad) {
  ExportedMesh out;
  VertexWelder welder(cad.positions_m.size());
  std::vector<int> to_welded(cad.positions_m.size());
  for (size_t v = 0; v < cad.positions_m.size(); ++v) {
    const Eigen::Vector3d& p = cad.positions_m[v];
    const Eigen::Vector3d mm(static_cast<float>(p.x() * 1e3), static_cast<float>(p.y() * 1e3),
                             static_cast<float>(p.z() * 1e3));
    to_welded[v] = welder.Add(mm);
  }
  out.mesh.positions_m = welder.positions();
  for (Eigen::Vector3d& p : out.mesh.positions_m) p *= 1e-3;
  for (const auto& f : cad.faces) {
    const std::array<int, 3> t{to_welded[f[0]], to_welded[f[1]], to_welded[f[2]]};
    if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2]) out.mesh.faces.push_back(t);
  }
  out.truth.resize(out.mesh.positions_m.size());
  out.cad_faces.resize(out.mesh.positions_m.size());
  out.cad_face_count = static_cast<int>(cad.cad_face_types.size());
  for (size_t v = 0; v < cad.positions_m.size(); ++v) {
    if (cad.exact[v].defined) out.truth[to_welded[v]].push_back(cad.exact[v]);
    std::vector<int>& faces = out.cad_faces[to_welded[v]];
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
    std::vector<ExactCurvature>& truth = out.truth[to_welded[v]];
    const ExactCurvature* sphere = sphere_curvature[cad.cad_face[v]];
    if (cad.exact[v].defined || !sphere || truth.empty()) continue;
    ExactCurvature pole = *sphere;
    pole.normal = truth.front().normal;
    truth.push_back(pole);
  }
  return out;
}

double Mean(const ExactCurvature& e) { return 0.5 * (e.k1_per_m + e.k2_per_m); }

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

// One line on a wrong-but-ok vertex (with SURFCAP_PRINT_WRONG set: where the judge's figures come
// from): position in mm, the fit's H and normal, every adjacent CAD face's exact values.
void PrintWrong(const ExportedMesh& exported, const SurfacePoint& p, size_t v) {
  const Eigen::Vector3d mm = 1e3 * exported.mesh.positions_m[v];
  std::printf("  wrong v%zu at (%.2f %.2f %.2f) mm: H %.3f 1/m, n (%.3f %.3f %.3f); faces:", v, mm.x(),
              mm.y(), mm.z(), p.frame.mean_curvature_per_m, p.frame.normal.x(), p.frame.normal.y(),
              p.frame.normal.z());
  for (const ExactCurvature& e : exported.truth[v]) {
    std::printf(" [H %.3f, k %.2f %.2f, n (%.3f %.3f %.3f)]", Mean(e), e.k1_per_m, e.k2_per_m, e.normal.x(),
                e.normal.y(), e.normal.z());
  }
  std::printf("\n");
}

struct Judgement {
  int vertices = 0, ok = 0, wrong_ok = 0, flagged = 0, creases = 0, wrong_creases = 0, within_2_percent = 0;
  int junctions = 0, right_junctions = 0;  // smooth junctions, and those ok and right
  int creases_flagged_otherwise = 0;       // crease vertices flagged with another status than crease
  // Over the CAD faces with at least 10 interior vertices (on no other face), how many were judged,
  // and the smallest share of their interior vertices that are ok and right.
  double worst_face_interior_right = 1;
  int judged_faces = 0;
  int flat_ok = 0;
  double flat_max_h = 0;  // |H| at ok vertices all of whose faces are flat
  double WrongShare() const { return vertices ? double(wrong_ok) / vertices : 0; }
  double RightShare() const { return vertices ? double(ok - wrong_ok) / vertices : 0; }
};

Judgement Judge(const ExportedMesh& exported, const SurfaceAnalysis& analysis) {
  Judgement j;
  std::vector<int> interior(exported.cad_face_count, 0), interior_right(exported.cad_face_count, 0);
  for (size_t v = 0; v < exported.truth.size(); ++v) {
    if (exported.cad_faces[v].size() != 1 || exported.truth[v].empty()) continue;
    const int f = exported.cad_faces[v][0];
    ++interior[f];
    const SurfacePoint& p = analysis.points[v];
    interior_right[f] += p.status == SurfaceStatus::kOk && IsRight(p, exported.truth[v]);
  }
  for (int f = 0; f < exported.cad_face_count; ++f) {
    if (interior[f] < 10) continue;
    ++j.judged_faces;
    j.worst_face_interior_right =
        std::min(j.worst_face_interior_right, double(interior_right[f]) / interior[f]);
  }
  for (size_t v = 0; v < exported.truth.size(); ++v) {
    const std::vector<ExactCurvature>& truth = exported.truth[v];
    if (truth.empty()) continue;  // a pole: no exact value to judge by
    const SurfacePoint& p = analysis.points[v];
    ++j.vertices;
    const bool crease = IsCrease(truth), junction = IsSmoothJunction(truth);
    j.creases += crease;
    j.junctions += junction;
    if (p.status != SurfaceStatus::kOk) {
      ++j.flagged;
      j.creases_flagged_otherwise += crease && p.status != SurfaceStatus::kCrease;
      continue;
    }
    ++j.ok;
    j.within_2_percent += IsWithin2Percent(p, truth);
    if (!IsRight(p, truth)) {
      if (std::getenv("SURFCAP_PRINT_WRONG")) PrintWrong(exported, p, v);
      ++j.wrong_ok;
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

// The part at `path` tessellated by OpenCASCADE, exported, fitted with the default preset on every
// vertex (--select all), judged; one line of the table printed.
Judgement Measure(const std::string& path, const std::string& name, double deflection_mm = 0.05) {
  CadMeshOptions cad;
  cad.deflection_mm = deflection_mm;
  // Every face's own nodes, read in-process (LoadSurface would weld them where faces meet smoothly
  // and keep the first face's values), welded by position here as an STL reader would: a vertex on a
  // junction knows every face it lies on. The mesh is the same as LoadSurface's, welded.
  InputInfo info;
  info.format = InputFormat::kStep;
  const ExportedMesh exported = ExportAsStl(LoadCadWithOcct(path, info, cad));
  SurfaceAnalysisOptions options;
  options.selection = Selection::kAll;
  const SurfaceAnalysis analysis = AnalyzeSurface(exported.mesh, options);
  const Judgement j = Judge(exported, analysis);
  std::string statuses;
  for (int k = 0; k < kSurfaceStatusCount; ++k) {
    if (analysis.status_counts[k] && k != static_cast<int>(SurfaceStatus::kOk))
      statuses += std::string(" ") + SurfaceStatusName(static_cast<SurfaceStatus>(k)) + " " +
                  std::to_string(analysis.status_counts[k]);
  }
  std::printf(
      "%-28s vertices %5d  ok %5d  wrong-but-ok %4d (%.1f %%; creases %d of %d)  flagged %4d (%s)  smooth "
      "junctions right %d of %d  interiors right >= %.1f %% (%d faces)  flat max |H| "
      "%.3g\n",
      name.c_str(), j.vertices, j.ok, j.wrong_ok, 100.0 * j.WrongShare(), j.wrong_creases, j.creases,
      j.flagged, statuses.c_str(), j.right_junctions, j.junctions, 100 * j.worst_face_interior_right,
      j.judged_faces, j.flat_max_h);
  return j;
}

struct Part {
  Primitive primitive;
  const char* name;
};

// Every part: at most 0.5 % of its vertices wrong but ok; flat faces flat to 0.01 1/m.
TEST(CadExport, NoPartHasWrongButOkVertices) {
  test::TempDir dir;
  for (const Part& part :
       {Part{Primitive::kCylinder, "cylinder R20 with caps"},
        Part{Primitive::kHalfCylinder, "open half cylinder R200"}, Part{Primitive::kSphere, "sphere R40"},
        Part{Primitive::kCone, "cone R30-10"}, Part{Primitive::kTorus, "torus R50 r15"},
        Part{Primitive::kFilletedBox, "filleted box with boss"}}) {
    const std::string path = dir.File(std::string(part.name).substr(0, 4) + ".step");
    ASSERT_TRUE(test::WritePrimitive(part.primitive, path)) << part.name;
    const Judgement j = Measure(path, part.name);
    EXPECT_LE(j.WrongShare(), 0.005) << part.name;
    EXPECT_LE(j.flat_max_h, 0.01) << part.name;
    EXPECT_EQ(j.creases_flagged_otherwise, 0) << part.name << ": a crease's failed fit is status crease";
    EXPECT_GE(j.worst_face_interior_right, 0.95) << part.name << ": every smooth face's interior";
    // Smooth junctions (the filleted box's fillets meeting its corner spheres and faces): the normal
    // right and H between the faces' values, not only flagged (before the refits: 0 of 288; now 263).
    if (j.junctions > 0) {
      EXPECT_GE(j.right_junctions, 0.85 * j.junctions) << part.name;
    }
  }
  // The reference workpieces as STEP solids (B-spline tops), as the "B-spline faces" row.
  for (const Workpiece w : {Workpiece::kWp1, Workpiece::kWp2}) {
    const WorkpieceHeightGrid grid = MakeWorkpieceHeightGrid(w, 0.002, kWorkpieceStepMarginNodes);
    HeightFieldSolid field;
    field.grid_half_width_m = grid.half_width_m;
    field.nodes_per_side = grid.nodes_per_side;
    field.heights_m = grid.heights_m;
    const std::string path = dir.File(WorkpieceName(w) + ".step");
    WriteHeightFieldStep(field, path);
    const Judgement j = Measure(path, WorkpieceName(w) + " STEP solid");
    EXPECT_LE(j.WrongShare(), 0.005) << WorkpieceName(w);
    EXPECT_LE(j.flat_max_h, 0.01) << WorkpieceName(w);
    EXPECT_EQ(j.creases_flagged_otherwise, 0) << WorkpieceName(w);
    EXPECT_GE(j.worst_face_interior_right, 0.95) << WorkpieceName(w);
    // The top's rim, where it meets the walls: a one-sided fit there extrapolates, and one the patch
    // does not determine is a crease (before that check: 21 of WP2's 68 crease vertices wrong, H off by
    // up to 4.7 1/m; now 1, and WP1 2 of 183, each within 0.12 1/m of the tolerance).
    EXPECT_LE(j.wrong_creases, 0.02 * j.creases) << WorkpieceName(w) << ": crease vertices wrong but ok";
  }
}

// Strip-tessellated open cylinders and cones (2 R + 10 mm long, 210 mm at most), R 5 to 500 mm, deflection
// 0.01 to 0.1 mm: at least 95 % of the vertices right, and where the strips are not coarse at least 95 % with
// H within 2 % of max|k|.
TEST(CadExport, StripTessellatedTubesAreAnalysed) {
  test::TempDir dir;
  for (double radius : {5.0, 20.0, 100.0, 500.0}) {
    for (double top : {radius, 0.6 * radius}) {
      for (double deflection : {0.01, 0.1}) {
        const std::string path = dir.File("tube.step");
        ASSERT_TRUE(test::WriteOpenTube(radius, top, std::min(2 * radius + 10, 210.0), path));
        char name[64];
        std::snprintf(name, sizeof name, "%s R%g defl %g", top == radius ? "tube" : "cone", radius,
                      deflection);
        const Judgement j = Measure(path, name, deflection);
        EXPECT_GE(j.RightShare(), 0.95) << name;
        // H within 2 % where the strips' chords span at most 0.35 rad (20 deg) at the smallest radius;
        // coarser (R 5 mm at 0.1 mm: 0.4-0.5 rad) a polynomial jet on so few nodes is 3-4 % off.
        const double chord_rad = 2 * std::acos(1 - deflection / std::min(radius, top));
        std::printf("    H within 2 %% of max|k|: %.1f %% of the vertices (chords of %.2f rad)\n",
                    100.0 * j.within_2_percent / j.vertices, chord_rad);
        if (chord_rad <= 0.35) {
          EXPECT_GE(j.within_2_percent, 0.95 * j.vertices) << name << ": H within 2 %";
        }
        EXPECT_LE(j.WrongShare(), 0.005) << name;
      }
    }
  }
}

// A short chamfer cone (R 37.5 -> 31.5 mm over 7 mm, as on a machined flange), its vertices only on its
// two rims: its rings are two arcs, whose l3/l2 (0.2 at 0.1 mm) exceeded the smooth-patch limit of 0.1
// until a height-function patch was allowed 0.25 (before: 0 of 161 right at 0.1 mm, all
// ill_conditioned).
TEST(CadExport, ShortChamferConesAreAnalysed) {
  test::TempDir dir;
  for (double deflection : {0.01, 0.05, 0.1}) {
    const std::string path = dir.File("chamfer.step");
    ASSERT_TRUE(test::WriteOpenTube(37.5, 31.5, 7, path));
    char name[64];
    std::snprintf(name, sizeof name, "chamfer R37.5-31.5 x7 defl %g", deflection);
    const Judgement j = Measure(path, name, deflection);
    EXPECT_GE(j.RightShare(), 0.95) << name;
    EXPECT_LE(j.WrongShare(), 0.005) << name;
  }
}

}  // namespace
}  // namespace surfcap
