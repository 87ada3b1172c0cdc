#include "test_shapes.h"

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
#include <TopoDS_Shape.hxx>

namespace surfcap::test {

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
  }
  if (path.size() > 5 && path.compare(path.size() - 5, 5, ".brep") == 0) return BRepTools::Write(shape, path.c_str());
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".igs") == 0) {
    IGESControl_Controller::Init();
    IGESControl_Writer writer("MM", 1);  // B-rep mode: faces, not trimmed surfaces
    return writer.AddShape(shape) && writer.Write(path.c_str());
  }
  STEPControl_Writer writer;
  if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone) return false;
  return writer.Write(path.c_str()) == IFSelect_RetDone;
}

}  // namespace surfcap::test
