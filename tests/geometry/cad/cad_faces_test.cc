#include "geometry/cad/cad_faces.h"

#include <gtest/gtest.h>

namespace surfcap {
namespace {

// Two CAD faces: a unit square in z = 0 facing +z (two triangles), and a square wall in x = 0 facing
// -x; the approach +z with a 75 degree cone takes all of the first, none of the second.
TEST(CadFaces, AreaBoxNormalAndFacingShare) {
  SurfaceSamples s;
  s.positions_m = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {0, 1, 0}};
  s.faces = {{0, 1, 2}, {0, 2, 3}, {4, 5, 6}, {4, 6, 7}};
  s.cad_face = {0, 0, 0, 0, 1, 1, 1, 1};
  s.cad_face_types = {static_cast<int>(CadSurfaceType::kPlane), static_cast<int>(CadSurfaceType::kBSpline)};
  const std::vector<CadFaceSummary> faces = SummarizeCadFaces(s, Eigen::Vector3d::UnitZ(), 75);
  ASSERT_EQ(faces.size(), 2u);
  EXPECT_EQ(faces[0].points, 4);
  EXPECT_EQ(faces[0].triangles, 2);
  EXPECT_DOUBLE_EQ(faces[0].area_m2, 1);
  EXPECT_TRUE(faces[0].mean_normal.isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_DOUBLE_EQ(faces[0].facing_share, 1);
  EXPECT_TRUE(faces[0].hi.isApprox(Eigen::Vector3d(1, 1, 0)));
  EXPECT_TRUE(faces[1].mean_normal.isApprox(-Eigen::Vector3d::UnitX()));
  EXPECT_DOUBLE_EQ(faces[1].facing_share, 0);
  EXPECT_STREQ(CadSurfaceTypeName(faces[1].type), "b-spline");
}

}  // namespace
}  // namespace surfcap
