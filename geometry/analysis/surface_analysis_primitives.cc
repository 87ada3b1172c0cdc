// Phase A, recognised primitives: a CAD export is mostly planes, cylinders, cones, spheres and tori,
// and its vertices lie on them to the coordinates' rounding. Where a mesh's facets span a large angle
// of the curvature (a CAD system's default export), those vertices go to CGAL's RANSAC
// (geometry/fit/primitive_detection.h); a vertex whose own faces lie on a primitive found there takes
// the primitive's exact frame instead of a fit, however coarse the facets. Checked against the mesh
// like any fit: the vertex and one or more of its sector's faces (every corner) within the tolerance,
// the primitive's normal within 20 deg of the faces'; of several, the one most of its faces lie on. A
// vertex on a fillet's tangent line takes the fillet's or the next face's values, both limits of the
// surface's there. On a fine mesh or a freeform surface nothing is found or nothing passes, and the
// jets stand.

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "geometry/analysis/surface_analysis_impl.h"
#include "geometry/fit/chord_curvature.h"
#include "geometry/fit/primitive_detection.h"

namespace surfcap::analysis_internal {
namespace {

// A vertex goes to the detection when one of its sector's faces turns this far from its normal (rad):
// 48 segments per turn turn by 7.5 deg, WP2's 1 mm grid by less than 3.
constexpr double kCoarseFaceTurnRad = 0.05;
// The primitive's normal at the vertex against the vertex's (its sector's faces').
constexpr double kMaxNormalAngleDeg = 20;
// A primitive's normal at a vertex inside its patch agrees with the mesh's within this angle + share
// of the angle the vertex's faces turn by.
constexpr double kNormalAgreementRad = 0.5 * M_PI / 180, kNormalAgreementShare = 0.3;
// The fit's ring is coarse where its longest chord spans this angle of the curvature (as in
// surface_analysis_coarse.cc); the fit and the primitive agree within this share of max|k| + floor.
constexpr double kCoarseChordRad = 0.2, kAgreeShareOfK = 0.05, kAgreeFloorPerM = 0.5;
// The fewest vertices a primitive must hold.
constexpr int kMinPrimitivePoints = 12;
// A primitive holds at least this many vertices whose every sector face lies on it.
constexpr int kMinInteriorVertices = 3;
// The detection runs where at least this share of the sampled coarse vertices have smooth one-rings.
constexpr double kMinSmoothRingShare = 0.5;
constexpr int kSmoothRingSamples = 512;
// A sheet with this many of them has a detection of its own.
constexpr int kOwnDetectionPoints = 64;
// The detection takes the fitted vertices within this many rings of a coarse one.
constexpr int kBandRings = 2;

Eigen::Vector3d FaceNormal(const SurfaceSamples& mesh, int f) {
  const auto& c = mesh.faces[f];
  const auto& p = mesh.positions_m;
  return (p[c[1]] - p[c[0]]).cross(p[c[2]] - p[c[0]]).normalized();
}

// Whether one of v's sector faces turns more than kCoarseFaceTurnRad from v's normal.
bool IsCoarseVertex(const Setup& setup, int v) {
  const MeshSheets& sheets = *setup.sheets;
  const double cos_turn = std::cos(kCoarseFaceTurnRad);
  const Eigen::Vector3d& n = sheets.vertex_normals[v];
  for (int k = sheets.vertex_face_offsets[v]; k < sheets.vertex_face_offsets[v + 1]; ++k) {
    if (sheets.vertex_face_in_sector[k] &&
        FaceNormal(setup.samples, sheets.vertex_faces[k]).dot(n) < cos_turn)
      return true;
  }
  return false;
}

// Whether the primitive's normal at v agrees with the mesh's there (the angle-weighted normal of its
// sector): within 0.5 deg + 30 % of the angle its faces turn by. A primitive that only passes through
// the vertices (a torus through the two rims of a flat annulus, tilted 6 deg from it) does not.
bool NormalAgrees(const Setup& setup, int v, const Primitive& q) {
  const MeshSheets& sheets = *setup.sheets;
  const Eigen::Vector3d& n = sheets.vertex_normals[v];
  double turn = 0;
  for (int k = sheets.vertex_face_offsets[v]; k < sheets.vertex_face_offsets[v + 1]; ++k) {
    if (!sheets.vertex_face_in_sector[k]) continue;
    const double c = std::clamp(FaceNormal(setup.samples, sheets.vertex_faces[k]).dot(n), -1.0, 1.0);
    turn = std::max(turn, std::acos(c));
  }
  const PrimitiveFrame f = PrimitiveFrameAt(q, setup.samples.positions_m[v], n);
  return f.defined && f.normal.dot(n) >= std::cos(kNormalAgreementRad + kNormalAgreementShare * turn);
}

// Whether every corner of face f lies on the primitive.
bool FaceOnPrimitive(const Setup& setup, int f, const Primitive& q) {
  for (int u : setup.samples.faces[f]) {
    if (!(DistanceToPrimitive(q, setup.samples.positions_m[u]) <= setup.primitive_tolerance_m)) return false;
  }
  return true;
}

// How many of v's sector faces lie on primitive `index`, and how many faces the sector has.
int SectorFacesOn(const Setup& setup, int v, int index, int& sector_faces) {
  const MeshSheets& sheets = *setup.sheets;
  int on = 0;
  sector_faces = 0;
  for (int k = sheets.vertex_face_offsets[v]; k < sheets.vertex_face_offsets[v + 1]; ++k) {
    if (!sheets.vertex_face_in_sector[k]) continue;
    ++sector_faces;
    on += FaceOnPrimitive(setup, sheets.vertex_faces[k], setup.primitives[index]);
  }
  return on;
}

// The primitives holding v or a vertex of its sector's faces (sorted, unique), into `ids`.
void CandidatePrimitives(const Setup& setup, int v, std::vector<int>& ids) {
  const MeshSheets& sheets = *setup.sheets;
  ids.clear();
  for (int k = sheets.vertex_face_offsets[v]; k < sheets.vertex_face_offsets[v + 1]; ++k) {
    if (!sheets.vertex_face_in_sector[k]) continue;
    for (int u : setup.samples.faces[sheets.vertex_faces[k]]) {
      if (setup.vertex_primitive[u] >= 0) ids.push_back(setup.vertex_primitive[u]);
    }
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
}

// The plane `q` is replaced by where its points and every face lying on it are coplanar: the rim of
// a flat face is on many spheres and tori (a sphere of R 1.6 m through a flat face's rim: H 0.6 1/m).
void FlattenIfPlanar(const Setup& setup, const DetectedPrimitive& d, const std::vector<int>& vertices,
                     Primitive& q) {
  if (q.kind == PrimitiveKind::kPlane) return;
  std::vector<Eigen::Vector3d> held;
  for (int i : d.points) held.push_back(setup.samples.positions_m[vertices[i]]);
  const Primitive plane = PlaneThrough(held);
  const MeshSheets& sheets = *setup.sheets;
  for (int i : d.points) {
    const int v = vertices[i];
    for (int k = sheets.vertex_face_offsets[v]; k < sheets.vertex_face_offsets[v + 1]; ++k) {
      const int f = sheets.vertex_faces[k];
      if (FaceOnPrimitive(setup, f, q) && !FaceOnPrimitive(setup, f, plane)) return;
    }
    if (!(DistanceToPrimitive(plane, setup.samples.positions_m[v]) <= setup.primitive_tolerance_m)) return;
  }
  q = plane;
}

// How many of the vertices primitive `index` holds lie inside a patch of it: every face of their
// sector on it, its normal agreeing with the mesh's there. A primitive that holds points but no patch
// (a torus through the two rims of a flat annulus, a cylinder through a crease's line) has none.
int InteriorVertices(const Setup& setup, const DetectedPrimitive& d, const std::vector<int>& vertices,
                     int index) {
  int interior = 0, sector_faces = 0;
  for (int i : d.points) {
    const int v = vertices[i];
    interior += SectorFacesOn(setup, v, index, sector_faces) == sector_faces && sector_faces > 0 &&
                NormalAgrees(setup, v, setup.primitives[index]);
  }
  return interior;
}

// The share of up to kSmoothRingSamples of the vertices (evenly spread in their order) whose one-ring
// chords fit one Euler form (geometry/fit/chord_curvature.h) within 10 % of its largest |k| + 0.3 1/m.
// On a CAD export's vertices, which lie on its smooth faces, most do (56-100 % over every judged part
// and grid of tests/cad); on a scan's mesh, whose noise is curvature of noise / spacing^2 along each
// chord, fewer (42 % on WP2's 1 mm grid with 0.02 mm of noise), and no primitive is there to find:
// RANSAC would only spend its time (0.4 s on that 63k-vertex mesh, whose analysis takes 0.08 s).
double SmoothRingShare(const Setup& setup, const std::vector<int>& vertices) {
  const size_t step = std::max<size_t>(1, vertices.size() / kSmoothRingSamples);
  int tried = 0, smooth = 0;
  Scratch s;
  for (size_t i = 0; i < vertices.size(); i += step) {
    const int v = vertices[i];
    RingOf(setup, v, s);
    const ChordCurvature c =
        FitChordCurvature(setup.samples.positions_m[v], setup.sheets->vertex_normals[v], s.ring_points);
    if (!c.determined) continue;
    ++tried;
    const double k_max = std::max(std::abs(c.k1_per_m), std::abs(c.k2_per_m));
    smooth += c.residual_per_m <= 0.1 * k_max + 0.3;
  }
  return tried > 0 ? static_cast<double>(smooth) / tried : 1.0;
}

// The fitted vertices within kBandRings rings of a coarse one (in input order): the coarse ones, and
// enough of the faces beside them (a plane next to a fillet) for their primitives to be found.
std::vector<int> DetectionVertices(const Setup& setup) {
  const int nv = setup.samples.VertexCount();
  const MeshSheets& sheets = *setup.sheets;
  std::vector<char> in(nv, 0);
  tbb::parallel_for(tbb::blocked_range<int>(0, nv, 4096), [&](const tbb::blocked_range<int>& r) {
    for (int v = r.begin(); v != r.end(); ++v) in[v] = IsFitted(setup, v) && IsCoarseVertex(setup, v);
  });
  std::vector<int> front;
  for (int v = 0; v < nv; ++v) {
    if (in[v]) front.push_back(v);
  }
  if (static_cast<int>(front.size()) < kMinPrimitivePoints) return {};
  for (int ring = 0; ring < kBandRings; ++ring) {
    std::vector<int> next;
    for (int v : front) {
      for (int k = sheets.vertex_face_offsets[v]; k < sheets.vertex_face_offsets[v + 1]; ++k) {
        for (int u : setup.samples.faces[sheets.vertex_faces[k]]) {
          if (in[u] || !IsFitted(setup, u)) continue;
          in[u] = 1;
          next.push_back(u);
        }
      }
    }
    front.swap(next);
  }
  std::vector<int> vertices;
  for (int v = 0; v < nv; ++v) {
    if (in[v]) vertices.push_back(v);
  }
  return vertices;
}

// Whether the primitive's frame at v is to replace the fit `point`: the fit failed; or v's ring is
// coarse for the larger curvature of the two (its longest chord spans >= 0.2 rad: the jet's
// truncation error, not the primitive's, is then the larger); or the two agree (5 % of max|k| +
// 0.5 1/m: the jet's error on fine rings of real parts reaches a few %; the primitive is exact). On a fine
// ring a primitive the jet disagrees with lies on the vertices only where they leave a direction undetermined
// (a B-spline's narrow strips taken for a cylinder: H 78 where the face has 90-114 1/m).
bool BetterThanFit(const Setup& setup, int v, const PrimitiveFrame& f, const SurfacePoint& point,
                   Scratch& s) {
  if (point.status != SurfaceStatus::kOk) return true;
  const MongeFrame& m = point.frame;
  const double k_scale =
      std::max({std::abs(m.k1_per_m), std::abs(m.k2_per_m), std::abs(f.k1_per_m), std::abs(f.k2_per_m)});
  if (RingOf(setup, v, s) * k_scale >= kCoarseChordRad) return true;  // the longest chord
  const double agree = kAgreeShareOfK * k_scale + kAgreeFloorPerM;
  return std::abs(f.k1_per_m - m.k1_per_m) <= agree && std::abs(f.k2_per_m - m.k2_per_m) <= agree;
}

// The shapes RANSAC finds among `vertices` (one sheet's), refined; into setup.primitives and
// setup.vertex_primitive those that pass the checks.
void KeepPrimitives(Setup& setup, const std::vector<int>& vertices) {
  std::vector<Eigen::Vector3d> points, normals;
  double longest_edge = 0;  // a shape's points are connected across the longest facet
  const MeshSheets& sheets = *setup.sheets;
  for (int v : vertices) {
    points.push_back(setup.samples.positions_m[v]);
    normals.push_back(sheets.vertex_normals[v]);
    for (int k = sheets.vertex_face_offsets[v]; k < sheets.vertex_face_offsets[v + 1]; ++k) {
      for (int u : setup.samples.faces[sheets.vertex_faces[k]])
        longest_edge = std::max(longest_edge, (setup.samples.positions_m[u] - points.back()).norm());
    }
  }
  PrimitiveDetectionOptions options;
  options.tolerance_m = setup.primitive_tolerance_m;
  options.min_points = kMinPrimitivePoints;
  options.cluster_m = 1.01 * longest_edge;
  std::vector<DetectedPrimitive> found;
  try {
    found = DetectPrimitives(points, normals, options);
  } catch (const std::exception&) {
    return;  // a CGAL precondition on a degenerate sample: the fits stand, as without recognition
  }
  for (const DetectedPrimitive& d : found) {
    if (!(d.rms_distance_m <= setup.primitive_tolerance_m)) continue;
    const int index = static_cast<int>(setup.primitives.size());
    setup.primitives.push_back(d.primitive);
    FlattenIfPlanar(setup, d, vertices, setup.primitives.back());
    if (InteriorVertices(setup, d, vertices, index) < kMinInteriorVertices) {
      setup.primitives.pop_back();  // its points lie on a curve of it, not on a patch
      continue;
    }
    for (int i : d.points) setup.vertex_primitive[vertices[i]] = index;
  }
}

}  // namespace

int DetectMeshPrimitives(Setup& setup) {
  if (!setup.sheets || setup.use_exact) return 0;
  const std::vector<int> all = DetectionVertices(setup);
  if (all.empty() || SmoothRingShare(setup, all) < kMinSmoothRingShare) return 0;
  setup.vertex_primitive.assign(setup.samples.VertexCount(), -1);
  // One detection per large mesh sheet (a sheet's shapes never span a crease; CGAL's RANSAC found
  // none of 100 tori of 1,024 vertices each given all of them at once), then one on every vertex
  // left (small sheets: a 12-segment grid's 30 deg facets make a sheet of each strip).
  std::map<int, std::vector<int>> by_sheet;
  for (int v : all) by_sheet[setup.sheets->vertex_sheet[v]].push_back(v);
  for (const auto& [sheet, vertices] : by_sheet) {
    if (static_cast<int>(vertices.size()) >= kOwnDetectionPoints) KeepPrimitives(setup, vertices);
  }
  std::vector<int> left;
  for (int v : all) {
    if (setup.vertex_primitive[v] < 0) left.push_back(v);
  }
  if (static_cast<int>(left.size()) >= kMinPrimitivePoints) KeepPrimitives(setup, left);
  return static_cast<int>(setup.primitives.size());
}

void TakePrimitive(const Setup& setup, int v, Scratch& s, SurfacePoint& point) {
  if (setup.primitives.empty()) return;
  CandidatePrimitives(setup, v, s.ring_ids);
  const Eigen::Vector3d& p = setup.samples.positions_m[v];
  const Eigen::Vector3d& normal = setup.sheets->vertex_normals[v];
  int best = -1, best_on = 0, sector_faces = 0;
  PrimitiveFrame best_frame;
  for (int index : s.ring_ids) {
    const PrimitiveFrame f = PrimitiveFrameAt(setup.primitives[index], p, normal);
    if (!f.defined || !(f.distance_m <= setup.primitive_tolerance_m)) continue;
    if (f.normal.dot(normal) < std::cos(kMaxNormalAngleDeg * M_PI / 180)) continue;
    const int on = SectorFacesOn(setup, v, index, sector_faces);
    if (on <= best_on) continue;
    best = index;
    best_on = on;
    best_frame = f;
  }
  if (best < 0 || !BetterThanFit(setup, v, best_frame, point, s)) return;  // (s.ring_ids reused)
  point = SurfacePoint{};
  point.frame.position_m = p;
  point.neighbour_count = best_on;
  point.fit_condition = 1;
  point.residual_rms_m = static_cast<float>(best_frame.distance_m);
  point.on_primitive = static_cast<std::int8_t>(1 + static_cast<int>(setup.primitives[best].kind));
  SetOkFrame(best_frame.normal, best_frame.d1, best_frame.d2, best_frame.k1_per_m, best_frame.k2_per_m,
             point);
}

}  // namespace surfcap::analysis_internal
