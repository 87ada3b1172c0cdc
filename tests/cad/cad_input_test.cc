// CAD input end to end through the reader module: OpenCASCADE primitives written as STEP and BREP,
// read, tessellated and evaluated on their exact surfaces, against closed-form curvature.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "../pipeline/test_files.h"
#include "geometry/analysis/surface_analysis.h"
#include "geometry/surface/workpiece.h"
#include "pipeline/io/cad_writer.h"
#include "pipeline/io/errors.h"
#include "pipeline/io/load_surface.h"
#include "pipeline/job/analysis_job.h"
#include "pipeline/job/config.h"
#include "test_shapes.h"

namespace surfcap {
namespace {

using test::Primitive;

struct Truth {
  Eigen::Vector3d normal;
  double k1, k2;  // 1/m, k1 >= k2
};

// The outward normal and principal curvatures of the primitive's curved face at p (m), from the
// closed forms.
Truth CurvedFaceTruth(Primitive primitive, const Eigen::Vector3d& p) {
  const double rho = std::hypot(p.x(), p.y());
  const Eigen::Vector3d radial = Eigen::Vector3d(p.x(), p.y(), 0) / rho;
  switch (primitive) {
    case Primitive::kCylinder:
      return Truth{radial, 0, -1 / 0.020};
    case Primitive::kSphere:
      return Truth{p.normalized(), -1 / 0.040, -1 / 0.040};
    case Primitive::kCone: {
      // Radius 30 mm at z = 0 to 10 mm at z = 50: half-angle alpha with tan alpha = 20 / 50.
      const double alpha = std::atan2(0.020, 0.050);
      const Eigen::Vector3d n = std::cos(alpha) * radial + std::sin(alpha) * Eigen::Vector3d::UnitZ();
      return Truth{n, 0, -std::cos(alpha) / rho};
    }
    case Primitive::kTorus: {
      const Eigen::Vector3d centre = 0.050 * radial, n = (p - centre).normalized();
      const double cos_v = n.dot(radial), around = -cos_v / rho, tube = -1 / 0.015;
      return Truth{n, std::max(around, tube), std::min(around, tube)};
    }
    case Primitive::kHalfCylinder:
    case Primitive::kFilletedBox:
      break;  // judged face by face (cad_export_test.cc)
  }
  return {};
}

// The CAD faces whose nodes all lie in one plane z = const: the caps.
std::vector<bool> FlatFaces(const SurfaceSamples& s) {
  const int faces = 1 + *std::max_element(s.cad_face.begin(), s.cad_face.end());
  std::vector<double> lo(faces, 1e300), hi(faces, -1e300);
  for (int v = 0; v < s.VertexCount(); ++v) {
    lo[s.cad_face[v]] = std::min(lo[s.cad_face[v]], s.positions_m[v].z());
    hi[s.cad_face[v]] = std::max(hi[s.cad_face[v]], s.positions_m[v].z());
  }
  std::vector<bool> flat(faces);
  for (int f = 0; f < faces; ++f) flat[f] = hi[f] - lo[f] < 1e-12;
  return flat;
}

// Every node of every primitive, through STEP, BREP and IGES, tessellated or sampled on a (u, v)
// grid: exact values defined, the normal
// outward and the curvatures the closed form's to 1e-9 relative (of max |k|), the normal to 1e-9.
// The caps are flat (k = 0) with outward normals along -z and +z.
TEST(CadInput, ExactCurvatureOfPrimitivesMatchesClosedForm) {
  for (const std::string sampling : {".step", ".brep", ".igs", ".step with --spacing 2"}) {
    for (Primitive primitive :
         {Primitive::kCylinder, Primitive::kSphere, Primitive::kCone, Primitive::kTorus}) {
      test::TempDir dir;
      const std::string path = dir.File("part" + sampling.substr(0, sampling.find(' ')));
      ASSERT_TRUE(test::WritePrimitive(primitive, path));
      CadMeshOptions cad;
      if (sampling.find(' ') != std::string::npos) cad.spacing_mm = 2;
      const LoadedSurface loaded = LoadSurface(path, LengthUnit::kMillimetre, cad);
      const std::string extension = sampling;
      const SurfaceSamples& s = loaded.samples;
      EXPECT_TRUE(IsCadFormat(loaded.info.format));
      ASSERT_EQ(s.exact.size(), s.positions_m.size());
      ASSERT_EQ(s.cad_face.size(), s.positions_m.size());
      ASSERT_GT(s.VertexCount(), 50);
      const std::vector<bool> flat = FlatFaces(s);
      int curved = 0, undefined = 0;
      for (int v = 0; v < s.VertexCount(); ++v) {
        const ExactCurvature& e = s.exact[v];
        if (!e.defined) {
          ++undefined;  // the sphere's poles
          continue;
        }
        EXPECT_NEAR(e.d1.dot(e.normal), 0, 1e-12);
        EXPECT_NEAR(e.d1.cross(e.d2).dot(e.normal), 1, 1e-12);
        if (flat[s.cad_face[v]]) {
          EXPECT_NEAR(e.normal.z(), s.positions_m[v].z() > 1e-6 ? 1 : -1, 1e-12) << "outward, vertex " << v;
          EXPECT_NEAR(e.k1_per_m, 0, 1e-9);
          EXPECT_NEAR(e.k2_per_m, 0, 1e-9);
          continue;
        }
        ++curved;
        const Truth truth = CurvedFaceTruth(primitive, s.positions_m[v]);
        const double scale = std::max(std::abs(truth.k1), std::abs(truth.k2));
        EXPECT_LT((e.normal - truth.normal).norm(), 1e-9) << extension << " vertex " << v;
        EXPECT_NEAR(e.k1_per_m, truth.k1, 1e-9 * scale) << extension << " vertex " << v;
        EXPECT_NEAR(e.k2_per_m, truth.k2, 1e-9 * scale) << extension << " vertex " << v;
      }
      EXPECT_GT(curved, 20);
      EXPECT_LT(undefined, 1 + s.VertexCount() / 20);
    }
  }
}

// Where faces meet smoothly the tessellation is one mesh: no two vertices share a position unless
// their normals are a crease apart. A cylinder's seam is welded; its rims stay two vertices each
// (lateral face and cap, 90 deg apart).
TEST(CadInput, SmoothSeamsAreOneVertexCreasesTwo) {
  test::TempDir dir;
  ASSERT_TRUE(test::WritePrimitive(Primitive::kCylinder, dir.File("c.step")));
  const SurfaceSamples s = LoadSurface(dir.File("c.step"), LengthUnit::kMillimetre).samples;
  int rim_pairs = 0;
  for (int a = 0; a < s.VertexCount(); ++a) {
    for (int b = a + 1; b < s.VertexCount(); ++b) {
      if (s.positions_m[a] != s.positions_m[b]) continue;
      EXPECT_LT(s.exact[a].normal.dot(s.exact[b].normal), 0.5) << a << " " << b;
      ++rim_pairs;
    }
  }
  int on_rims = 0;
  for (int v = 0; v < s.VertexCount(); ++v)
    on_rims += s.cad_face[v] == 0 && (s.positions_m[v].z() < 1e-9 || s.positions_m[v].z() > 0.06 - 1e-9);
  EXPECT_EQ(rim_pairs, on_rims);  // every lateral rim vertex has its cap twin, and nothing else pairs
  EXPECT_GT(rim_pairs, 20);
}

// `surfcap workpiece wp1|wp2 -o part.step`: the reference workpieces as STEP solids (a bicubic B-spline
// top through the 2 mm grid's heights, 12 nodes beyond the part on every side, walls, a flat bottom).
// Read back, the top's exact curvature is the closed form's to the interpolation's error (measured:
// median |H - H_exact| / max|H| 3e-5 and 1.1e-4, worst 1.6e-4 and 1.6e-3, normals 2e-5 and 2e-3 deg),
// and the default deflection gives WP1 and WP2 about as many points as meshes/wp1.stl (16,377) has,
// in geometric mean.
TEST(CadInput, WorkpiecesAsStepMatchTheirClosedForm) {
  double log_counts = 0;
  for (const Workpiece w : {Workpiece::kWp1, Workpiece::kWp2}) {
    test::TempDir dir;
    const WorkpieceHeightGrid grid = MakeWorkpieceHeightGrid(w, 0.002, kWorkpieceStepMarginNodes);
    HeightFieldSolid field;
    field.grid_half_width_m = grid.half_width_m;
    field.nodes_per_side = grid.nodes_per_side;
    field.heights_m = grid.heights_m;
    const std::string path = dir.File("wp.step");
    WriteHeightFieldStep(field, path);
    const SurfaceSamples s = LoadSurface(path, LengthUnit::kMillimetre).samples;
    std::vector<double> errors;
    double worst_normal = 0, max_h = 0;
    int top = 0;
    for (int v = 0; v < s.VertexCount(); ++v) {
      if (s.cad_face_types[s.cad_face[v]] != static_cast<int>(CadSurfaceType::kBSpline)) continue;
      ++top;
      const SurfaceFrame truth = WorkpieceSurfaceFrame(w, s.positions_m[v].x(), s.positions_m[v].y());
      max_h = std::max(max_h, std::abs(truth.mean_curvature_per_m));
      errors.push_back(
          std::abs(0.5 * (s.exact[v].k1_per_m + s.exact[v].k2_per_m) - truth.mean_curvature_per_m));
      worst_normal = std::max(worst_normal, std::acos(std::min(1.0, s.exact[v].normal.dot(truth.normal))));
    }
    ASSERT_GT(top, 1000);
    std::sort(errors.begin(), errors.end());
    std::printf(
        "%s as STEP: %d points (%d on the top), H error median %.2e, max %.2e of max|H|, normal %.2e deg\n",
        WorkpieceName(w).c_str(), s.VertexCount(), top, errors[errors.size() / 2] / max_h,
        errors.back() / max_h, worst_normal * 180 / M_PI);
    EXPECT_LT(errors[errors.size() / 2], 2e-4 * max_h);
    EXPECT_LT(errors.back(), 3e-3 * max_h);
    EXPECT_LT(worst_normal * 180 / M_PI, 0.01);
    log_counts += std::log(s.VertexCount()) / 2;
  }
  EXPECT_NEAR(std::exp(log_counts), 16377, 16377 * 0.3);
}

// The (u, v) grid is even on the surface: a cylinder's lateral face (2 pi 20 x 60 mm) at 2 mm spacing
// has about (126 / 2 + 1) x (60 / 2 + 1) nodes.
TEST(CadInput, SpacingSetsAnEvenGrid) {
  test::TempDir dir;
  ASSERT_TRUE(test::WritePrimitive(Primitive::kCylinder, dir.File("c.step")));
  CadMeshOptions cad;
  cad.spacing_mm = 2;
  const SurfaceSamples s = LoadSurface(dir.File("c.step"), LengthUnit::kMillimetre, cad).samples;
  int lateral = 0;
  for (int v = 0; v < s.VertexCount(); ++v)
    lateral += std::abs(std::hypot(s.positions_m[v].x(), s.positions_m[v].y()) - 0.02) < 1e-9 &&
               std::abs(s.exact[v].normal.z()) < 1e-9;
  EXPECT_NEAR(lateral, (std::ceil(2 * M_PI * 20 / 2) + 1) * 31, 64);
}

// A finer deflection gives more points on the same exact surface.
TEST(CadInput, DeflectionSetsTheSampling) {
  test::TempDir dir;
  ASSERT_TRUE(test::WritePrimitive(Primitive::kSphere, dir.File("s.step")));
  CadMeshOptions coarse, fine;
  coarse.deflection_mm = 0.5;
  fine.deflection_mm = 0.02;
  const int n_coarse = LoadSurface(dir.File("s.step"), LengthUnit::kMillimetre, coarse).samples.VertexCount();
  const int n_fine = LoadSurface(dir.File("s.step"), LengthUnit::kMillimetre, fine).samples.VertexCount();
  EXPECT_GT(n_fine, 4 * n_coarse) << n_coarse << " vs " << n_fine;
}

// The default deflection follows the part's size (load_surface.h, DefaultDeflectionMm): 0.015 mm for
// a part of the reference workpieces' size, 4e-5 of the bounding-box diagonal for larger ones, so that
// a tube ten times larger is sampled by about as many points (not 10x more, as a fixed deflection
// would: a tube's point count goes as its size / sqrt(radius x deflection)). The value used comes back
// with the samples. The diagonal is OpenCASCADE's box of the geometry, a little larger than the
// shape's (its tolerances): hence 1 %.
TEST(CadInput, DefaultDeflectionFollowsThePartsSize) {
  test::TempDir dir;
  ASSERT_TRUE(test::WritePrimitive(Primitive::kCylinder, dir.File("small.step")));
  EXPECT_EQ(LoadSurface(dir.File("small.step"), LengthUnit::kMillimetre).cad.deflection_mm, 0.015);
  std::vector<int> points;
  for (double scale : {1.0, 10.0}) {
    const std::string path = dir.File("tube" + std::to_string(points.size()) + ".step");
    ASSERT_TRUE(test::WriteOpenTube(2000 * scale, 2000 * scale, 6000 * scale, path));
    const LoadedSurface loaded = LoadSurface(path, LengthUnit::kMillimetre);
    const double diagonal_mm = scale * std::sqrt(4000.0 * 4000 + 4000.0 * 4000 + 6000.0 * 6000);
    EXPECT_NEAR(loaded.cad.deflection_mm / (4e-5 * diagonal_mm), 1, 0.01) << scale;
    EXPECT_DOUBLE_EQ(loaded.cad.deflection_mm, loaded.samples.cad_deflection_mm);
    points.push_back(loaded.samples.VertexCount());
  }
  EXPECT_NEAR(points[1], points[0], 0.2 * points[0]) << points[0] << " vs " << points[1];
  CadMeshOptions fixed;
  fixed.deflection_mm = 0.5;
  EXPECT_EQ(LoadSurface(dir.File("tube1.step"), LengthUnit::kMillimetre, fixed).cad.deflection_mm, 0.5);
  CadMeshOptions grid;
  grid.spacing_mm = 5;
  EXPECT_EQ(LoadSurface(dir.File("small.step"), LengthUnit::kMillimetre, grid).cad.deflection_mm, 0);
}

// --faces analyses only the faces named; the others are not selected.
TEST(CadInput, FacesSelectWhatIsAnalysed) {
  test::TempDir dir;
  ASSERT_TRUE(test::WritePrimitive(Primitive::kCylinder, dir.File("c.step")));
  JobOptions job;
  job.input = dir.File("c.step");
  job.output_dir = dir.File("out");
  job.quiet = true;
  job.write_png = false;
  job.surface.selection = Selection::kAll;
  const int all = RunJob(job).surface_counts[static_cast<int>(SurfaceStatus::kOk)];
  job.surface.cad_faces = {0};  // the lateral face
  const JobResult lateral = RunJob(job);
  const LoadedSurface loaded = LoadSurface(job.input, LengthUnit::kMillimetre);
  int on_face_0 = 0;
  for (int face : loaded.samples.cad_face) on_face_0 += face == 0;
  EXPECT_EQ(lateral.surface_counts[static_cast<int>(SurfaceStatus::kOk)], on_face_0);
  EXPECT_LT(on_face_0, all);
  job.surface.cad_faces = {3};
  EXPECT_THROW(RunJob(job), SurfcapError);
}

std::string ErrorOf(const std::string& path) {
  try {
    LoadSurface(path, LengthUnit::kMillimetre);
  } catch (const SurfcapError& e) {
    EXPECT_EQ(e.code(), kExitBadInput) << e.what();
    return e.what();
  }
  return "";
}

// Bad CAD files: one clear refusal naming the file, never a crash.
TEST(CadInput, BadFilesAreRefused) {
  test::TempDir dir;
  test::WriteFile(dir.File("empty.step"), "");
  EXPECT_NE(ErrorOf(dir.File("empty.step")).find("empty.step: file is empty"), std::string::npos);
  test::WriteFile(dir.File("text.step"), "solid nothing\nendsolid\n");
  EXPECT_NE(ErrorOf(dir.File("text.step")).find("not a STEP file"), std::string::npos);
  ASSERT_TRUE(test::WritePrimitive(Primitive::kCylinder, dir.File("full.step")));
  const std::string full = test::ReadFile(dir.File("full.step"));
  test::WriteFile(dir.File("cut.step"), full.substr(0, full.size() / 2));
  EXPECT_NE(ErrorOf(dir.File("cut.step")).find("truncated STEP file"), std::string::npos);
  test::WriteFile(
      dir.File("nofaces.step"),
      "ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION((''),'2;1');\nFILE_NAME('','',(''),(''),'','','');\n"
      "FILE_SCHEMA(('AUTOMOTIVE_DESIGN'));\nENDSEC;\nDATA;\n#1=CARTESIAN_POINT('',(0.,0.,0.));\nENDSEC;\n"
      "END-ISO-10303-21;\n");
  const std::string no_faces = ErrorOf(dir.File("nofaces.step"));
  EXPECT_NE(no_faces.find("nofaces.step: "), std::string::npos) << no_faces;
  // A BREP whose first line is empty (as some writers make it) is what OpenCASCADE reads: accepted.
  ASSERT_TRUE(test::WritePrimitive(Primitive::kCylinder, dir.File("good.brep")));
  test::WriteFile(dir.File("blank_first_line.brep"), "\n" + test::ReadFile(dir.File("good.brep")));
  EXPECT_GT(LoadSurface(dir.File("blank_first_line.brep"), LengthUnit::kMillimetre).samples.VertexCount(),
            100);
  test::WriteFile(dir.File("junk.brep"),
                  "CASCADE Topology V1, (c) Matra-Datavision\nLocations 3\n1 2 3 garbage");
  EXPECT_NE(ErrorOf(dir.File("junk.brep")).find("junk.brep: "), std::string::npos);
}

// Damaged CAD files, as a fuzzer would make them from a good one (cut anywhere, bytes overwritten,
// lines dropped or repeated), through STEP, IGES and BREP: each is read (OpenCASCADE repairs a lot)
// or refused with one line naming the file and exit code 3; never a crash, a hang or garbage (every
// point read is finite, every exact normal a unit vector).
TEST(CadInput, DamagedFilesAreReadOrRefusedCleanly) {
  std::mt19937 rng(5);
  int read = 0, refused = 0;
  for (const char* extension : {".step", ".igs", ".brep"}) {
    test::TempDir dir;
    ASSERT_TRUE(test::WritePrimitive(Primitive::kCone, dir.File(std::string("good") + extension)));
    const std::string good = test::ReadFile(dir.File(std::string("good") + extension));
    for (int trial = 0; trial < 16; ++trial) {
      std::string bad = good;
      std::uniform_int_distribution<size_t> at(0, good.size() - 1);
      switch (trial % 4) {
        case 0:
          bad.resize(at(rng));
          break;
        case 1:
          for (int k = 0; k < 8; ++k) bad[at(rng)] = static_cast<char>(rng() % 256);
          break;
        case 2: {
          const size_t from = bad.find('\n', at(rng)), to = bad.find('\n', from + 1);
          if (from != std::string::npos && to != std::string::npos) bad.erase(from, to - from);
          break;
        }
        case 3: {
          const size_t from = bad.find('\n', at(rng)), to = bad.find('\n', from + 1);
          if (from != std::string::npos && to != std::string::npos)
            bad.insert(from, bad.substr(from, to - from));
          break;
        }
      }
      const std::string path = dir.File("bad" + std::to_string(trial) + extension);
      test::WriteFile(path, bad);
      try {
        const LoadedSurface loaded = LoadSurface(path, LengthUnit::kMillimetre);
        ++read;
        for (int v = 0; v < loaded.samples.VertexCount(); ++v) {
          ASSERT_TRUE(loaded.samples.positions_m[v].allFinite()) << path;
          if (loaded.samples.exact[v].defined) {
            EXPECT_NEAR(loaded.samples.exact[v].normal.norm(), 1, 1e-9) << path;
          }
        }
      } catch (const SurfcapError& e) {
        ++refused;
        const std::string what = e.what();
        EXPECT_EQ(e.code(), kExitBadInput) << what;
        EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;
        EXPECT_EQ(what.find('\n'), std::string::npos) << what;
      }
    }
  }
  std::printf("damaged CAD files: %d read, %d refused\n", read, refused);
  EXPECT_GT(refused, 0);
}

// `surfcap analyze` on a STEP cylinder: the exact surface is analysed, the summary says how far the
// jet fit is from it (the strip-tessellated cylinder is CAD export's hard case), the table has a face.
TEST(CadInput, AnalyzeJobOnAStepPart) {
  test::TempDir dir;
  ASSERT_TRUE(test::WritePrimitive(Primitive::kSphere, dir.File("ball.step")));
  JobOptions job = DefaultAnalyzeJob();
  job.input = dir.File("ball.step");
  job.output_dir = dir.File("out");
  job.quiet = true;
  job.write_png = false;
  job.robot.placement = BottomCentrePlacement{Eigen::Vector3d(0, -0.5, -0.1), Eigen::Matrix3d::Identity()};
  const JobResult r = RunJob(job);
  EXPECT_GT(r.surface_counts[static_cast<int>(SurfaceStatus::kOk)], 100);
  EXPECT_GT(r.point_counts[static_cast<int>(PointStatus::kOk)], 100);
  const std::string summary = test::ReadFile(dir.File("out/ball_summary.json"));
  EXPECT_NE(summary.find("\"jet_vs_exact\""), std::string::npos);
  EXPECT_NE(summary.find("\"format\": \"STEP\""), std::string::npos);
  const std::string table = test::ReadFile(dir.File("out/ball_points.csv"));
  EXPECT_NE(table.substr(0, table.find('\n')).find(",face"), std::string::npos);
}

}  // namespace
}  // namespace surfcap

namespace surfcap {
namespace {

// A CAD part of 1.6 mm (an open tube r 0.5 mm, 1 mm long): the size warning names the unit its file
// declares and does not send the user to --unit, which CAD files ignore. Its tessellation at the
// default 28.6 deg is coarse, but the points take the surface's exact values: no coarse-tessellation
// warning then, which the jet on the same facets does get.
TEST(CadInput, TinyCoarsePartIsWarnedOnlyOfWhatApplies) {
  test::TempDir dir;
  ASSERT_TRUE(test::WriteOpenTube(0.5, 0.5, 1, dir.File("tiny.step")));
  CadMeshOptions cad;
  cad.deflection_mm = 0.2;  // the angle sets the facets: 13 per turn, turning by 27.7 deg
  cad.angular_deflection_deg = 57;
  const LoadedSurface loaded = LoadSurface(dir.File("tiny.step"), LengthUnit::kMillimetre, cad);
  auto warned = [](const std::vector<std::string>& warnings, const std::string& text) {
    return std::any_of(warnings.begin(), warnings.end(),
                       [&](const std::string& w) { return w.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(warned(loaded.warnings, "mm across in the unit its file declares"));
  EXPECT_FALSE(warned(loaded.warnings, "--unit"));
  JobOptions options;
  options.input = dir.File("tiny.step");
  options.cad = cad;
  options.quiet = true;
  options.surface.selection = Selection::kAll;
  const SurfaceStage exact = RunSurfaceStage(loaded.samples, options);
  EXPECT_FALSE(warned(exact.warnings, "a coarse tessellation"));
  options.surface.curvature = CurvatureSource::kJet;
  const SurfaceStage jet = RunSurfaceStage(loaded.samples, options);
  EXPECT_TRUE(warned(jet.warnings, "a coarse tessellation"));
}

}  // namespace
}  // namespace surfcap
