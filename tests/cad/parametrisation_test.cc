// The paper's parametrisation invariance on a real B-spline parametrisation: S_C (eq. 46) from the
// CAD surface's own (u, v) derivatives equals S_C from the Monge form (normal, principal directions
// and curvatures) at the same point, which is what surfcap's exact CAD path feeds Phase B.
#include <gtest/gtest.h>

#include <BRepAdaptor_Surface.hxx>
#include <BRepBuilderAPI_NurbsConvert.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRepTools.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>

#include "geometry/surface/surface_frame.h"

namespace surfcap {
namespace {

Eigen::Vector3d M(const gp_XYZ& p) { return Eigen::Vector3d(p.X(), p.Y(), p.Z()) * 1e-3; }  // mm -> m

// A torus (R 50, r 15 mm) converted to B-splines: over a 9 x 9 grid of its (u, v), S_C from the
// derivatives and from the Monge form agree to 1e-9 of |S_C| (both are double-precision evaluations
// of the same surface: rounding only), and S_C's singular values are |k1| and |k2|.
TEST(CadParametrisation, ScFromSplineDerivativesEqualsScFromMongeForm) {
  const TopoDS_Shape torus = BRepBuilderAPI_NurbsConvert(BRepPrimAPI_MakeTorus(50, 15).Shape()).Shape();
  int compared = 0;
  for (TopExp_Explorer it(torus, TopAbs_FACE); it.More(); it.Next()) {
    const TopoDS_Face face = TopoDS::Face(it.Current());
    const BRepAdaptor_Surface surface(face);
    ASSERT_EQ(surface.GetType(), GeomAbs_BSplineSurface);
    double u0, u1, v0, v1;
    BRepTools::UVBounds(face, u0, u1, v0, v1);
    for (int i = 1; i <= 9; ++i) {
      for (int j = 1; j <= 9; ++j) {
        const double u = u0 + (u1 - u0) * i / 10, v = v0 + (v1 - v0) * j / 10;
        gp_Pnt p;
        gp_Vec du, dv, duu, dvv, duv;
        surface.D2(u, v, p, du, dv, duu, dvv, duv);
        const SurfaceFrame from_uv = SurfaceFrameFromDerivatives(M(p.XYZ()), M(du.XYZ()), M(dv.XYZ()),
                                                                 M(duu.XYZ()), M(duv.XYZ()), M(dvv.XYZ()));
        BRepLProp_SLProps props(surface, u, v, 2, 1e-9);
        ASSERT_TRUE(props.IsCurvatureDefined());
        gp_Dir d_max, d_min;
        props.CurvatureDirections(d_max, d_min);
        const Eigen::Vector3d n = M(props.Normal().XYZ()) * 1e3, d1 = M(d_max.XYZ()) * 1e3;
        const SurfaceFrame from_monge = SurfaceFrameFromMonge(
            M(p.XYZ()), d1, n.cross(d1), n, props.MaxCurvature() * 1e3, props.MinCurvature() * 1e3);
        const double scale = from_monge.S_C.norm();
        EXPECT_LT((from_uv.S_C - from_monge.S_C).norm(), 1e-9 * scale) << "u " << u << " v " << v;
        EXPECT_LT((from_uv.normal - n).norm(), 1e-12);
        EXPECT_NEAR(from_uv.k1_per_m, props.MaxCurvature() * 1e3, 1e-9 * scale);
        EXPECT_NEAR(from_uv.k2_per_m, props.MinCurvature() * 1e3, 1e-9 * scale);
        ++compared;
      }
    }
  }
  EXPECT_GE(compared, 81);
}

}  // namespace
}  // namespace surfcap
