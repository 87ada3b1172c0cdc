// The CAD reader module (libsurfcap_occt_reader.so, reader_modules.h): STEP, IGES and BREP through
// OpenCASCADE, tessellated with BRepMesh_IncrementalMesh, every node with the exact differential
// geometry of its face's surface at the node's (u, v) (BRepLProp_SLProps). Runs in the parser's child
// process, once and on one thread (OpenCASCADE's readers are not safe on several threads at once).
#include <unistd.h>

#include <BRepAdaptor_Surface.hxx>
#include <BRepBndLib.hxx>
#include <BRepLProp_SLProps.hxx>
#include <BRepMesh_IncrementalMesh.hxx>
#include <BRepTools.hxx>
#include <BRepTopAdaptor_FClass2d.hxx>
#include <BRep_Builder.hxx>
#include <BRep_Tool.hxx>
#include <GeomAPI_ProjectPointOnSurf.hxx>
#include <Geom_Surface.hxx>
#include <IGESControl_Reader.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <Message_ProgressIndicator.hxx>
#include <Message_ProgressScope.hxx>
#include <Poly_Triangulation.hxx>
#include <STEPControl_Reader.hxx>
#include <Standard_Failure.hxx>
#include <TopExp_Explorer.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Face.hxx>
#include <TopoDS_Shape.hxx>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <vector>

#include "pipeline/io/errors.h"
#include "pipeline/io/load_surface.h"
#include "pipeline/io/reader_modules.h"

namespace surfcap {
namespace {

Eigen::Vector3d ToEigen(const gp_XYZ& p) { return {p.X(), p.Y(), p.Z()}; }

// One of OpenCASCADE's steps on stderr as surfcap's other stages show theirs (pipeline/job/progress.h):
// "surfcap: tessellating  42%" redrawn on a terminal, a line every 25 % in a log; written to `fd`
// (CadMeshOptions::progress_fd), nothing where it is -1.
class StepProgress : public Message_ProgressIndicator {
 public:
  StepProgress(const char* step, int fd) : step_(step), fd_(fd), tty_(fd >= 0 && ::isatty(fd)) {}
  ~StepProgress() override {
    if (fd_ >= 0 && tty_ && last_ >= 0) dprintf(fd_, "\n");
  }
  void Show(const Message_ProgressScope&, const Standard_Boolean) override {
    if (fd_ < 0) return;
    int percent = static_cast<int>(100 * GetPosition());
    if (!tty_) percent -= percent % 25;
    if (percent <= last_) return;
    last_ = percent;
    dprintf(fd_, tty_ ? "\rsurfcap: %-12s %3d%%" : "surfcap: %-12s %3d%%\n", step_, percent);
  }

 private:
  const char* step_;
  int fd_;
  bool tty_;
  int last_ = -1;
};

// The roots of a STEP or IGES reader that has read its file, as one shape.
template <class Reader>
TopoDS_Shape Transfer(Reader& reader, int progress_fd) {
  Handle(StepProgress) shown = new StepProgress("transferring", progress_fd);
  reader.TransferRoots(shown->Start());
  return reader.OneShape();
}

// The shape of a STEP, IGES or BREP file; OpenCASCADE gives its geometry in millimetres.
TopoDS_Shape ReadShape(const std::string& path, InputFormat format, int progress_fd) {
  if (progress_fd >= 0) dprintf(progress_fd, "surfcap: reading      %s (OpenCASCADE)\n", path.c_str());
  TopoDS_Shape shape;
  if (format == InputFormat::kStep) {
    STEPControl_Reader reader;
    if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
      throw InputError(path, "OpenCASCADE cannot read this STEP file");
    shape = Transfer(reader, progress_fd);
  } else if (format == InputFormat::kIges) {
    IGESControl_Reader reader;
    if (reader.ReadFile(path.c_str()) != IFSelect_RetDone)
      throw InputError(path, "OpenCASCADE cannot read this IGES file");
    shape = Transfer(reader, progress_fd);
  } else {
    BRep_Builder builder;
    Handle(StepProgress) shown = new StepProgress("reading", progress_fd);
    if (!BRepTools::Read(shape, path.c_str(), builder, shown->Start()))
      throw InputError(path, "OpenCASCADE cannot read this BREP file");
  }
  if (shape.IsNull()) throw InputError(path, "the file holds no shape");
  return shape;
}

// OpenCASCADE's values at (u, v) of `face`, per mm, turned into surfcap's: outward normal (a reversed
// face flips it, and swaps and negates the principal curvatures), k1 >= k2 per metre, d2 = n x d1.
ExactCurvature ExactAt(const BRepAdaptor_Surface& surface, bool reversed, double u, double v) {
  ExactCurvature e;
  BRepLProp_SLProps props(surface, u, v, 2, 1e-9);
  if (!props.IsNormalDefined() || !props.IsCurvatureDefined()) return e;
  const double sign = reversed ? -1 : 1;
  e.normal = sign * ToEigen(props.Normal().XYZ());
  double k_max = props.MaxCurvature() * 1e3, k_min = props.MinCurvature() * 1e3;
  Eigen::Vector3d d_max, d_min;
  if (props.IsUmbilic()) {  // every direction is principal: any tangent one
    gp_Dir du;
    props.TangentU(du);
    d_max = ToEigen(du.XYZ());
    d_min = e.normal.cross(d_max);
  } else {
    gp_Dir dmax, dmin;
    props.CurvatureDirections(dmax, dmin);
    d_max = ToEigen(dmax.XYZ());
    d_min = ToEigen(dmin.XYZ());
  }
  if (reversed) {
    std::swap(k_max, k_min);
    k_max = -k_max;
    k_min = -k_min;
    std::swap(d_max, d_min);
  }
  e.k1_per_m = k_max;
  e.k2_per_m = k_min;
  e.d1 = (d_max - d_max.dot(e.normal) * e.normal).normalized();
  e.d2 = e.normal.cross(e.d1);
  e.defined = e.normal.allFinite() && e.d1.allFinite() && std::isfinite(k_max) && std::isfinite(k_min);
  return e;
}

// Appends face `index`'s triangulation (nodes, triangles oriented outward, exact values) to `s`.
// Every face keeps its own nodes here (the loader welds them where faces meet smoothly, cad_seams.h).
void AppendFace(const TopoDS_Face& face, int index, double metres_per_unit, SurfaceSamples& s) {
  TopLoc_Location location;
  const Handle(Poly_Triangulation) triangulation = BRep_Tool::Triangulation(face, location);
  if (triangulation.IsNull() || triangulation->NbNodes() == 0) return;
  const gp_Trsf& placement = location.Transformation();
  const bool reversed = face.Orientation() == TopAbs_REVERSED;
  const BRepAdaptor_Surface surface(face);
  const int offset = static_cast<int>(s.positions_m.size());
  for (int i = 1; i <= triangulation->NbNodes(); ++i) {
    s.positions_m.push_back(ToEigen(triangulation->Node(i).Transformed(placement).XYZ()) * metres_per_unit);
    ExactCurvature e;
    if (triangulation->HasUVNodes()) {
      const gp_Pnt2d uv = triangulation->UVNode(i);
      e = ExactAt(surface, reversed, uv.X(), uv.Y());
    }
    s.exact.push_back(e);
    s.cad_face.push_back(index);
  }
  for (int t = 1; t <= triangulation->NbTriangles(); ++t) {
    int a, b, c;
    triangulation->Triangle(t).Get(a, b, c);
    if (reversed) std::swap(b, c);
    s.faces.push_back({offset + a - 1, offset + b - 1, offset + c - 1});
  }
}

// The length of the surface's iso-curve through `fixed` along u (along_u) or v, from 32 chords (mm).
double IsoLength(const BRepAdaptor_Surface& surface, bool along_u, double lo, double hi, double fixed) {
  double length = 0;
  gp_Pnt previous = along_u ? surface.Value(lo, fixed) : surface.Value(fixed, lo);
  for (int k = 1; k <= 32; ++k) {
    const double t = lo + (hi - lo) * k / 32;
    const gp_Pnt p = along_u ? surface.Value(t, fixed) : surface.Value(fixed, t);
    length += p.Distance(previous);
    previous = p;
  }
  return length;
}

// The longest of three iso-curves (at both ends and the middle) along u or v (mm).
double LongestIso(const BRepAdaptor_Surface& surface, bool along_u, double lo, double hi, double other_lo,
                  double other_hi) {
  double longest = 0;
  for (double fixed : {other_lo, 0.5 * (other_lo + other_hi), other_hi})
    longest = std::max(longest, IsoLength(surface, along_u, lo, hi, fixed));
  return longest;
}

// Two triangles for every grid cell whose four corners are nodes, oriented outward.
void AppendGridTriangles(const std::vector<int>& node, int nu, int nv, bool reversed, SurfaceSamples& s) {
  for (int j = 0; j + 1 < nv; ++j) {
    for (int i = 0; i + 1 < nu; ++i) {
      const int a = node[size_t(j) * nu + i], b = node[size_t(j) * nu + i + 1];
      const int c = node[size_t(j + 1) * nu + i + 1], d = node[size_t(j + 1) * nu + i];
      if (a < 0 || b < 0 || c < 0 || d < 0) continue;
      if (reversed) {
        s.faces.push_back({a, c, b});
        s.faces.push_back({a, d, c});
      } else {
        s.faces.push_back({a, b, c});
        s.faces.push_back({a, c, d});
      }
    }
  }
}

// Appends an even (u, v) grid of face `index`, about `spacing` mm apart on the surface: the nodes
// inside the face's boundary with their exact values, and the cells' triangles. Serial: splitting the
// rows over two std::threads (each with its own adaptor copy) changed the result on WP1's B-spline
// top, then aborted once the classifier was kept serial; OpenCASCADE 7.6's evaluators are not
// trusted on several threads here.
void AppendFaceGrid(const TopoDS_Face& face, int index, double spacing, SurfaceSamples& s) {
  double u0, u1, v0, v1;
  BRepTools::UVBounds(face, u0, u1, v0, v1);
  const BRepAdaptor_Surface surface(face);
  const int nu = std::clamp(
      static_cast<int>(std::ceil(LongestIso(surface, true, u0, u1, v0, v1) / spacing)) + 1, 2, 20000);
  const int nv = std::clamp(
      static_cast<int>(std::ceil(LongestIso(surface, false, v0, v1, u0, u1) / spacing)) + 1, 2, 20000);
  const BRepTopAdaptor_FClass2d inside(face, 1e-9);
  const bool reversed = face.Orientation() == TopAbs_REVERSED;
  std::vector<int> node(static_cast<size_t>(nu) * nv, -1);
  for (int j = 0; j < nv; ++j) {
    for (int i = 0; i < nu; ++i) {
      const double u = u0 + (u1 - u0) * i / (nu - 1), v = v0 + (v1 - v0) * j / (nv - 1);
      if (inside.Perform(gp_Pnt2d(u, v)) == TopAbs_OUT) continue;
      node[static_cast<size_t>(j) * nu + i] = static_cast<int>(s.positions_m.size());
      s.positions_m.push_back(ToEigen(surface.Value(u, v).XYZ()) * 1e-3);
      s.exact.push_back(ExactAt(surface, reversed, u, v));
      s.cad_face.push_back(index);
    }
  }
  AppendGridTriangles(node, nu, nv, reversed, s);
}

// Tessellates every face of `shape` within the options' chord tolerance (the default for the shape's
// size where it is 0, load_surface.h) and angular deflection; returns the chord tolerance used (mm).
double Tessellate(const TopoDS_Shape& shape, const CadMeshOptions& options) {
  double deflection_mm = options.deflection_mm;
  if (deflection_mm <= 0) {
    Bnd_Box box;  // the surfaces' own extent (not their B-spline poles'), no tolerance gaps
    BRepBndLib::AddOptimal(shape, box, false, false);
    deflection_mm = DefaultDeflectionMm(box.IsVoid() ? 0 : std::sqrt(box.SquareExtent()));
  }
  if (options.progress_fd >= 0)
    dprintf(options.progress_fd, "surfcap: tessellating at %.3g mm\n", deflection_mm);
  IMeshTools_Parameters parameters;
  parameters.Deflection = deflection_mm;
  parameters.Angle = options.angular_deflection_deg * M_PI / 180;
  Handle(StepProgress) shown = new StepProgress("tessellating", options.progress_fd);
  BRepMesh_IncrementalMesh mesher(shape, parameters, shown->Start());
  return deflection_mm;
}

SurfaceSamples ReadCad(const std::string& path, const InputInfo& info, const CadMeshOptions& options) {
  // OpenCASCADE reports on std::cout; surfcap's stdout is the user's.
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  try {
    TopoDS_Shape shape = ReadShape(path, info.format, options.progress_fd);
    BRepTools::Clean(shape);
    SurfaceSamples s;
    if (options.spacing_mm <= 0) s.cad_deflection_mm = Tessellate(shape, options);
    int index = 0;
    for (TopExp_Explorer it(shape, TopAbs_FACE); it.More(); it.Next(), ++index) {
      const TopoDS_Face& face = TopoDS::Face(it.Current());
      const int type = static_cast<int>(BRepAdaptor_Surface(face).GetType());  // GeomAbs_SurfaceType
      s.cad_face_types.push_back(type >= 0 && type <= static_cast<int>(CadSurfaceType::kOther)
                                     ? type
                                     : static_cast<int>(CadSurfaceType::kOther));
      if (options.spacing_mm > 0) {
        AppendFaceGrid(face, index, options.spacing_mm, s);
      } else {
        AppendFace(face, index, 1e-3, s);
      }
    }
    if (index == 0) throw InputError(path, "the shape has no faces (a STEP of curves or points only?)");
    if (s.faces.empty())
      throw InputError(path,
                       "OpenCASCADE could not tessellate any of its " + std::to_string(index) + " faces");
    return s;
  } catch (const Standard_Failure& e) {
    throw InputError(path, std::string("OpenCASCADE failed on it: ") + e.GetMessageString());
  }
}

// A point's projection onto a face: the face, its (u, v) and the distance (mm).
struct Projection {
  int face = -1;
  double u = 0, v = 0, distance_mm = std::numeric_limits<double>::infinity();
};

// The faces of a shape, in TopExp order (ReadCad's face indices), and what projecting onto them needs,
// built when first used.
class ShapeFaces {
 public:
  explicit ShapeFaces(const TopoDS_Shape& shape) {
    for (TopExp_Explorer it(shape, TopAbs_FACE); it.More(); it.Next())
      faces_.push_back(TopoDS::Face(it.Current()));
    projectors_.resize(faces_.size());
  }
  int Count() const { return static_cast<int>(faces_.size()); }
  const TopoDS_Face& Face(int f) const { return faces_[f]; }
  // `best` replaced by p's (mm) projection onto face f where that lies inside the face and nearer.
  void Project(const gp_Pnt& p, int f, Projection& best) {
    Projector& on = On(f);
    if (!on.valid) return;
    on.projection.Perform(p.Transformed(on.to_local));
    if (!on.projection.IsDone() || on.projection.NbPoints() == 0 ||
        !(on.projection.LowerDistance() < best.distance_mm))
      return;
    double u, v;
    on.projection.LowerDistanceParameters(u, v);
    if (on.inside->Perform(gp_Pnt2d(u, v)) == TopAbs_OUT) return;
    best = {f, u, v, on.projection.LowerDistance()};
  }

 private:
  // A face's projector, set up once (its extrema grid over the face's (u, v) box is the costly part:
  // ~50 ms for WP2's 126 x 126 B-spline) and its boundary classifier.
  struct Projector {
    bool valid = false;
    gp_Trsf to_local;
    GeomAPI_ProjectPointOnSurf projection;
    std::unique_ptr<BRepTopAdaptor_FClass2d> inside;
  };
  Projector& On(int f) {
    if (projectors_[f]) return *projectors_[f];
    projectors_[f] = std::make_unique<Projector>();
    Projector& on = *projectors_[f];
    TopLoc_Location location;
    const Handle(Geom_Surface) surface = BRep_Tool::Surface(faces_[f], location);
    if (surface.IsNull()) return on;
    double u0, u1, v0, v1;
    BRepTools::UVBounds(faces_[f], u0, u1, v0, v1);
    on.to_local = location.Transformation().Inverted();
    on.projection.Init(surface, u0, u1, v0, v1);
    on.inside = std::make_unique<BRepTopAdaptor_FClass2d>(faces_[f], 1e-9);
    on.valid = true;
    return on;
  }
  std::vector<TopoDS_Face> faces_;
  std::vector<std::unique_ptr<Projector>> projectors_;
};

// A hint's projection farther than this (mm) from the point is checked against every face.
constexpr double kHintReach_mm = 0.05;

// Each query point (m) onto the nearest face of `path`'s shape (trying its hinted face first, then,
// where that misses or is farther than kHintReach_mm, every face): positions_m the point on the face,
// exact its values there, cad_face the face (-1 and exact undefined where no face takes it).
SurfaceSamples ProjectOntoCad(const std::string& path, const InputInfo& info,
                              const std::vector<Eigen::Vector3d>& queries_m,
                              const std::vector<int>& face_hints) {
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  try {
    TopoDS_Shape shape = ReadShape(path, info.format, -1);
    ShapeFaces faces(shape);
    SurfaceSamples out;
    out.positions_m = queries_m;
    out.exact.resize(queries_m.size());
    out.cad_face.assign(queries_m.size(), -1);
    for (size_t i = 0; i < queries_m.size(); ++i) {
      const Eigen::Vector3d q = queries_m[i] * 1e3;
      const gp_Pnt p(q.x(), q.y(), q.z());
      Projection best;
      const int hint = i < face_hints.size() ? face_hints[i] : -1;
      if (hint >= 0 && hint < faces.Count()) faces.Project(p, hint, best);
      if (!(best.distance_mm <= kHintReach_mm)) {
        for (int f = 0; f < faces.Count(); ++f) {
          if (f != hint) faces.Project(p, f, best);
        }
      }
      if (best.face < 0) continue;
      const TopoDS_Face& face = faces.Face(best.face);
      const BRepAdaptor_Surface surface(face);
      out.positions_m[i] = ToEigen(surface.Value(best.u, best.v).XYZ()) * 1e-3;
      out.exact[i] = ExactAt(surface, face.Orientation() == TopAbs_REVERSED, best.u, best.v);
      out.cad_face[i] = best.face;
    }
    return out;
  } catch (const Standard_Failure& e) {
    throw InputError(path, std::string("OpenCASCADE failed on it: ") + e.GetMessageString());
  }
}

}  // namespace
}  // namespace surfcap

// The module's projection entry point (reader_modules.h).
extern "C" int surfcap_project_cad(const std::string& path, const surfcap::InputInfo& info,
                                   const std::vector<Eigen::Vector3d>& queries_m,
                                   const std::vector<int>& face_hints, surfcap::SurfaceSamples& out,
                                   std::string& error) {
  return surfcap::CallReader([&] { return surfcap::ProjectOntoCad(path, info, queries_m, face_hints); }, out,
                             error);
}

// The module's entry point (reader_modules.h).
extern "C" int surfcap_read_cad(const std::string& path, const surfcap::InputInfo& info,
                                const surfcap::CadMeshOptions& options, surfcap::SurfaceSamples& out,
                                std::string& error) {
  return surfcap::CallReader([&] { return surfcap::ReadCad(path, info, options); }, out, error);
}
