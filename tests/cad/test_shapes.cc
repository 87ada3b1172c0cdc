#include "test_shapes.h"

#include <BRepAlgoAPI_Fuse.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepFilletAPI_MakeFillet.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCone.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <BRepPrimAPI_MakeTorus.hxx>
#include <BRepTools.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Writer.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shape.hxx>
#include <cmath>
#include <gp_Ax3.hxx>
#include <gp_Cone.hxx>
#include <gp_Cylinder.hxx>

namespace surfcap::test {
namespace {

bool EndsWith(const std::string& s, const std::string& end) {
  return s.size() > end.size() && s.compare(s.size() - end.size(), end.size(), end) == 0;
}

bool WriteShape(const TopoDS_Shape& shape, const std::string& path) {
  if (shape.IsNull()) return false;
  if (EndsWith(path, ".brep")) return BRepTools::Write(shape, path.c_str());
  if (EndsWith(path, ".igs")) {
    IGESControl_Controller::Init();
    IGESControl_Writer writer("MM", 1);  // B-rep mode: faces, not trimmed surfaces
    return writer.AddShape(shape) && writer.Write(path.c_str());
  }
  STEPControl_Writer writer;
  if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone) return false;
  return writer.Write(path.c_str()) == IFSelect_RetDone;
}

TopoDS_Shape FilletedBoxWithBoss() {
  const TopoDS_Shape box = BRepPrimAPI_MakeBox(gp_Pnt(-60, -40, 0), 120, 80, 40).Shape();
  BRepFilletAPI_MakeFillet fillet(box);
  for (TopExp_Explorer e(box, TopAbs_EDGE); e.More(); e.Next()) fillet.Add(10, TopoDS::Edge(e.Current()));
  fillet.Build();
  if (!fillet.IsDone()) return {};
  const TopoDS_Shape boss = BRepPrimAPI_MakeCylinder(gp_Ax2(gp_Pnt(0, 0, 39), gp::DZ()), 15, 21).Shape();
  BRepAlgoAPI_Fuse fuse(fillet.Shape(), boss);
  return fuse.IsDone() ? fuse.Shape() : TopoDS_Shape();
}

}  // namespace

bool WritePrimitive(Primitive primitive, const std::string& path) {
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  TopoDS_Shape shape;
  switch (primitive) {
    case Primitive::kCylinder:
      shape = BRepPrimAPI_MakeCylinder(20, 60).Shape();
      break;
    case Primitive::kSphere:
      shape = BRepPrimAPI_MakeSphere(40).Shape();
      break;
    case Primitive::kCone:
      shape = BRepPrimAPI_MakeCone(30, 10, 50).Shape();
      break;
    case Primitive::kTorus:
      shape = BRepPrimAPI_MakeTorus(50, 15).Shape();
      break;
    case Primitive::kHalfCylinder:
      shape = BRepBuilderAPI_MakeFace(gp_Cylinder(gp_Ax3(gp::XOY()), 200), 0, M_PI, 0, 190).Shape();
      break;
    case Primitive::kFilletedBox:
      shape = FilletedBoxWithBoss();
      break;
  }
  return WriteShape(shape, path);
}

bool WriteOpenTube(double radius_mm, double top_radius_mm, double length_mm, const std::string& path) {
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  if (radius_mm == top_radius_mm) {
    return WriteShape(
        BRepBuilderAPI_MakeFace(gp_Cylinder(gp_Ax3(gp::XOY()), radius_mm), 0, 2 * M_PI, 0, length_mm).Shape(),
        path);
  }
  // gp_Cone: semi-angle and the radius at the placement's origin; v runs along the generatrix.
  const double semi_angle = std::atan2(top_radius_mm - radius_mm, length_mm);
  const double slant = std::hypot(top_radius_mm - radius_mm, length_mm);
  return WriteShape(
      BRepBuilderAPI_MakeFace(gp_Cone(gp_Ax3(gp::XOY()), semi_angle, radius_mm), 0, 2 * M_PI, 0, slant)
          .Shape(),
      path);
}

}  // namespace surfcap::test
