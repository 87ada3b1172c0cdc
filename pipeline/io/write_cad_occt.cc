// Part of the CAD module (libsurfcap_occt_reader.so): a height field over a square as a STEP solid,
// for `surfcap workpiece wp1 -o wp1.step` (the reference workpieces as CAD models, issue 14).
#include <BRepAlgoAPI_Common.hxx>
#include <BRepBuilderAPI_MakeFace.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakePrism.hxx>
#include <GeomAPI_PointsToBSplineSurface.hxx>
#include <Geom_BSplineSurface.hxx>
#include <Interface_Static.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <STEPControl_Writer.hxx>
#include <Standard_Failure.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <algorithm>
#include <string>
#include <vector>

#include "pipeline/io/cad_writer.h"

namespace {

// The top: a C2 bicubic B-spline interpolating the heights (mm) at the grid nodes.
TopoDS_Face TopFace(const surfcap::HeightFieldSolid& field) {
  const int n = field.nodes_per_side;
  TColStd_Array2OfReal z(1, n, 1, n);
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) z(i + 1, j + 1) = field.heights_m[j * n + i] * 1e3;
  }
  const double step = 2 * field.grid_half_width_m * 1e3 / (n - 1), x0 = -field.grid_half_width_m * 1e3;
  GeomAPI_PointsToBSplineSurface interpolation;
  interpolation.Interpolate(z, x0, step, x0, step);
  if (!interpolation.IsDone()) throw std::runtime_error("OpenCASCADE could not interpolate the heights");
  // The spline's (u, v) are its (x, y) in mm (the grid form of Interpolate): trim to the part.
  const double w = field.half_width_m * 1e3;
  BRepBuilderAPI_MakeFace face(interpolation.Surface(), -w, w, -w, w, 1e-6);
  if (!face.IsDone()) throw std::runtime_error("OpenCASCADE could not trim the top face");
  return face.Face();
}

// The solid: the top swept down below z = 0, cut by the half space z >= 0 (a box wider than the part,
// so that no face of the cut coincides with a wall).
TopoDS_Shape Solid(const TopoDS_Face& top, const surfcap::HeightFieldSolid& field) {
  const double top_mm = 1e3 * *std::max_element(field.heights_m.begin(), field.heights_m.end());
  const TopoDS_Shape prism = BRepPrimAPI_MakePrism(top, gp_Vec(0, 0, -(top_mm + 50))).Shape();
  const double w = 4e3 * field.half_width_m;
  const TopoDS_Shape above = BRepPrimAPI_MakeBox(gp_Pnt(-w / 2, -w / 2, 0), w, w, top_mm + 50).Shape();
  BRepAlgoAPI_Common common(prism, above);
  if (!common.IsDone()) throw std::runtime_error("OpenCASCADE could not close the solid");
  return common.Shape();
}

}  // namespace

extern "C" int surfcap_write_height_field_step(const surfcap::HeightFieldSolid& field,
                                               const std::string& path, std::string& error) {
  try {
    Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
    const TopoDS_Face top = TopFace(field);
    const TopoDS_Shape shape = field.closed ? Solid(top, field) : TopoDS_Shape(top);
    STEPControl_Writer writer;
    Interface_Static::SetCVal("write.step.unit", "MM");
    if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone) {
      error = "OpenCASCADE could not translate the shape to STEP";
      return 1;
    }
    if (writer.Write(path.c_str()) != IFSelect_RetDone) {
      error = path + ": cannot write the STEP file";
      return 5;
    }
    return 0;
  } catch (const Standard_Failure& e) {
    error = std::string("OpenCASCADE failed: ") + e.GetMessageString();
  } catch (const std::exception& e) {
    error = e.what();
  }
  return 1;
}
