#include "geometry/mesh/mesh_sheets.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>

#include "geometry/surface/workpiece.h"
#include "tests/geometry/test_surfaces.h"

namespace surfcap {
namespace {

// The closed block: the top, four walls and the bottom are six sheets; rim vertices are analysed
// on the top (normal within a few degrees of +z, not the 45 deg mix of top and wall).
TEST(MeshSheets, BlockHasSixSheetsAndRimBelongsToTop) {
  const SurfaceSamples m = MakeWorkpieceMesh(Workpiece::kWp1, {0.005, true});
  const MeshSheets s = ComputeMeshSheets(m, {});
  EXPECT_EQ(s.sheet_count, 6);
  EXPECT_EQ(s.non_manifold_edge_count, 0);
  const int n = WorkpieceGridSide(0.005);
  const int top_sheet = s.face_sheet[0];
  for (int i = 0; i < n; ++i) {
    for (int v : {i, i * n, i + (n - 1) * n, n - 1 + i * n}) {  // the four rim rows
      EXPECT_EQ(s.vertex_sheet[v], top_sheet);
      EXPECT_GT(s.vertex_normals[v].z(), 0.7);
    }
  }
  // Bottom centre is on the bottom sheet, facing down.
  EXPECT_LT(s.vertex_normals.back().z(), -0.999);
}

TEST(MeshSheets, RingsStayOnTheSheet) {
  const SurfaceSamples m = MakeWorkpieceMesh(Workpiece::kWp2, {0.005, true});
  const MeshSheets s = ComputeMeshSheets(m, {});
  RingScratch scratch;
  const int corner = 0;  // top corner: walls on two sides
  const std::vector<int> ring = MeshRingNeighbourhood(m, s, corner, 32, 96, -1, scratch);
  EXPECT_GE(ring.size(), 32u);
  EXPECT_EQ(ring[0], corner);
  const int n = WorkpieceGridSide(0.005);
  for (int v : ring) EXPECT_LT(v, n * n) << "a wall or bottom vertex leaked in";
  // An interior vertex of a regular grid: rings 1, 2, 3 hold 6, 12, 18 vertices.
  const int centre = n / 2 + (n / 2) * n;
  EXPECT_EQ(MeshRingNeighbourhood(m, s, centre, 7, 96, -1, scratch).size(), 7u);
  EXPECT_EQ(MeshRingNeighbourhood(m, s, centre, 8, 96, -1, scratch).size(), 19u);
  EXPECT_EQ(MeshRingNeighbourhood(m, s, centre, 32, 96, -1, scratch).size(), 37u);
  EXPECT_EQ(MeshRingNeighbourhood(m, s, centre, 32, 30, -1, scratch).size(), 30u);
}

// Two triangles folded about their shared edge by `fold_deg`.
SurfaceSamples Fold(double fold_deg) {
  SurfaceSamples m;
  const double a = fold_deg * M_PI / 180;
  m.positions_m = {{0, 0, 0}, {1, 0, 0}, {0.5, 1, 0}, {0.5, -std::cos(a), std::sin(a)}};
  m.faces = {{0, 1, 2}, {1, 0, 3}};
  return m;
}

// A smooth edge turning by more than 2/3 of the sharp-edge angle is near sharp; one beyond it is sharp.
TEST(MeshSheets, CountsNearSharpEdges) {
  for (const auto& [fold_deg, smooth, near_sharp, sharp] :
       {std::tuple{10.0, 1, 0, 0}, {19.0, 1, 0, 0}, {21.0, 1, 1, 0}, {29.0, 1, 1, 0}, {31.0, 0, 0, 1}}) {
    const MeshSheets s = ComputeMeshSheets(Fold(fold_deg), {});
    EXPECT_EQ(s.smooth_edge_count, smooth) << fold_deg;
    EXPECT_EQ(s.near_sharp_edge_count, near_sharp) << fold_deg;
    EXPECT_EQ(s.sharp_edge_count, sharp) << fold_deg;
  }
  // A fine mesh has none: WP2's top at 2 mm.
  const MeshSheets wp2 = ComputeMeshSheets(MakeWorkpieceMesh(Workpiece::kWp2, {0.002, false}), {});
  EXPECT_GT(wp2.smooth_edge_count, 0);
  EXPECT_EQ(wp2.near_sharp_edge_count, 0);
}

// Where a crease fades out, its two sides are one sheet; a vertex on it still takes its normal from
// one side of the crease (its fan's sector facing the approach most), not a blend of both (20 deg
// off either side before sectors).
TEST(MeshSheets, VertexOnAFadingCreaseTakesOneSide) {
  const SurfaceSamples m = test::FadingCrease();
  const MeshSheets s = ComputeMeshSheets(m, {});
  EXPECT_EQ(s.sheet_count, 1);
  EXPECT_GT(s.sharp_edge_count, 0);
  for (int j = 6; j < 17; ++j) {  // x = 0, y from -2 to 8 mm: on the crease
    const int v = 8 + 17 * j;
    EXPECT_NEAR(s.vertex_normals[v].z(), 1, 1e-12) << "y " << j - 8 << " mm";
    int outside = 0;
    for (int k = s.vertex_face_offsets[v]; k < s.vertex_face_offsets[v + 1]; ++k) {
      outside += !s.vertex_face_in_sector[k];
      if (s.vertex_face_in_sector[k]) {
        for (int u : m.faces[s.vertex_faces[k]]) EXPECT_LE(m.positions_m[u].x(), 0) << "a tilted face";
      }
    }
    EXPECT_GT(outside, 0) << "y " << j - 8 << " mm: the tilted faces lie outside the sector";
  }
  // The crease runs on along the near-sharp edges (y -3 to -6 mm) and ends at y = -6 mm: that vertex
  // is on it, though its fan is one sector; the one below is not.
  EXPECT_EQ(s.crease_continuation_count, 3);
  EXPECT_TRUE(s.vertex_on_crease[8 + 17 * 2]);
  EXPECT_FALSE(s.vertex_on_crease[8 + 17 * 1]);
  // Away from the crease a vertex's whole fan is its sector.
  const int flat = 2 + 17 * 12;
  for (int k = s.vertex_face_offsets[flat]; k < s.vertex_face_offsets[flat + 1]; ++k) {
    EXPECT_TRUE(s.vertex_face_in_sector[k]);
  }
}

// A crease along the x axis: a flat strip on one side, on the other a quad per 1-unit segment folded
// down by that segment's angle (the quads apart from each other).
SurfaceSamples CreaseOfSegments(const std::vector<double>& fold_deg) {
  SurfaceSamples m;
  const int n = static_cast<int>(fold_deg.size());
  for (int i = 0; i <= n; ++i) m.positions_m.emplace_back(i, 0, 0);  // the crease: 0..n
  for (int i = 0; i <= n; ++i) m.positions_m.emplace_back(i, 1, 0);  // the flat side: n+1..2n+1
  for (int i = 0; i < n; ++i) {
    const int a = i, b = i + 1, top_a = n + 1 + i, top_b = n + 2 + i;
    m.faces.push_back({a, b, top_b});
    m.faces.push_back({a, top_b, top_a});
    const double t = fold_deg[i] * M_PI / 180;
    const int low_a = static_cast<int>(m.positions_m.size());
    m.positions_m.emplace_back(i, -std::cos(t), -std::sin(t));
    m.positions_m.emplace_back(i + 1, -std::cos(t), -std::sin(t));
    m.faces.push_back({b, a, low_a});
    m.faces.push_back({b, low_a, low_a + 1});
  }
  return m;
}

// A near-sharp edge that continues a crease is part of it (hysteresis); one that meets a crease
// across (a coarse prism's ruling at its cap) is not.
TEST(MeshSheets, NearSharpEdgesContinuingACreaseAreSharp) {
  // 25 deg continues the 40, 28 continues that 25 (a chain), and so on; 10 deg is smooth.
  const MeshSheets s = ComputeMeshSheets(CreaseOfSegments({40, 25, 28, 25, 10}), {});
  EXPECT_EQ(s.crease_continuation_count, 3);
  EXPECT_EQ(s.sharp_edge_count, 1);  // by the angle alone
  EXPECT_EQ(s.near_sharp_edge_count, 3);
  EXPECT_EQ(s.sheet_count, 5);  // the flat strip with the last quad, and the four folded apart
  const MeshSheets alone = ComputeMeshSheets(CreaseOfSegments({10, 10, 25, 10, 10}), {});
  EXPECT_EQ(alone.crease_continuation_count, 0);  // no crease to continue
  EXPECT_EQ(alone.sheet_count, 1);
  // A 14-sided prism (sides turning by 25.7 deg) with caps: the rulings stay smooth.
  SurfaceSamples prism;
  const int sides = 14;
  for (int k = 0; k < sides; ++k) {
    const double a = 2 * M_PI * k / sides;
    prism.positions_m.emplace_back(std::cos(a), std::sin(a), 0);
    prism.positions_m.emplace_back(std::cos(a), std::sin(a), 3);
  }
  prism.positions_m.emplace_back(0, 0, 0);
  prism.positions_m.emplace_back(0, 0, 3);
  for (int k = 0; k < sides; ++k) {
    const int a = 2 * k, b = 2 * ((k + 1) % sides);
    prism.faces.push_back({a, b, b + 1});
    prism.faces.push_back({a, b + 1, a + 1});
    prism.faces.push_back({b, a, 2 * sides});
    prism.faces.push_back({a + 1, b + 1, 2 * sides + 1});
  }
  const MeshSheets p = ComputeMeshSheets(prism, {});
  EXPECT_EQ(p.near_sharp_edge_count, sides);
  EXPECT_EQ(p.crease_continuation_count, 0);
  EXPECT_EQ(p.sheet_count, 3);
}

TEST(MeshSheets, DegenerateAndNonManifoldFaces) {
  SurfaceSamples m;
  m.positions_m = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0.5}, {2, 0, 0}};
  m.faces = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}, {0, 1, 5}};  // edge 0-1 in 3 usable faces; face 3 degenerate
  const MeshSheets s = ComputeMeshSheets(m, {});
  EXPECT_EQ(s.face_sheet[3], -1);
  EXPECT_EQ(s.non_manifold_edge_count, 1);
  EXPECT_THROW(ComputeMeshSheets(m, {0.0, Eigen::Vector3d::UnitZ()}), std::invalid_argument);
}

// The passes that run in parallel give the serial result: the same sheets, counts, normals (to the
// bit) and incidence lists on 1 and on 2 threads, on a block whose faces come in random order and
// whose winding is broken at one face.
TEST(MeshSheets, SameResultOnAnyThreadCount) {
  SurfaceSamples m = MakeWorkpieceMesh(Workpiece::kWp2, {0.004, true});
  std::mt19937 rng(7);
  std::shuffle(m.faces.begin(), m.faces.end(), rng);
  const int n = WorkpieceGridSide(0.004);
  const int centre = n / 2 + (n / 2) * n;
  const auto flipped = std::find_if(m.faces.begin(), m.faces.end(), [&](const std::array<int, 3>& f) {
    return std::find(f.begin(), f.end(), centre) != f.end();
  });
  std::swap((*flipped)[0], (*flipped)[1]);
  MeshSheets serial;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    serial = ComputeMeshSheets(m, {});
  }
  tbb::global_control two(tbb::global_control::max_allowed_parallelism, 2);
  const MeshSheets parallel = ComputeMeshSheets(m, {});
  EXPECT_EQ(serial.sheet_count, 7);  // top, 4 walls, bottom, and the flipped face (its normal points in)
  EXPECT_EQ(serial.inconsistent_edge_count, 3);  // the flipped top face's three edges
  EXPECT_GT(serial.sharp_edge_count, 0);
  EXPECT_EQ(parallel.sheet_count, serial.sheet_count);
  EXPECT_EQ(parallel.sharp_edge_count, serial.sharp_edge_count);
  EXPECT_EQ(parallel.inconsistent_edge_count, serial.inconsistent_edge_count);
  EXPECT_EQ(parallel.non_manifold_edge_count, serial.non_manifold_edge_count);
  EXPECT_EQ(parallel.face_sheet, serial.face_sheet);
  EXPECT_EQ(parallel.vertex_sheet, serial.vertex_sheet);
  EXPECT_EQ(parallel.vertex_face_offsets, serial.vertex_face_offsets);
  EXPECT_EQ(parallel.vertex_faces, serial.vertex_faces);
  EXPECT_EQ(parallel.vertex_face_in_sector, serial.vertex_face_in_sector);
  ASSERT_EQ(parallel.vertex_normals.size(), serial.vertex_normals.size());
  for (size_t v = 0; v < serial.vertex_normals.size(); ++v) {
    ASSERT_EQ(parallel.vertex_normals[v], serial.vertex_normals[v]) << v;
  }
}

}  // namespace
}  // namespace surfcap
