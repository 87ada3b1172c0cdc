// Phase A, coarse tessellations: where a vertex's one-ring chords span a large angle of its
// curvature (a CAD system's default export: 14-30 deg per facet), its jet (degree 4 on rings of >= 32
// points, reaching +-40 deg and often onto the next face) is checked against the one-ring's
// osculating chords (geometry/fit/chord_curvature.h), which are exact on the circles of the surface
// however long. They agree: the jet stands, unless the chords fit one Euler form almost exactly (a
// primitive's UV grid), where the chords' values are taken. They disagree and the chords fit one Euler
// form: the chords' curvatures replace the jet's (occt-misc's linkrods at 0.05 mm, 28.6 deg: a fillet
// of r 0.125 mm, H -3,700 1/m by the jet where the face has -4,373). They disagree and the chords do
// not fit one form (the ring straddles a fillet's tangent line, or the mesh is noisy): the jet stands
// if its principal curvatures lie within the chords' range, else coarse_mesh. Fine meshes never get
// here (their chords span < 0.2 rad): the reference workpieces' outputs are bit-identical. Before all
// this, a vertex whose faces around it are one plane takes the plane's values where the jet bends
// beyond what the plane allows (TakeFlatRing: planes tessellated by their boundary, whose big facets
// carry the rings across a kink onto the next plane).

#include <algorithm>
#include <cmath>

#include "geometry/analysis/surface_analysis_impl.h"
#include "geometry/fit/chord_curvature.h"
#include "geometry/fit/two_lines.h"

namespace surfcap::analysis_internal {
namespace {

// A vertex's ring is coarse when its longest chord spans this angle of its largest curvature. At 0.2
// rad, rings at the usual angular deflection (0.2 rad) escaped the check where the jet read the face
// flatter than it is (occt-misc's bearing.iges at 0.01 mm / 0.2 rad: H -131,690 where the face has
// -164,014 1/m). From 0.1 rad, over 11 occt-misc parts in 9 exports each: wrong-but-ok 35,654 -> 30,931
// vertices, right ones 1,237,897 -> 1,236,438 (tests/cad/README.md); WP2's STEP top (6 mm triangles on
// a B-spline) 149 more vertices coarse_mesh, its 5 mm grid 17; the 1 and 2 mm grids byte-identical.
constexpr double kCoarseChordRad = 0.1;
// The jet and the chords agree within this share of the larger |k| + the floor (1/m).
constexpr double kAgreeShareOfK = 0.02, kAgreeFloorPerM = 0.2;
// The chords fit one Euler form when their RMS scatter about it is within this share + floor (1/m).
constexpr double kFormShareOfK = 0.03, kFormFloorPerM = 0.3;
// ... and fit it as a circle's chords do, to within this share + floor (1/m): the chords' estimate.
constexpr double kExactFormShareOfK = 0.002, kExactFormFloorPerM = 0.02;
// ... on rings coarser than this (rad): on WP2's 2 mm grid the one vertex at its peak curvature whose
// diagonal spans 0.2 rad keeps its jet (H 0.1 1/m off; the chords' 0.55).
constexpr double kExactFormChordRad = 0.25;
// A chord's curvature beyond the jet's principal ones by this share of the larger |k| + the agreement
// floor contradicts the jet (Euler's theorem). The chords' own error is a few % on a coarse CAD ring
// (tests/geometry/fit/chord_curvature_test.cc); CrankArm's r 6.5 mm B-spline fillets at 0.05 mm have
// chords of 134-150 1/m where the jet reads k1 85-120 and the face has 154.
constexpr double kEulerShareOfK = 0.05;
// The error of a coarse ring's jet normal allowed for in the chords' curvatures (rad): 0.57 deg.
constexpr double kNormalErrorRad = 0.01;

double LargerMagnitude(double a, double b) { return std::max(std::abs(a), std::abs(b)); }

// The chord from the vertex to `p`: its curvature 2 (n . d) / |d|^2 about the jet's normal, and its
// length (0 for a neighbour at the vertex itself).
struct Chord {
  double k_per_m = 0, length_m = 0;
};
Chord ChordTo(const MongeFrame& m, const Eigen::Vector3d& p) {
  const Eigen::Vector3d d = p - m.position_m;
  const double length = d.norm();
  if (!(length > 0)) return {};
  return {2 * m.normal.dot(d) / (length * length), length};
}

// How much of a chord's curvature the mesh's noise in the heights can make, 2 (3 sigma) / |d|^2 (a scan's
// mesh: 0.01 mm of noise at 1 mm is 60 1/m), besides the normal's error, 2 eps / |d|. Only for whether a
// ring is coarse: on a coarse CAD export the "noise" is the jets' truncation, and widening the checks by
// it let wrong jets stand (occt-misc's Top.brep: 7,743 -> 13,103 wrong-but-ok over its 9 exports).
double ChordNoise(const Chord& c, double noise_m) {
  return 2 * kNormalErrorRad / c.length_m + 6 * noise_m / (c.length_m * c.length_m);
}

// Euler: every normal curvature lies between k2 and k1. Whether a chord's curvature 2 (n . d) / |d|^2
// lies beyond the jet's by more than its own error: `tolerance_per_m` (its truncation on a coarse CAD
// ring) plus what the normal's error does to it, 2 eps / |d| (a sliver's 0.02 mm chord reads
// -1,100 1/m on a face of -86).
bool ChordsBeyondJet(const MongeFrame& m, const std::vector<Eigen::Vector3d>& ring_m,
                     double tolerance_per_m) {
  for (const Eigen::Vector3d& p : ring_m) {
    const Chord c = ChordTo(m, p);
    if (c.length_m == 0) continue;
    const double slack = tolerance_per_m + 2 * kNormalErrorRad / c.length_m;
    if (c.k_per_m > m.k1_per_m + slack || c.k_per_m < m.k2_per_m - slack) return true;
  }
  return false;
}

// How far the flat region around a vertex is gathered: face rings on its sheet, and vertices.
constexpr int kFlatRings = 3, kFlatMaxVertices = 64;

// The vertices of the faces reached from v's sector through faces on its sheet whose corners all lie
// within tolerance_m of the plane through p with normal n (up to kFlatRings rings), v excluded.
std::vector<int> FlatRegion(const Setup& setup, int v, const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                            double tolerance_m) {
  const MeshSheets& sheets = *setup.sheets;
  const auto& positions = setup.samples.positions_m;
  const int sheet = sheets.vertex_sheet[v];
  std::vector<int> region, front{v};
  auto seen = [&region, v](int w) {
    return w == v || std::find(region.begin(), region.end(), w) != region.end();
  };
  for (int ring = 0; ring < kFlatRings && !front.empty(); ++ring) {
    std::vector<int> next;
    for (int u : front) {
      for (int k = sheets.vertex_face_offsets[u]; k < sheets.vertex_face_offsets[u + 1]; ++k) {
        const int f = sheets.vertex_faces[k];
        if (sheets.face_sheet[f] != sheet || (u == v && !sheets.vertex_face_in_sector[k])) continue;
        const auto& corners = setup.samples.faces[f];
        if (!std::all_of(corners.begin(), corners.end(),
                         [&](int w) { return std::abs(n.dot(positions[w] - p)) <= tolerance_m; }))
          continue;
        for (int w : corners) {
          if (seen(w)) continue;
          region.push_back(w);
          next.push_back(w);
          if (static_cast<int>(region.size()) >= kFlatMaxVertices) return region;
        }
      }
    }
    front.swap(next);
  }
  return region;
}

// A vertex of a plane: the faces around it lie in one plane through it to the coordinates' rounding
// (the vertices of a CAD export lie on its surface, which a curved face would put k |d|^2 / 2 off
// the plane), and their corners do not lie on two lines (a strip of a faceted cylinder or cone is
// flat too). A CAD system tessellates a plane by its boundary alone, so the region is gathered over
// a few rings of its faces. The normal curvature along each chord d from v is then 2 h / |d|^2 = 0
// within 2 tol / |d|^2. Where the jet bends along a chord beyond that (and the agreement band), it
// reached past the plane: across a kink to the next plane (CrankArm's flats at 0.1 mm, 1.7 deg apart,
// whose big facets carry the rings 80 mm along: H 1-7 1/m where the face has 0) or over a crease's
// far side. The plane's values replace the jet's (where the chords' directions determine the Euler
// form); true if they did.
bool TakeFlatRing(const Setup& setup, int v, SurfacePoint& point,
                  const std::vector<Eigen::Vector3d>& ring_m) {
  const MongeFrame& m = point.frame;
  const double agree = kAgreeShareOfK * LargerMagnitude(m.k1_per_m, m.k2_per_m) + kAgreeFloorPerM;
  if (LargerMagnitude(m.k1_per_m, m.k2_per_m) <= agree) return false;  // (a fine plane's jets: no search)
  const Eigen::Vector3d& n = setup.sheets->vertex_normals[v];
  const Eigen::Vector3d& p = setup.samples.positions_m[v];
  const double tolerance_m = setup.primitive_tolerance_m;
  for (const Eigen::Vector3d& q : ring_m) {
    if (!(std::abs(n.dot(q - p)) <= tolerance_m)) return false;  // (a curved surface's: the first chord)
  }
  std::vector<Eigen::Vector3d> flat;
  for (int w : FlatRegion(setup, v, p, n, tolerance_m)) flat.push_back(setup.samples.positions_m[w]);
  bool bends_beyond = false;
  for (const Eigen::Vector3d& q : flat) {
    const Eigen::Vector3d d = q - p;
    const Eigen::Vector3d t = d - d.dot(m.normal) * m.normal;
    const double length2 = d.squaredNorm(), t2 = t.squaredNorm();
    if (!(length2 > 0) || !(t2 > 0)) continue;
    const double c = t.dot(m.d1), s = t.dot(m.d2);
    const double jet_k = (m.k1_per_m * c * c + m.k2_per_m * s * s) / t2;
    bends_beyond |= std::abs(jet_k - 2 * n.dot(d) / length2) > 2 * tolerance_m / length2 + agree;
  }
  if (!bends_beyond || OnTwoLines(p, flat, tolerance_m)) return false;
  const ChordCurvature plane = FitChordCurvature(p, n, flat);
  if (!plane.determined) return false;
  SetOkFrame(n, plane.d1, plane.d2, 0, 0, point);  // (the chords' own fit has the rounding's scatter)
  return true;
}

}  // namespace

double RingOf(const Setup& setup, int v, Scratch& s) {
  s.ring_ids.clear();
  s.ring_points.clear();
  const MeshSheets& sheets = *setup.sheets;
  const auto& positions = setup.samples.positions_m;
  double longest = 0;
  for (int k = sheets.vertex_face_offsets[v]; k < sheets.vertex_face_offsets[v + 1]; ++k) {
    if (!sheets.vertex_face_in_sector[k]) continue;
    for (int u : setup.samples.faces[sheets.vertex_faces[k]]) {
      if (u == v || std::find(s.ring_ids.begin(), s.ring_ids.end(), u) != s.ring_ids.end()) continue;
      s.ring_ids.push_back(u);
      s.ring_points.push_back(positions[u]);
      longest = std::max(longest, (positions[u] - positions[v]).norm());
    }
  }
  return longest;
}

void CheckOnCoarseRing(const Setup& setup, int v, Scratch& s, SurfacePoint& point) {
  if (!setup.sheets || point.status != SurfaceStatus::kOk) return;
  MongeFrame& m = point.frame;
  const double longest = RingOf(setup, v, s);
  if (TakeFlatRing(setup, v, point, s.ring_points)) return;
  // Coarse by the jet's curvature or by the chords' own (less what the normal's error and the mesh's
  // noise can make of them): a jet that reaches past a fillet's tangent lines reads it flatter than it is
  // (CrankArm's r 6.5 mm B-spline fillets at 0.05 mm: H 33-67 1/m by the jet where the face has 77, chords of
  // 0.25 rad that the jet's k put at 0.16).
  double chord_k = 0;
  for (const Eigen::Vector3d& p : s.ring_points) {
    const Chord c = ChordTo(m, p);
    if (c.length_m > 0) chord_k = std::max(chord_k, std::abs(c.k_per_m) - ChordNoise(c, setup.mesh_noise_m));
  }
  if (longest * std::max(LargerMagnitude(m.k1_per_m, m.k2_per_m), chord_k) < kCoarseChordRad) return;
  const ChordCurvature ring = FitChordCurvature(m.position_m, m.normal, s.ring_points);
  const double k_scale =
      std::max(LargerMagnitude(m.k1_per_m, m.k2_per_m), LargerMagnitude(ring.k1_per_m, ring.k2_per_m));
  const double agree = kAgreeShareOfK * k_scale + kAgreeFloorPerM;
  const bool chords_beyond_jet =
      ChordsBeyondJet(m, s.ring_points, kEulerShareOfK * k_scale + kAgreeFloorPerM);
  if (!ring.determined) {
    // Nothing to check against but the chords' range: a strip's full-degree fit stands (its rulings
    // are what the tessellator means) unless a chord bends more than it, a fit that fell back to a
    // lower degree on a coarse ring does not (Pump_Nut's r 1 mm fillets at 0.1 mm: degree 2-3 on 7-10
    // points, H 13 % off).
    if (point.fit_degree < setup.options.jet_degree || chords_beyond_jet)
      point.status = SurfaceStatus::kCoarseMesh;
    return;
  }
  if (std::abs(ring.k1_per_m - m.k1_per_m) <= agree && std::abs(ring.k2_per_m - m.k2_per_m) <= agree) {
    // Both stand; where the chords fit one form to a tenth of the agreement band they are the better
    // of the two (exact on a sphere's or a cylinder's grid; the jet spans +-40 deg): on the 24-segment
    // UV grids of tests/cad the median |H error| goes from 0.0056 to 0.0010 of 1/r on the torus, from
    // 0.0013 to 1e-8 on the cylinder, from 0.0015 to 0.0004 on the sphere, no vertex judged otherwise.
    if (longest * k_scale >= kExactFormChordRad &&
        ring.residual_per_m <= kExactFormShareOfK * k_scale + kExactFormFloorPerM)
      SetOkFrame(m.normal, ring.d1, ring.d2, ring.k1_per_m, ring.k2_per_m, point);
    return;
  }
  if (ring.residual_per_m > kFormShareOfK * k_scale + kFormFloorPerM) {
    // No single form (a ring across a fillet's tangent line): the jet stands where its curvatures lie
    // within the chords' (a junction's value lies between its faces').
    const double lo = ring.min_chord_k_per_m - agree, hi = ring.max_chord_k_per_m + agree;
    if (m.k2_per_m < lo || m.k1_per_m > hi || chords_beyond_jet) point.status = SurfaceStatus::kCoarseMesh;
    return;
  }
  SetOkFrame(m.normal, ring.d1, ring.d2, ring.k1_per_m, ring.k2_per_m, point);
}

}  // namespace surfcap::analysis_internal
