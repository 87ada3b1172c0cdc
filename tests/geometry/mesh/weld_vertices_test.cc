#include "geometry/mesh/weld_vertices.h"

#include <gtest/gtest.h>

namespace surfcap {
namespace {

// An n x n grid of squares as a triangle soup: 3 corners per triangle, nothing shared.
SurfaceSamples GridSoup(int n) {
  SurfaceSamples s;
  auto corner = [](int i, int j) { return Eigen::Vector3d(0.1 * i, 0.1 * j, 0.01 * i * j); };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      for (const auto& tri : {std::array<std::array<int, 2>, 3>{{{i, j}, {i + 1, j}, {i + 1, j + 1}}},
                              std::array<std::array<int, 2>, 3>{{{i, j}, {i + 1, j + 1}, {i, j + 1}}}}) {
        const int first = s.VertexCount();
        for (const auto& c : tri) s.positions_m.push_back(corner(c[0], c[1]));
        s.faces.push_back({first, first + 1, first + 2});
      }
    }
  }
  return s;
}

TEST(WeldVertices, SoupBecomesSharedVertexMesh) {
  SurfaceSamples s = GridSoup(50);
  const SurfaceSamples soup = s;
  const WeldResult r = WeldIdenticalVertices(s);
  EXPECT_EQ(s.VertexCount(), 51 * 51);
  EXPECT_EQ(r.merged_vertices, 6 * 50 * 50 - 51 * 51);
  EXPECT_EQ(r.dropped_faces, 0);
  ASSERT_EQ(s.faces.size(), soup.faces.size());
  // Every face keeps its corners (same coordinates, same order: the orientation is unchanged).
  for (size_t f = 0; f < s.faces.size(); ++f) {
    for (int c = 0; c < 3; ++c) {
      EXPECT_EQ(s.positions_m[s.faces[f][c]], soup.positions_m[soup.faces[f][c]]);
    }
  }
  // Vertices in order of first appearance: the first triangle's corners are 0, 1, 2.
  EXPECT_EQ(s.faces[0], (std::array<int, 3>{0, 1, 2}));
  // No two vertices left with equal coordinates.
  for (int a = 0; a < s.VertexCount(); a += 37) {
    for (int b = a + 1; b < s.VertexCount(); ++b) ASSERT_NE(s.positions_m[a], s.positions_m[b]);
  }
}

TEST(WeldVertices, SignedZerosAreOneVertexAndNearbyPointsAreNot) {
  SurfaceSamples s;
  s.positions_m = {{0.0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {-0.0, 0, -0.0}, {1, 0, 0}, {0, 1, 1e-300}};
  s.faces = {{0, 1, 2}, {3, 4, 5}};
  const WeldResult r = WeldIdenticalVertices(s);
  EXPECT_EQ(s.VertexCount(), 4);  // (0,1,1e-300) differs from (0,1,0): only exact duplicates merge
  EXPECT_EQ(r.merged_vertices, 2);
  EXPECT_EQ(s.faces[1], (std::array<int, 3>{0, 1, 3}));
}

TEST(WeldVertices, FacesThatCollapseAreDroppedAndNormalsFollowTheirVertices) {
  SurfaceSamples s;
  s.positions_m = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 0}, {1, 0, 0}};
  s.normals = {{0, 0, 1}, {0, 0, 2}, {0, 0, 3}, {0, 0, 4}, {0, 0, 5}, {0, 0, 6}};
  s.faces = {{0, 1, 2}, {3, 4, 5}};  // the second repeats (1, 0, 0)
  const WeldResult r = WeldIdenticalVertices(s);
  EXPECT_EQ(r.dropped_faces, 1);
  ASSERT_EQ(s.faces.size(), 1u);
  ASSERT_EQ(s.normals.size(), 3u);
  EXPECT_EQ(s.normals[1].z(), 2);  // the first occurrence's
}

// Started with a table for one vertex, the welder grows through many rehashes and still gives every
// repeated point its first index, vertices in order of first appearance.
TEST(VertexWelder, GrowsPastItsEstimateAndKeepsEveryIndex) {
  VertexWelder welder(1);
  auto point = [](int i) { return Eigen::Vector3d(0.001 * (i % 97), 0.001 * (i / 97), 1.5); };
  constexpr int kDistinct = 5000;
  for (int i = 0; i < kDistinct; ++i) {
    ASSERT_EQ(welder.Add(point(i)), i);
    if (i % 3 == 0) {
      ASSERT_EQ(welder.Add(point(i / 2)), i / 2);  // an earlier point again
    }
  }
  for (int i = kDistinct - 1; i >= 0; i -= 7) ASSERT_EQ(welder.Add(point(i)), i);
  ASSERT_EQ(welder.positions().size(), static_cast<size_t>(kDistinct));
  for (int i = 0; i < kDistinct; ++i) ASSERT_EQ(welder.positions()[i], point(i));
}

}  // namespace
}  // namespace surfcap
