#include "geometry/cad/cad_seams.h"

#include <gtest/gtest.h>

namespace surfcap {
namespace {

ExactCurvature Exact(const Eigen::Vector3d& normal, double k = 0) {
  ExactCurvature e;
  e.defined = true;
  e.normal = normal;
  e.d1 = normal.unitOrthogonal();
  e.d2 = normal.cross(e.d1);
  e.k1_per_m = e.k2_per_m = k;
  return e;
}

// Two faces sharing an edge, each with its own copy of the edge's two nodes: welded where the faces
// meet smoothly (normals 10 deg apart), kept apart across a crease (90 deg); the first copy keeps its
// exact values and CAD face, the order of the survivors is kept, a triangle left degenerate is dropped.
TEST(CadSeams, WeldsSmoothEdgesKeepsCreases) {
  for (const double angle_deg : {10.0, 90.0}) {
    const double a = angle_deg * M_PI / 180;
    const Eigen::Vector3d n0(0, 0, 1), n1(std::sin(a), 0, std::cos(a));
    SurfaceSamples s;
    s.positions_m = {{0, 0, 0}, {0, 1, 0}, {-1, 0.5, 0},  // face 0
                     {0, 0, 0}, {0, 1, 0}, {1, 0.5, 0}};  // face 1, sharing the edge x = 0
    s.exact = {Exact(n0), Exact(n0), Exact(n0), Exact(n1, 2), Exact(n1, 2), Exact(n1, 2)};
    s.cad_face = {0, 0, 0, 1, 1, 1};
    s.faces = {{0, 2, 1}, {3, 4, 5}};
    const SeamWeld w = WeldSmoothSeams(s, 30);
    if (angle_deg < 30) {
      EXPECT_EQ(w.merged_vertices, 2);
      ASSERT_EQ(s.VertexCount(), 4);
      EXPECT_EQ(s.faces[1], (std::array<int, 3>{0, 1, 3}));
      EXPECT_EQ(s.cad_face, (std::vector<int>{0, 0, 0, 1}));
      EXPECT_EQ(s.exact[0].k1_per_m, 0);  // the first copy's values
      EXPECT_EQ(s.positions_m[3], Eigen::Vector3d(1, 0.5, 0));
    } else {
      EXPECT_EQ(w.merged_vertices, 0);
      EXPECT_EQ(s.VertexCount(), 6);
    }
    EXPECT_EQ(w.dropped_faces, 0);
  }
  SurfaceSamples degenerate;  // two corners of one triangle on the same smooth spot
  degenerate.positions_m = {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}};
  degenerate.exact = {Exact({0, 0, 1}), Exact({0, 0, 1}), Exact({0, 0, 1})};
  degenerate.faces = {{0, 1, 2}};
  EXPECT_EQ(WeldSmoothSeams(degenerate, 30).dropped_faces, 1);
  EXPECT_TRUE(degenerate.faces.empty());
}

}  // namespace
}  // namespace surfcap
