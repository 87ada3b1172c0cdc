// CAD exports of parts built by the test: OpenCASCADE tessellations written as binary STL, read back,
// fitted by the jet and every vertex judged against the exact curvature of the CAD faces it lies on
// (export_judge.h says how).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "../pipeline/test_files.h"
#include "geometry/analysis/surface_analysis.h"
#include "geometry/surface/workpiece.h"
#include "pipeline/io/cad_writer.h"
#include "pipeline/io/load_surface.h"
#include "export_judge.h"
#include "test_shapes.h"

namespace surfcap {
namespace {

using test::Judgement;
using test::Measure;
using test::Primitive;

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
    const Judgement j = Measure(path, part.name, dir.path());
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
    const Judgement j = Measure(path, WorkpieceName(w) + " STEP solid", dir.path());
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
        const Judgement j = Measure(path, name, dir.path(), deflection);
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
    const Judgement j = Measure(path, name, dir.path(), deflection);
    EXPECT_GE(j.RightShare(), 0.95) << name;
    EXPECT_LE(j.WrongShare(), 0.005) << name;
  }
}

}  // namespace
}  // namespace surfcap
