#include "geometry/mesh_sheets.h"

#include <gtest/gtest.h>

#include "geometry/workpiece.h"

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
  const std::vector<int> ring = MeshRingNeighbourhood(m, s, corner, 32, 96, scratch);
  EXPECT_GE(ring.size(), 32u);
  EXPECT_EQ(ring[0], corner);
  const int n = WorkpieceGridSide(0.005);
  for (int v : ring) EXPECT_LT(v, n * n) << "a wall or bottom vertex leaked in";
  // An interior vertex of a regular grid: rings 1, 2, 3 hold 6, 12, 18 vertices.
  const int centre = n / 2 + (n / 2) * n;
  EXPECT_EQ(MeshRingNeighbourhood(m, s, centre, 7, 96, scratch).size(), 7u);
  EXPECT_EQ(MeshRingNeighbourhood(m, s, centre, 8, 96, scratch).size(), 19u);
  EXPECT_EQ(MeshRingNeighbourhood(m, s, centre, 32, 96, scratch).size(), 37u);
  EXPECT_EQ(MeshRingNeighbourhood(m, s, centre, 32, 30, scratch).size(), 30u);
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

}  // namespace
}  // namespace surfcap
