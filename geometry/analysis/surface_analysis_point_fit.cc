// Phase A, the per-point fit: the jet fit of one vertex on its neighbourhood or selected patch, with
// the checks that make it ok (conditioning, l3/l2, the one-sided fit at a sharp edge, the mesh check)
// and the refits closer in where a check fails; or its value read off a shared jet. Reads the Setup;
// writes the one point.

#include "geometry/analysis/surface_analysis_impl.h"

#include <algorithm>
#include <cmath>

namespace surfcap::analysis_internal {

// The point's Monge record, ok: from exactly these values FullFrame rebuilds the full one later.
void SetOkFrame(const Eigen::Vector3d& normal, const Eigen::Vector3d& d1, const Eigen::Vector3d& d2,
                double k1_per_m, double k2_per_m, SurfacePoint& point) {
  const SurfaceFrame full = SurfaceFrameFromMonge(point.frame.position_m, d1, d2, normal, k1_per_m, k2_per_m);
  MongeFrame& m = point.frame;
  m.normal = normal;
  m.d1 = full.d1;  // = the given d1, with k1 >= k2 already
  m.d2 = full.d2;
  m.k1_per_m = full.k1_per_m;
  m.k2_per_m = full.k2_per_m;
  m.mean_curvature_per_m = full.mean_curvature_per_m;
  m.gauss_curvature_per_m2 = full.gauss_curvature_per_m2;
  point.status = SurfaceStatus::kOk;
}

// The fit checked against the samples: on a mesh, against the faces around v on its sheet.
bool FitIsPlausible(const Setup& setup, int v, const Eigen::Vector3d& prior_normal, const JetFitResult& fit,
                    Scratch& s) {
  FitContext& c = s.context;
  const auto& positions = setup.samples.positions_m;
  c.position_m = positions[v];
  c.vertex_normal = prior_normal;
  c.face_normals.clear();
  c.mesh_neighbours_m.clear();
  c.neighbourhood_m = &s.points;
  c.noise_m = setup.mesh_noise_m;
  if (setup.sheets) {
    const MeshSheets& sheets = *setup.sheets;
    for (int k = sheets.vertex_face_offsets[v]; k < sheets.vertex_face_offsets[v + 1]; ++k) {
      if (!sheets.vertex_face_in_sector[k]) continue;
      const int f = sheets.vertex_faces[k];
      const auto& t = setup.samples.faces[f];
      c.face_normals.push_back(
          (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]]).normalized());
      for (int u : t) {
        if (u == v) continue;
        if (s.refit_radius_m > 0 && (positions[u] - positions[v]).norm() > s.refit_radius_m) continue;
        c.mesh_neighbours_m.push_back(positions[u]);
      }
    }
  }
  return CheckFitPlausibility(fit, c, FitPlausibilityOptions{}) == FitDoubt::kNone;
}

namespace {

// Whether a sharp edge passes through or ends at mesh vertex v, or a face around it lies outside its
// sector (across a sharp edge at v).
bool IsOnSharpEdge(const Setup& setup, int v) {
  if (!setup.sheets) return false;
  const MeshSheets& sheets = *setup.sheets;
  if (sheets.vertex_on_crease[v]) return true;
  for (int k = sheets.vertex_face_offsets[v]; k < sheets.vertex_face_offsets[v + 1]; ++k) {
    if (sheets.face_sheet[sheets.vertex_faces[k]] >= 0 && !sheets.vertex_face_in_sector[k]) return true;
  }
  return false;
}

// On a mesh fitted on rings or selected patches, a patch is made of vertices whose normals are all
// within max_patch_normal_angle_deg (35) of the vertex's: a height function. Its l3/l2 may then exceed
// the smooth-patch limit on a strongly curved or a short face, and the fit still be right: a corner
// sphere of r 10 mm on a 12 mm refit patch, 0.14-0.19 (the fit within 1 % of the sphere's curvature);
// a chamfer cone R 37.5 -> 31.5 mm, 7 mm long, tessellated at 0.1 mm, 0.2 on its rings of two arcs.
// Not at a vertex on a sharp edge, whose patch lies on one side of it only (on a coarse real mesh the
// looser limit turned creases into mixtures of both sides).
constexpr double kHeightFunctionMaxPcaRatio = 0.25;

// Whether a fit's l3/l2 is too high for its patch (the sharp-edge test only where the limit matters).
bool PcaRatioTooHigh(const Setup& setup, int v, double pca_ratio) {
  if (pca_ratio <= setup.options.max_pca_ratio) return false;
  const bool height_function = setup.sheets && setup.radius_m <= 0 && !IsOnSharpEdge(setup, v);
  return !height_function || pca_ratio > kHeightFunctionMaxPcaRatio;
}

// A fit at a vertex on a sharp edge extrapolates: its patch lies on one side of the vertex. Where the
// fit's own residual (per degree of freedom, an estimate of the heights' error), propagated to H by
// the native fit's noise gain, gives a 2-sigma band wider than the accuracy claimed on CAD meshes
// (kOneSidedShareOfK of max |k| + kOneSidedFloorPerM), the patch does not determine H. WP2's STEP
// solid at 0.05 mm deflection (6 mm triangles on its top) had 21 ok vertices along the top's rim
// off by up to 4.7 1/m. A fit that dropped directions (a strip's) is not judged: the native fit has
// no noise gain for it, and a strip's straight edges are what the CAD tessellator meant; one that
// fell back to a lower degree is judged at that degree.
constexpr double kOneSidedShareOfK = 0.05;
constexpr double kOneSidedFloorPerM = 0.5;

bool OneSidedFitIsDetermined(const Setup& setup, int v, const std::vector<Eigen::Vector3d>& points,
                             const Eigen::Vector3d& orient, const JetFitResult& fit,
                             const SurfacePoint& point) {
  if (point.dropped_directions > 0 || !IsOnSharpEdge(setup, v)) return true;
  JetFitOptions options = setup.fit_options;
  options.fitter = JetFitter::kNative;
  options.jet_degree = point.fit_degree;  // a determined fit may have fallen back to a lower one
  const JetFitResult native = FitJetNative(points, orient, options);
  if (native.status != JetFitStatus::kOk || !(native.mean_curvature_noise_gain > 0)) return true;
  const double n = static_cast<double>(points.size()), coefficients = JetCoefficientCount(options.jet_degree);
  if (n < 2 * coefficients) return false;  // too few residuals to vouch for an extrapolation
  const double height_error_m = native.residual_rms_m * std::sqrt(n / std::max(1.0, n - coefficients));
  const double k_max = std::max(std::abs(fit.k1_per_m), std::abs(fit.k2_per_m));
  return 2 * height_error_m * native.mean_curvature_noise_gain <=
         kOneSidedShareOfK * k_max + kOneSidedFloorPerM;
}

// The jet fit on s.points and the point's record; the status says what failed.
void FitPoint(const Setup& setup, int v, const Eigen::Vector3d& prior_normal, Scratch& s,
              SurfacePoint& point) {
  const SurfaceAnalysisOptions& options = setup.options;
  const bool has_prior = prior_normal.squaredNorm() > 0;
  const Eigen::Vector3d orient = OrientTowards(setup, v, prior_normal);
  JetFitResult fit = FitJet(s.points, orient, setup.fit_options);
  point.fit_degree = static_cast<std::int8_t>(options.jet_degree);
  // Where the QR fit failed or may be rank deficient (a strip's neighbourhood may also have fewer
  // points than the jet's coefficients, and still determine it), the determined fit decides.
  if (fit.status != JetFitStatus::kOk || !(fit.condition <= setup.determined_above_condition)) {
    const DeterminedFit determined = FitJetDetermined(s.points, orient, setup.determined_options);
    fit = determined.fit;
    point.fit_degree = static_cast<std::int8_t>(determined.degree);
    point.dropped_directions = static_cast<std::int8_t>(determined.dropped_directions);
  }
  point.fit_condition = fit.condition;
  point.pca_ratio = fit.pca_ratio;
  point.residual_rms_m = static_cast<float>(fit.residual_rms_m);
  switch (fit.status) {
    case JetFitStatus::kTooFewNeighbours:
      point.status = SurfaceStatus::kTooFewNeighbours;
      return;
    case JetFitStatus::kIllConditioned:
      point.status = SurfaceStatus::kIllConditioned;
      return;
    case JetFitStatus::kNonFinite:
      point.status = SurfaceStatus::kNonFiniteInput;
      return;
    case JetFitStatus::kOk:
      break;
  }
  if (PcaRatioTooHigh(setup, v, fit.pca_ratio) ||
      !OneSidedFitIsDetermined(setup, v, s.points, orient, fit, point)) {
    point.status = SurfaceStatus::kIllConditioned;
    return;
  }
  if (options.selection == Selection::kApproachCone && !has_prior &&
      fit.normal.dot(setup.approach) < setup.cos_cone) {
    return;  // a cloud point whose fitted normal faces away
  }
  s.fitted_k_max = std::max(std::abs(fit.k1_per_m), std::abs(fit.k2_per_m));
  if (!FitIsPlausible(setup, v, prior_normal, fit, s)) {
    point.status = SurfaceStatus::kFitOffMesh;
    return;
  }
  SetOkFrame(fit.normal, fit.d1, fit.d2, fit.k1_per_m, fit.k2_per_m, point);
}

// A fit that disagreed with the mesh, once more on the points within the distance its curvature
// allows a height function (FitPlausibilityOptions::max_reach_in_radii radii), and checked against
// the mesh within that distance (the quadric claims nothing beyond): a vertex of a corner sphere
// whose rings ran out along a fillet's strip, 100 mm long, is fitted on the sphere alone.
void RefitCloser(const Setup& setup, int v, const Eigen::Vector3d& prior_normal, Scratch& s,
                 SurfacePoint& point) {
  if (!(s.fitted_k_max > 0)) return;
  const double radius = FitPlausibilityOptions{}.max_reach_in_radii / s.fitted_k_max;
  const Eigen::Vector3d centre = s.points[0];
  const size_t before = s.points.size();
  s.points.erase(std::remove_if(s.points.begin() + 1, s.points.end(),
                                [&](const Eigen::Vector3d& p) { return (p - centre).norm() > radius; }),
                 s.points.end());
  if (s.points.size() == before) return;
  point.status = SurfaceStatus::kNotSelected;  // FitPoint sets it
  point.neighbour_count = static_cast<int>(s.points.size());
  s.refit_radius_m = radius;
  FitPoint(setup, v, prior_normal, s, point);
  s.refit_radius_m = 0;
}

// The largest curvature the mesh shows at v: the angle between v's normal and each mesh neighbour's
// on its sheet, over their distance, 1/m (0 on a cloud).
double MeshCurvature(const Setup& setup, int v) {
  if (!setup.sheets) return 0;
  const MeshSheets& sheets = *setup.sheets;
  const auto& positions = setup.samples.positions_m;
  double k_max = 0;
  for (int k = sheets.vertex_face_offsets[v]; k < sheets.vertex_face_offsets[v + 1]; ++k) {
    if (!sheets.vertex_face_in_sector[k]) continue;
    for (int u : setup.samples.faces[sheets.vertex_faces[k]]) {
      const double d = (positions[u] - positions[v]).norm();
      if (u == v || !(d > 0) || sheets.vertex_sheet[u] != sheets.vertex_sheet[v]) continue;
      const double cos = std::clamp(sheets.vertex_normals[u].dot(sheets.vertex_normals[v]), -1.0, 1.0);
      k_max = std::max(k_max, std::acos(cos) / d);
    }
  }
  return k_max;
}

// The fit of vertex v on the vertices `ids` (v first). A fit off the mesh is tried once more closer,
// within the reach of the larger of its own curvature and the mesh's; so is one the patch did not
// determine, within the reach of the mesh's (a corner sphere's vertex whose rings ran out along a
// fillet's strips).
void FitOnPatch(const Setup& setup, int v, const Eigen::Vector3d& prior_normal, const std::vector<int>& ids,
                Scratch& s, SurfacePoint& point) {
  point.neighbour_count = static_cast<int>(ids.size());
  const auto t_fit = Clock::now();
  s.points.clear();
  for (int id : ids) s.points.push_back(setup.samples.positions_m[id]);
  FitPoint(setup, v, prior_normal, s, point);
  if (point.status == SurfaceStatus::kIllConditioned && setup.sheets) {
    s.fitted_k_max = MeshCurvature(setup, v);
    RefitCloser(setup, v, prior_normal, s, point);
  } else if (point.status == SurfaceStatus::kFitOffMesh) {
    // The fit's own curvature may be too low to bound the patch (a corner sphere's vertex fitted
    // with a fillet's strip: |k| 5 1/m instead of 100); the mesh's shows it.
    s.fitted_k_max = std::max(s.fitted_k_max, MeshCurvature(setup, v));
    RefitCloser(setup, v, prior_normal, s, point);
  }
  s.fit_s += Since(t_fit);
}

}  // namespace

// CAD input with cad_faces: whether v's face is analysed.
bool IsWantedFace(const Setup& setup, int v) {
  const int face = setup.samples.cad_face[v];
  return face >= 0 && face < static_cast<int>(setup.face_wanted.size()) && setup.face_wanted[face];
}

namespace {

// Vertex v's record read off its site's jet, when the jet is usable there and passes the checks a
// fit of v's own would (else false, and `point` untouched).
bool PointFromSharedJet(const Setup& setup, int v, const Eigen::Vector3d& prior_normal,
                        const SharedJet& shared, Scratch& s, SurfacePoint& point) {
  if (!shared.usable) return false;
  const auto t_fit = Clock::now();
  const Eigen::Vector3d& p = setup.samples.positions_m[v];
  const bool has_prior = prior_normal.squaredNorm() > 0;
  const JetFitResult fit = EvaluateJet(shared.jet, p, OrientTowards(setup, v, prior_normal));
  const double k_max = std::max(std::abs(fit.k1_per_m), std::abs(fit.k2_per_m));
  const double reach = (shared.radius_m + (p - shared.jet.origin_m).norm()) * k_max;
  s.points.clear();  // the patch's reach is checked here, from its radius
  bool ok =
      fit.normal.allFinite() && std::isfinite(k_max) && reach <= FitPlausibilityOptions{}.max_reach_in_radii;
  if (ok && setup.options.selection == Selection::kApproachCone && !has_prior) {
    ok = fit.normal.dot(setup.approach) >= setup.cos_cone;
  }
  ok = ok && FitIsPlausible(setup, v, prior_normal, fit, s);
  if (ok) {
    point.fit_condition = fit.condition;
    point.pca_ratio = fit.pca_ratio;
    point.residual_rms_m = static_cast<float>(fit.residual_rms_m);
    point.neighbour_count = shared.point_count;
    point.fit_degree = static_cast<std::int8_t>(setup.options.jet_degree);
    point.patch_radius_m = static_cast<float>(shared.radius_m);
    SetOkFrame(fit.normal, fit.d1, fit.d2, fit.k1_per_m, fit.k2_per_m, point);
  }
  s.fit_s += Since(t_fit);
  return ok;
}

}  // namespace

// Whether vertex v is fitted: finite, on an analysed face and sheet, facing the approach cone where
// its normal is known before the fit (else it stays kNotSelected or kNonFiniteInput).
bool IsFitted(const Setup& setup, int v) {
  if (setup.finite_slot[v] < 0 || setup.use_exact) return false;
  if (!setup.face_wanted.empty() && !IsWantedFace(setup, v)) return false;
  if (setup.sheets && setup.sheets->vertex_sheet[v] < 0) return false;  // isolated vertex
  const Eigen::Vector3d prior_normal = PriorNormal(setup, v);
  return !(setup.options.selection == Selection::kApproachCone && prior_normal.squaredNorm() > 0 &&
           prior_normal.dot(setup.approach) < setup.cos_cone);
}

namespace {

// The neighbourhood and fit of a fitted vertex v, checked on its one-ring where that is coarse.
void FitVertex(const Setup& setup, int v, Scratch& s, SurfacePoint& point) {
  const Eigen::Vector3d prior_normal = PriorNormal(setup, v);
  const double selected_radius = setup.select_scale ? setup.patch_radius_m[v] : 0.0;
  if (selected_radius > 0 && setup.vertex_jet[v] >= 0 &&
      PointFromSharedJet(setup, v, prior_normal, setup.shared_jets[setup.vertex_jet[v]], s, point)) {
    CheckOnCoarseRing(setup, v, s, point);
    return;
  }
  if (selected_radius > 0) {
    FitOnPatch(setup, v, prior_normal,
               PatchAtRadius(setup, v, selected_radius, setup.options.scale.points_per_fit, s), s, point);
    if (point.status == SurfaceStatus::kOk) {
      point.patch_radius_m = static_cast<float>(selected_radius);
      CheckOnCoarseRing(setup, v, s, point);
      return;
    }
    const Eigen::Vector3d position = point.frame.position_m;
    point = SurfacePoint{};  // the base neighbourhood instead
    point.frame.position_m = position;
  }
  FitOnPatch(setup, v, prior_normal, Neighbourhood(setup, v, s), s, point);
  if ((point.status == SurfaceStatus::kFitOffMesh || point.status == SurfaceStatus::kIllConditioned) &&
      IsOnSharpEdge(setup, v)) {
    point.status = SurfaceStatus::kCrease;
  }
  CheckOnCoarseRing(setup, v, s, point);
}

}  // namespace

// Selection, neighbourhood and fit at vertex v (times added to s), then a recognised primitive's
// exact values where they are the better of the two.
void AnalysePoint(const Setup& setup, int v, Scratch& s, SurfacePoint& point) {
  if (point.status == SurfaceStatus::kNonFiniteInput) return;
  if (setup.use_exact) {
    if (setup.face_wanted.empty() || IsWantedFace(setup, v)) ExactPoint(setup, v, point);
    return;
  }
  if (!IsFitted(setup, v)) return;
  FitVertex(setup, v, s, point);
  TakePrimitive(setup, v, s, point);
}

}  // namespace surfcap::analysis_internal
