#include "geometry/surface_analysis.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <unordered_map>

#include "geometry/determined_jet_fit.h"
#include "geometry/fit_plausibility.h"
#include "geometry/mesh_sheets.h"
#include "geometry/name_table.h"
#include "geometry/native_jet_fit.h"
#include "geometry/point_neighbours.h"

namespace surfcap {

const char* SurfaceStatusName(SurfaceStatus s) {
  switch (s) {
    case SurfaceStatus::kOk:
      return "ok";
    case SurfaceStatus::kNotSelected:
      return "not_selected";
    case SurfaceStatus::kTooFewNeighbours:
      return "too_few_neighbours";
    case SurfaceStatus::kIllConditioned:
      return "ill_conditioned";
    case SurfaceStatus::kNonFiniteInput:
      return "non_finite_input";
    case SurfaceStatus::kFitOffMesh:
      return "fit_off_mesh";
    case SurfaceStatus::kCrease:
      return "crease";
  }
  return "unknown";
}

const char* SurfaceStatusMeaning(SurfaceStatus s) {
  switch (s) {
    case SurfaceStatus::kOk:
      return "normal and curvature fitted and checked against the mesh";
    case SurfaceStatus::kNotSelected:
      return "outside the analysed surface: the normal is outside the approach cone (--approach, --select)";
    case SurfaceStatus::kTooFewNeighbours:
      return "too few neighbours for the jet (an isolated point or a tiny sheet; try --neighbors)";
    case SurfaceStatus::kIllConditioned:
      return "the neighbourhood does not determine the surface (condition number or PCA ratio too high)";
    case SurfaceStatus::kNonFiniteInput:
      return "the point, or the fit's result, is not a finite number";
    case SurfaceStatus::kFitOffMesh:
      return "the fit disagrees with the mesh: normal outside the incident faces', or the patch beyond the "
             "fitted curvature radius";
    case SurfaceStatus::kCrease:
      return "on a sharp edge (faces meeting at more than --sharp-edge degrees) where the fit on one side's "
             "faces failed: a crease has no single normal or curvature (the faces on either side do)";
  }
  return "unknown";
}

void SurfaceAnalysisOptions::Check() const {
  auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  if (jet_degree < 2 || jet_degree > 4) fail("jet_degree must be 2, 3 or 4");
  if (neighbours < JetCoefficientCount(jet_degree)) {
    fail("neighbours must be at least " + std::to_string(JetCoefficientCount(jet_degree)) +
         " for a jet of degree " + std::to_string(jet_degree));
  }
  if (neighbours > 4096) fail("neighbours must be at most 4096");
  if (max_neighbours < neighbours) fail("max_neighbours must be at least neighbours");
  if (!(radius_m >= 0) || !std::isfinite(radius_m)) fail("radius must be >= 0");
  if (!(radius_in_spacings >= 0) || !std::isfinite(radius_in_spacings))
    fail("radius in spacings must be >= 0");
  if (max_radius_points < JetCoefficientCount(jet_degree) || max_radius_points > 4096) {
    fail("max_radius_points must be between the jet's coefficient count and 4096");
  }
  if (!(max_condition > 1)) fail("max_condition must exceed 1");
  if (!(max_pca_ratio > 0 && max_pca_ratio <= 1)) fail("max_pca_ratio must be in (0, 1]");
  if (!(cone_half_angle_deg > 0 && cone_half_angle_deg <= 180)) fail("cone half-angle must be in (0, 180]");
  if (!(approach.norm() > 0) || !approach.allFinite()) fail("approach must be a non-zero vector");
  if (!viewpoint_m.allFinite()) fail("viewpoint must be finite");
  if (!(sharp_edge_angle_deg > 0 && sharp_edge_angle_deg <= 180))
    fail("sharp-edge angle must be in (0, 180]");
  if (!(max_patch_normal_angle_deg > 0 && max_patch_normal_angle_deg <= 180))
    fail("the patch's normal angle must be in (0, 180]");
  if (threads < 0) fail("threads must be >= 0");
  scale.Check();
  if (!(pilot_cell_in_spacings > 0) || !std::isfinite(pilot_cell_in_spacings))
    fail("the pilots' cell must be > 0 spacings");
}

namespace {

const NameTable<Selection> kSelectionNames{{Selection::kApproachCone, "cone"}, {Selection::kAll, "all"}};
const NameTable<CurvatureSource> kCurvatureSourceNames{{CurvatureSource::kExact, "exact"},
                                                       {CurvatureSource::kJet, "jet"}};
const NameTable<SurfacePreset> kPresetNames{{SurfacePreset::kCad, "cad"}, {SurfacePreset::kScan, "scan"}};

}  // namespace

const char* SelectionName(Selection selection) { return kSelectionNames.Name(selection); }
Selection ParseSelection(const std::string& name) { return kSelectionNames.Parse(name); }
const char* CurvatureSourceName(CurvatureSource source) { return kCurvatureSourceNames.Name(source); }
CurvatureSource ParseCurvatureSource(const std::string& name) { return kCurvatureSourceNames.Parse(name); }
const char* SurfacePresetName(SurfacePreset preset) { return kPresetNames.Name(preset); }
SurfacePreset ParseSurfacePreset(const std::string& name) { return kPresetNames.Parse(name); }

SurfaceAnalysisOptions WithPreset(SurfacePreset preset, SurfaceAnalysisOptions base) {
  if (preset == SurfacePreset::kScan) return ScanPreset(base);
  base.jet_degree = 4;
  base.neighbours = 32;
  base.radius_m = 0;
  base.radius_in_spacings = 0;
  base.max_radius_points = 256;
  return base;
}

SurfaceAnalysisOptions ScanPreset(SurfaceAnalysisOptions base) {
  base.jet_degree = 2;
  base.neighbours = std::max(6, std::min(base.neighbours, 32));
  base.radius_m = 0;
  base.radius_in_spacings = 20;
  base.max_radius_points = 128;
  return base;
}

namespace {

struct Scratch {
  RingScratch ring;
  std::vector<Eigen::Vector3d> points;
  FitContext context;
  double fitted_k_max = 0;    // of the last fit, 1/m
  double refit_radius_m = 0;  // > 0 while RefitCloser refits on the points this close (see there)
  double neighbourhood_s = 0, fit_s = 0;
};

using Clock = std::chrono::steady_clock;
double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

SurfaceFrame FullFrame(const SurfacePoint& point) {
  const MongeFrame& m = point.frame;
  return SurfaceFrameFromMonge(m.position_m, m.d1, m.d2, m.normal, m.k1_per_m, m.k2_per_m);
}

namespace {

struct CellKey {
  long long x, y, z;
  int sheet;
  bool operator==(const CellKey& o) const { return x == o.x && y == o.y && z == o.z && sheet == o.sheet; }
};
struct CellKeyHash {
  size_t operator()(const CellKey& k) const {
    return std::hash<long long>()(k.x * 73856093LL ^ k.y * 19349663LL ^ k.z * 83492791LL ^
                                  k.sheet * 2654435761LL);
  }
};
CellKey CellOf(const Eigen::Vector3d& p, double cell_m, int sheet) {
  return {static_cast<long long>(std::floor(p.x() / cell_m)),
          static_cast<long long>(std::floor(p.y() / cell_m)),
          static_cast<long long>(std::floor(p.z() / cell_m)), sheet};
}

using CellMap = std::unordered_map<CellKey, int, CellKeyHash>;

// A subsample of the finite points for gathering large patches cheaply: the first vertex (in input
// order) of each (cube of `cell_m`, sheet). Level 0 holds every finite point.
struct PointLevel {
  double cell_m = 0;
  double area_per_point_m2 = 0;  // surface area per point: spacing^2 x (all points / this level's)
  std::vector<int> vertices;     // index slot -> vertex
  std::vector<Eigen::Vector3d> points;
  std::unique_ptr<PointIndex> owned;
  const PointIndex* index = nullptr;
};

// A jet fitted once on a selected patch and read off at every vertex of its site's cell.
struct SharedJet {
  JetPolynomial jet;
  double radius_m = 0;  // the patch's radius
  int point_count = 0;  // the patch's points
  bool usable = false;  // ok, and conditioned well enough not to need the determined fit
};

// What every point's analysis reads: the input, the options and the search structures.
struct Setup {
  Setup(const SurfaceSamples& s, const SurfaceAnalysisOptions& o) : samples(s), options(o) {}
  const SurfaceSamples& samples;
  const SurfaceAnalysisOptions& options;
  bool has_file_normals = false;
  Eigen::Vector3d approach;
  double cos_cone = 0;
  std::vector<int> finite_ids;  // cloud index -> vertex (non-finite points never enter a search
                                // structure: one NaN crashes CGAL's fit)
  std::vector<Eigen::Vector3d> finite_points;
  std::vector<int> finite_slot;  // vertex -> cloud index, -1 if not finite
  std::optional<MeshSheets> sheets;
  std::unique_ptr<PointIndex> index;  // built beside the fits when only rings are used
  double radius_m = 0;
  JetFitOptions fit_options;
  DeterminedFitOptions determined_options;
  double determined_above_condition = 0;  // QR fits above this condition are redone by FitJetDetermined
  double min_patch_normal_cos = -1;
  bool use_exact = false;              // CAD input with CurvatureSource::kExact
  std::vector<char> face_wanted;       // CAD input with cad_faces: per CAD face, whether it is analysed
  bool select_scale = false;           // options.select_scale, where it applies
  std::vector<PointLevel> levels;      // by increasing cell; levels[0] is every finite point
  std::vector<float> patch_radius_m;   // per vertex: the selected patch radius (0: the base neighbourhood)
  std::vector<SharedJet> shared_jets;  // one per site (below)
  std::vector<int> vertex_jet;         // per vertex: its site's shared jet, -1: none (fitted on its own)
  double mesh_noise_m = 0;             // MeshNoise: the heights' noise over the part
};

// The outward normal known before the fit: the mesh sheet's, the file's, or zero (none).
Eigen::Vector3d PriorNormal(const Setup& setup, int v) {
  if (setup.sheets) return setup.sheets->vertex_normals[v];
  const SurfaceSamples& samples = setup.samples;
  if (setup.has_file_normals && samples.normals[v].allFinite() && samples.normals[v].norm() > 0) {
    return samples.normals[v].normalized();
  }
  return Eigen::Vector3d::Zero();
}

// The side a fit at v is oriented towards: the known outward normal, else the viewpoint (clouds
// without normals, when given), else the approach direction.
Eigen::Vector3d OrientTowards(const Setup& setup, int v, const Eigen::Vector3d& prior_normal) {
  if (prior_normal.squaredNorm() > 0) return prior_normal;
  if (setup.options.use_viewpoint) return setup.options.viewpoint_m - setup.samples.positions_m[v];
  return setup.approach;
}

// The vertices the fit at v uses: within the radius, on the mesh rings, or the k nearest.
std::vector<int> Neighbourhood(const Setup& setup, int v, Scratch& s) {
  const auto t_start = Clock::now();
  const SurfaceAnalysisOptions& options = setup.options;
  const auto& sheets = setup.sheets;
  std::vector<int> ids;
  const int slot = setup.finite_slot[v];
  if (setup.radius_m > 0) {
    ids = setup.index->WithinRadius(slot, setup.radius_m, options.max_radius_points);
    for (int& id : ids) id = setup.finite_ids[id];
  } else if (sheets) {
    ids = MeshRingNeighbourhood(setup.samples, *sheets, v, options.neighbours, options.max_neighbours,
                                setup.min_patch_normal_cos, s.ring);
  } else {
    ids = setup.index->Nearest(slot, options.neighbours);
    for (int& id : ids) id = setup.finite_ids[id];
  }
  if (sheets && setup.radius_m > 0) {
    // Radius search on a mesh: keep only the vertex's own sheet (no wall leaks in).
    std::vector<int> kept{ids[0]};
    for (size_t i = 1; i < ids.size(); ++i) {
      if (sheets->vertex_sheet[ids[i]] == sheets->vertex_sheet[v]) kept.push_back(ids[i]);
    }
    ids.swap(kept);
  }
  s.neighbourhood_s += Since(t_start);
  return ids;
}

int SheetOf(const Setup& setup, int v) { return setup.sheets ? setup.sheets->vertex_sheet[v] : 0; }

// Whether vertex w may join v's patch: on v's sheet, its normal within the patch's angle of v's.
bool JoinsPatch(const Setup& setup, int v, int w) {
  if (!setup.sheets) return true;
  const MeshSheets& sheets = *setup.sheets;
  return sheets.vertex_sheet[w] == sheets.vertex_sheet[v] &&
         sheets.vertex_normals[w].dot(sheets.vertex_normals[v]) >= setup.min_patch_normal_cos;
}

// A patch of radius r is gathered on the coarsest level that still puts 1.25 times the points per
// fit on a disc of radius r (its area per point measured when it was built).
const PointLevel& LevelFor(const Setup& setup, double radius_m, int points) {
  const double wanted = 1.25 * points;
  const PointLevel* level = &setup.levels[0];
  for (const PointLevel& l : setup.levels) {
    if (M_PI * radius_m * radius_m >= wanted * l.area_per_point_m2) level = &l;
  }
  return *level;
}

// The vertices within radius_m of v that may join its patch, v first, evenly subsampled (every k-th
// in the search tree's order, which keeps neighbours together) to the scale selection's points per fit.
std::vector<int> PatchAtRadius(const Setup& setup, int v, double radius_m, int points, Scratch& s) {
  const auto t_start = Clock::now();
  const PointLevel* level = &LevelFor(setup, radius_m, points);
  std::vector<int>& found = s.ring.ring;  // (scratch: the ring's buffers are free here)
  found.clear();
  for (int slot : level->index->AllWithinRadius(setup.samples.positions_m[v], radius_m)) {
    const int w = level->vertices[slot];
    if (w != v && JoinsPatch(setup, v, w)) found.push_back(w);
  }
  const size_t keep = std::min<size_t>(found.size(), points - 1);
  std::vector<int> ids{v};
  for (size_t j = 0; j < keep; ++j) ids.push_back(found[j * found.size() / keep]);
  s.neighbourhood_s += Since(t_start);
  return ids;
}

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

// The record of vertex v from the CAD surface's exact values (a vertex where the surface has no
// normal or curvature is kNonFiniteInput).
void ExactPoint(const Setup& setup, int v, SurfacePoint& point) {
  const ExactCurvature& e = setup.samples.exact[v];
  if (!e.defined) {
    point.status = SurfaceStatus::kNonFiniteInput;
    return;
  }
  if (setup.options.selection == Selection::kApproachCone && e.normal.dot(setup.approach) < setup.cos_cone)
    return;
  SetOkFrame(e.normal, e.d1, e.d2, e.k1_per_m, e.k2_per_m, point);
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

// Selection, neighbourhood and fit at vertex v (times added to s).
// CAD input with cad_faces: whether v's face is analysed.
bool IsWantedFace(const Setup& setup, int v) {
  const int face = setup.samples.cad_face[v];
  return face >= 0 && face < static_cast<int>(setup.face_wanted.size()) && setup.face_wanted[face];
}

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

void AnalysePoint(const Setup& setup, int v, Scratch& s, SurfacePoint& point) {
  if (point.status == SurfaceStatus::kNonFiniteInput) return;
  if (setup.use_exact) {
    if (setup.face_wanted.empty() || IsWantedFace(setup, v)) ExactPoint(setup, v, point);
    return;
  }
  if (!IsFitted(setup, v)) return;
  const Eigen::Vector3d prior_normal = PriorNormal(setup, v);
  const double selected_radius = setup.select_scale ? setup.patch_radius_m[v] : 0.0;
  if (selected_radius > 0 && setup.vertex_jet[v] >= 0 &&
      PointFromSharedJet(setup, v, prior_normal, setup.shared_jets[setup.vertex_jet[v]], s, point)) {
    return;
  }
  if (selected_radius > 0) {
    FitOnPatch(setup, v, prior_normal,
               PatchAtRadius(setup, v, selected_radius, setup.options.scale.points_per_fit, s), s, point);
    if (point.status == SurfaceStatus::kOk) {
      point.patch_radius_m = static_cast<float>(selected_radius);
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
}

// Scale selection (geometry/scale_selection.h) -------------------------------------------------

// One fit of the ladder: the native fit (it reports its noise gain), kept only where the final fit
// would also be ok on it without the determined fit's help.
std::optional<JetFitResult> LadderFit(const Setup& setup, int v, const Eigen::Vector3d& prior_normal,
                                      const std::vector<int>& ids, Scratch& s) {
  const auto t_fit = Clock::now();
  s.points.clear();
  for (int id : ids) s.points.push_back(setup.samples.positions_m[id]);
  JetFitOptions options = setup.fit_options;
  options.fitter = JetFitter::kNative;
  const JetFitResult fit = FitJetNative(s.points, OrientTowards(setup, v, prior_normal), options);
  const bool ok = fit.status == JetFitStatus::kOk && fit.condition <= setup.determined_above_condition &&
                  fit.pca_ratio <= setup.options.max_pca_ratio && fit.mean_curvature_noise_gain > 0 &&
                  FitIsPlausible(setup, v, prior_normal, fit, s);
  s.fit_s += Since(t_fit);
  if (!ok) return std::nullopt;
  return fit;
}

ScaleEstimate EstimateOf(const JetFitResult& fit, double noise_m) {
  return {0.5 * (fit.k1_per_m + fit.k2_per_m), noise_m * fit.mean_curvature_noise_gain};
}

// The patch radius the ladder selects at pilot v, m (0: the base neighbourhood). The noise of the
// heights is estimated from the base fit's residual (the smallest patch, the least truncation).
double PilotRadius(const Setup& setup, int v, Scratch& s) {
  const Eigen::Vector3d prior_normal = PriorNormal(setup, v);
  const std::vector<int> base = Neighbourhood(setup, v, s);
  const std::optional<JetFitResult> first = LadderFit(setup, v, prior_normal, base, s);
  if (!first) return 0;
  const auto& positions = setup.samples.positions_m;
  const int coefficients = JetCoefficientCount(setup.options.jet_degree);
  // The residual per degree of freedom: an unbiased estimate of the heights' noise.
  auto noise_of = [coefficients](const JetFitResult& fit, size_t n) {
    return fit.residual_rms_m * std::sqrt(double(n) / std::max<double>(1, double(n) - coefficients));
  };
  // The intervals' noise has a floor (an exact fit's residual may be 0); the residual's growth is
  // judged against the first fit's own, so that exact (double) samples keep their rings.
  const double first_noise_m = noise_of(*first, base.size());
  const double noise_m = std::max(first_noise_m, 1e-3 * setup.determined_options.coordinate_precision_m);
  double base_radius = 0;
  for (int id : base) base_radius = std::max(base_radius, (positions[id] - positions[v]).norm());
  std::vector<ScaleEstimate> ladder{EstimateOf(*first, noise_m)};
  const ScaleSelectionOptions& scale = setup.options.scale;
  double chosen = 0;
  for (int step = 1; step <= scale.steps; ++step) {
    const double radius = base_radius * std::pow(2.0, 0.5 * step);
    const std::vector<int> ids = PatchAtRadius(setup, v, radius, setup.options.scale.points_per_fit, s);
    if (static_cast<int>(ids.size()) < 2 * coefficients) break;
    const std::optional<JetFitResult> fit = LadderFit(setup, v, prior_normal, ids, s);
    if (!fit || noise_of(*fit, ids.size()) > scale.max_residual_growth * first_noise_m) break;
    ladder.push_back(EstimateOf(*fit, noise_m));
    if (LargestConsistentScale(ladder, scale.interval_half_width) < step) break;
    chosen = radius;
  }
  return chosen;
}

// The first of `vertices` (in their order) in each (cube of cell_m, sheet).
std::vector<int> FirstPerCell(const Setup& setup, const std::vector<int>& vertices, double cell_m) {
  CellMap first;
  std::vector<int> out;
  for (int v : vertices) {
    const CellKey key = CellOf(setup.samples.positions_m[v], cell_m, SheetOf(setup, v));
    if (first.try_emplace(key, static_cast<int>(out.size())).second) out.push_back(v);
  }
  return out;
}

// levels[0] every finite point, then subsamples at cells doubling from 2 spacings, up to what the
// ladder's largest patches need. Each level is taken from the one before: the cubes nest (halving a
// double is exact), so the first vertex of a cube is the first of its sub-cubes' first vertices.
void BuildLevels(Setup& setup, double spacing_m) {
  PointLevel all;
  all.vertices = setup.finite_ids;
  all.index = setup.index.get();
  all.area_per_point_m2 = spacing_m * spacing_m;
  setup.levels.push_back(std::move(all));
  const ScaleSelectionOptions& scale = setup.options.scale;
  const double base_radius = 1.3 * spacing_m * std::sqrt(std::max(setup.options.neighbours, 32) / M_PI);
  const double largest_radius = base_radius * std::pow(2.0, 0.5 * scale.steps);
  std::vector<int> previous;
  for (int v : setup.finite_ids) {
    if (SheetOf(setup, v) >= 0) previous.push_back(v);
  }
  const double total_area_m2 = spacing_m * spacing_m * static_cast<double>(setup.finite_ids.size());
  for (double cell = 2 * spacing_m; cell <= 0.5 * largest_radius; cell *= 2) {
    PointLevel level;
    level.cell_m = cell;
    level.vertices = FirstPerCell(setup, previous, cell);
    if (level.vertices.empty()) break;
    previous = level.vertices;
    level.area_per_point_m2 = total_area_m2 / static_cast<double>(level.vertices.size());
    for (int v : level.vertices) level.points.push_back(setup.samples.positions_m[v]);
    level.owned = std::make_unique<PointIndex>(level.points);
    level.index = level.owned.get();
    setup.levels.push_back(std::move(level));
  }
}

// Every fitted vertex's patch radius: the (lower) median of those chosen by the pilots of its cube and
// of the 26 around it, on its sheet (0 where none is). Every vertex of a cube has the same, so it is
// worked out once per cube.
void SpreadPilotRadii(Setup& setup, const std::vector<int>& pilots, const std::vector<double>& radii,
                      double cell_m, const std::vector<int>& fitted) {
  std::unordered_map<CellKey, double, CellKeyHash> by_cell;
  std::vector<CellKey> cells;
  for (size_t i = 0; i < pilots.size(); ++i) {
    cells.push_back(CellOf(setup.samples.positions_m[pilots[i]], cell_m, SheetOf(setup, pilots[i])));
    by_cell.emplace(cells.back(), radii[i]);
  }
  std::vector<double> median(cells.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, cells.size(), 256),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i != r.end(); ++i) {
                        const CellKey& c = cells[i];
                        double around[27];
                        int count = 0;
                        for (int dz = -1; dz <= 1; ++dz) {
                          for (int dy = -1; dy <= 1; ++dy) {
                            for (int dx = -1; dx <= 1; ++dx) {
                              const auto it = by_cell.find({c.x + dx, c.y + dy, c.z + dz, c.sheet});
                              if (it != by_cell.end()) around[count++] = it->second;
                            }
                          }
                        }
                        // The lower median: robust to a pilot whose ladder stopped early by chance or ran
                        // long.
                        std::nth_element(around, around + (count - 1) / 2, around + count);
                        median[i] = around[(count - 1) / 2];  // count >= 1: the cube's own pilot
                      }
                    });
  for (size_t i = 0; i < cells.size(); ++i) by_cell[cells[i]] = median[i];
  setup.patch_radius_m.assign(setup.samples.VertexCount(), 0.f);
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, fitted.size(), 4096), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i != r.end(); ++i) {
          const int v = fitted[i];
          const auto it = by_cell.find(CellOf(setup.samples.positions_m[v], cell_m, SheetOf(setup, v)));
          // Every fitted vertex's cube has a pilot: the pilots are the cubes' first fitted vertices.
          setup.patch_radius_m[v] = it != by_cell.end() ? static_cast<float>(it->second) : 0.f;
        }
      });
}

// Sites: the vertices of a selected patch of radius r share one jet per (site cube, sheet), fitted on
// the patch around the cube's vertex nearest its centre. The site cubes split each pilot cube evenly
// into cubes of at most kSiteCellPerRadius r (so a site lies within one pilot cube and holds one patch
// radius), and their vertices lie within half a diagonal, 0.61 r, of the centre (on a plane through
// it, within 0.49 r), where the jet's derivatives are nearly as good as at its origin
// (tests/geometry/native_jet_fit_test.cc).
constexpr double kSiteCellPerRadius = 0.7;

struct SiteKey {
  CellKey cell;
  float radius_m;
  bool operator==(const SiteKey& o) const { return cell == o.cell && radius_m == o.radius_m; }
};
struct SiteKeyHash {
  size_t operator()(const SiteKey& k) const {
    return CellKeyHash()(k.cell) ^ std::hash<float>()(k.radius_m) * 0x9e3779b97f4a7c15ULL;
  }
};

// Vertex v's site cube (patch radius r > 0, pilot cubes of pilot_cell_m) and its squared distance
// from the cube's centre.
std::pair<SiteKey, double> SiteOf(const Setup& setup, int v, float radius_m, double pilot_cell_m) {
  const double per_pilot_cell = std::ceil(pilot_cell_m / (kSiteCellPerRadius * radius_m));
  const double cell_m = pilot_cell_m / per_pilot_cell;
  const Eigen::Vector3d& p = setup.samples.positions_m[v];
  const CellKey cell = CellOf(p, cell_m, SheetOf(setup, v));
  const Eigen::Vector3d centre = cell_m * (Eigen::Vector3d(double(cell.x), double(cell.y), double(cell.z)) +
                                           Eigen::Vector3d::Constant(0.5));
  return {{cell, radius_m}, (p - centre).squaredNorm()};
}

// The jet on the selected patch around site vertex v.
SharedJet SharedJetAt(const Setup& setup, int v, Scratch& s) {
  SharedJet shared;
  shared.radius_m = setup.patch_radius_m[v];
  const std::vector<int> ids =
      PatchAtRadius(setup, v, shared.radius_m, setup.options.scale.points_per_fit, s);
  shared.point_count = static_cast<int>(ids.size());
  s.points.clear();
  for (int id : ids) s.points.push_back(setup.samples.positions_m[id]);
  JetFitOptions options = setup.fit_options;
  options.fitter = JetFitter::kNative;
  const auto t_fit = Clock::now();
  shared.jet = FitJetPolynomial(s.points, OrientTowards(setup, v, PriorNormal(setup, v)), options);
  s.fit_s += Since(t_fit);
  const JetFitResult& fit = shared.jet.at_origin;
  shared.usable = fit.status == JetFitStatus::kOk && fit.condition <= setup.determined_above_condition &&
                  fit.pca_ratio <= setup.options.max_pca_ratio;
  return shared;
}

void FitSharedJets(Setup& setup, const std::vector<int>& fitted, double pilot_cell_m,
                   tbb::enumerable_thread_specific<Scratch>& scratch) {
  std::vector<std::pair<SiteKey, double>> site_of(fitted.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, fitted.size(), 4096),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i != r.end(); ++i) {
                        const float radius_m = setup.patch_radius_m[fitted[i]];
                        if (radius_m > 0) site_of[i] = SiteOf(setup, fitted[i], radius_m, pilot_cell_m);
                      }
                    });
  // Sites numbered in the order of their first vertex; each centred on its vertex nearest the cube's
  // centre (the first of them on a tie): deterministic.
  std::unordered_map<SiteKey, int, SiteKeyHash> site_index;
  std::vector<std::pair<int, double>> site_centre;  // vertex, squared distance from the cube's centre
  setup.vertex_jet.assign(setup.samples.VertexCount(), -1);
  for (size_t i = 0; i < fitted.size(); ++i) {
    if (!(setup.patch_radius_m[fitted[i]] > 0)) continue;
    const auto [it, added] = site_index.try_emplace(site_of[i].first, static_cast<int>(site_centre.size()));
    if (added) {
      site_centre.emplace_back(fitted[i], site_of[i].second);
    } else if (site_of[i].second < site_centre[it->second].second) {
      site_centre[it->second] = {fitted[i], site_of[i].second};
    }
    setup.vertex_jet[fitted[i]] = it->second;
  }
  setup.shared_jets.resize(site_centre.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, site_centre.size(), 16), [&](const auto& r) {
    Scratch& s = scratch.local();
    for (size_t i = r.begin(); i != r.end(); ++i)
      setup.shared_jets[i] = SharedJetAt(setup, site_centre[i].first, s);
  });
}

// The pilots' ladders, then every fitted vertex's patch radius; returns the pilot count.
int SelectPatchRadii(Setup& setup, double spacing_m, tbb::enumerable_thread_specific<Scratch>& scratch) {
  BuildLevels(setup, spacing_m);
  std::vector<int> fitted;
  for (int v : setup.finite_ids) {
    if (IsFitted(setup, v)) fitted.push_back(v);
  }
  const double cell_m = setup.options.pilot_cell_in_spacings * spacing_m;
  const std::vector<int> pilots = FirstPerCell(setup, fitted, cell_m);
  std::vector<double> radii(pilots.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, pilots.size(), 16),
                    [&](const tbb::blocked_range<size_t>& r) {
                      Scratch& s = scratch.local();
                      for (size_t i = r.begin(); i != r.end(); ++i)
                        radii[i] = PilotRadius(setup, pilots[i], s);
                    });
  SpreadPilotRadii(setup, pilots, radii, cell_m, fitted);
  FitSharedJets(setup, fitted, cell_m, scratch);
  return static_cast<int>(pilots.size());
}

// The finite points and their slots; marks the others kNonFiniteInput.
void SortOutNonFinite(Setup& setup, SurfaceAnalysis& out) {
  const int nv = setup.samples.VertexCount();
  setup.finite_ids.reserve(nv);
  setup.finite_slot.assign(nv, -1);
  for (int v = 0; v < nv; ++v) {
    const Eigen::Vector3d& p = setup.samples.positions_m[v];
    out.points[v].frame.position_m = p;
    if (p.allFinite()) {
      setup.finite_slot[v] = static_cast<int>(setup.finite_ids.size());
      setup.finite_ids.push_back(v);
      setup.finite_points.push_back(p);
    } else {
      out.points[v].status = SurfaceStatus::kNonFiniteInput;
    }
  }
}

// The mesh's sheets (built in parallel), then the kd-tree. Side by side they took 30 % longer at
// 10^6 vertices on 2 threads than one after the other (both are mostly first touches of memory).
// On a mesh fitted on ring neighbourhoods the tree only measures the median spacing for the
// summary: it is then built in `spacing_task` while the fits start.
void BuildSearchStructures(Setup& setup, SurfaceAnalysis& out, tbb::task_group& spacing_task) {
  const SurfaceAnalysisOptions& options = setup.options;
  if (setup.samples.IsMesh()) {
    MeshSheetsOptions sheet_options;
    sheet_options.sharp_edge_angle_deg = options.sharp_edge_angle_deg;
    sheet_options.approach = setup.approach;
    setup.sheets = ComputeMeshSheets(setup.samples, sheet_options);
    out.sheet_count = setup.sheets->sheet_count;
    out.sharp_edge_count = setup.sheets->sharp_edge_count;
    out.smooth_edge_count = setup.sheets->smooth_edge_count;
    out.near_sharp_edge_count = setup.sheets->near_sharp_edge_count;
    out.crease_continuation_count = setup.sheets->crease_continuation_count;
    out.non_manifold_edge_count = setup.sheets->non_manifold_edge_count;
    out.inconsistent_edge_count = setup.sheets->inconsistent_edge_count;
  }
  const bool rings_only =
      setup.sheets && options.radius_m <= 0 && options.radius_in_spacings <= 0 && !setup.select_scale;
  auto build_index = [&setup, &out] {
    if (setup.finite_points.empty()) return;
    setup.index = std::make_unique<PointIndex>(setup.finite_points);
    out.median_spacing_m = setup.index->MedianSpacing();
  };
  if (rings_only) {
    spacing_task.run(build_index);
  } else {
    build_index();
  }
  out.radius_m = options.radius_m > 0 ? options.radius_m
                 : rings_only         ? 0.0  // (the spacing may still be being measured)
                                      : options.radius_in_spacings * out.median_spacing_m;
  setup.radius_m = out.radius_m;
}

double MedianResidual(const ParallelTouchVector<SurfacePoint>& points) {
  std::vector<float> residuals;
  for (const SurfacePoint& p : points) {
    if (p.status == SurfaceStatus::kOk && p.residual_rms_m >= 0) residuals.push_back(p.residual_rms_m);
  }
  if (residuals.empty()) return -1;
  std::nth_element(residuals.begin(), residuals.begin() + residuals.size() / 2, residuals.end());
  return residuals[residuals.size() / 2];
}

// The heights' noise on a mesh, m: the median RMS residual (per degree of freedom) of the fits on
// the base neighbourhoods of up to kNoiseSamples vertices spread evenly over the fitted ones; float
// rounding on an exact CAD tessellation, the scanner's noise on a scan's. The mesh check lets the
// mesh neighbours scatter about the fit by that much (FitContext::noise_m): a 1 mm grid of WP2 with
// 0.01 mm of noise had 76 % of its points fit_off_mesh without it. Estimated over the part, not per
// fit: a fit across a crease or a coarse fillet has a large residual of its own, which must not
// excuse it (allowing each fit its own residual left 95 of the filleted box's vertices wrong but ok).
// 0 where the fitter reports no residual (--fitter cgal-default: the check stays as strict as on CAD).
constexpr int kNoiseSamples = 1000;

double MeshNoise(const Setup& setup, tbb::enumerable_thread_specific<Scratch>& scratch) {
  std::vector<int> fitted;
  for (int v : setup.finite_ids) {
    if (IsFitted(setup, v)) fitted.push_back(v);
  }
  if (fitted.empty()) return 0;
  const size_t step = std::max<size_t>(1, fitted.size() / kNoiseSamples);
  std::vector<double> noise((fitted.size() + step - 1) / step, -1);
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, noise.size(), 16), [&](const tbb::blocked_range<size_t>& r) {
        Scratch& s = scratch.local();
        for (size_t i = r.begin(); i != r.end(); ++i) {
          const int v = fitted[i * step];
          s.points.clear();
          for (int id : Neighbourhood(setup, v, s)) s.points.push_back(setup.samples.positions_m[id]);
          const JetFitResult fit =
              FitJet(s.points, OrientTowards(setup, v, PriorNormal(setup, v)), setup.fit_options);
          const double n = static_cast<double>(s.points.size());
          const double dof = n - JetCoefficientCount(setup.options.jet_degree);
          if (fit.status == JetFitStatus::kOk && fit.residual_rms_m >= 0 && dof > 0)
            noise[i] = fit.residual_rms_m * std::sqrt(n / dof);
        }
      });
  noise.erase(std::remove(noise.begin(), noise.end(), -1.0), noise.end());
  if (noise.empty()) return 0;
  std::nth_element(noise.begin(), noise.begin() + noise.size() / 2, noise.end());
  return noise[noise.size() / 2];
}

// How many ok points were fitted on a selected patch, and those patches' radii.
void SummariseSelectedRadii(SurfaceAnalysis& out) {
  std::vector<float> radii;
  for (const SurfacePoint& p : out.points) {
    if (p.status == SurfaceStatus::kOk && p.patch_radius_m > 0) radii.push_back(p.patch_radius_m);
  }
  out.scale_selected_count = static_cast<int>(radii.size());
  if (radii.empty()) return;
  std::sort(radii.begin(), radii.end());
  out.selected_radius_median_m = radii[radii.size() / 2];
  out.selected_radius_p95_m = radii[std::min(radii.size() - 1, radii.size() * 95 / 100)];
}

// Coordinates are taken to carry float32's precision (STL, PLY, PCD and most exports store float32;
// double inputs are at least as good): half an ulp of the largest coordinate.
double CoordinatePrecision(const SurfaceSamples& samples) {
  double largest = 0;
  for (const Eigen::Vector3d& p : samples.positions_m) {
    if (p.allFinite()) largest = std::max(largest, p.cwiseAbs().maxCoeff());
  }
  return largest * 0x1p-24;
}

}  // namespace

SurfaceAnalysis AnalyzeSurface(const SurfaceSamples& samples, const SurfaceAnalysisOptions& options,
                               const ProgressFn& progress, SurfaceTimings* timings) {
  options.Check();
  const int nv = samples.VertexCount();
  const auto t_setup = Clock::now();
  const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  SurfaceAnalysis out;
  out.points.resize(nv);
  Setup setup(samples, options);
  setup.has_file_normals = samples.normals.size() == samples.positions_m.size() && !samples.normals.empty();
  setup.approach = options.approach.normalized();
  setup.cos_cone = std::cos(options.cone_half_angle_deg * M_PI / 180.0);
  setup.fit_options.jet_degree = options.jet_degree;
  setup.fit_options.max_condition = options.max_condition;
  setup.fit_options.fitter = options.fitter;
  setup.min_patch_normal_cos = std::cos(options.max_patch_normal_angle_deg * M_PI / 180.0);
  setup.determined_options.max_degree = options.jet_degree;
  setup.determined_options.coordinate_precision_m = CoordinatePrecision(samples);
  setup.determined_above_condition = kDeterminedAboveCondition;
  if (!options.cad_faces.empty() && samples.cad_face.size() == samples.positions_m.size()) {
    setup.face_wanted.assign(samples.cad_face_types.size(), 0);
    for (int f : options.cad_faces) {
      if (f >= 0 && f < static_cast<int>(setup.face_wanted.size())) setup.face_wanted[f] = 1;
    }
  }
  setup.use_exact = samples.exact.size() == samples.positions_m.size() && !samples.exact.empty() &&
                    options.curvature == CurvatureSource::kExact;
  SortOutNonFinite(setup, out);
  setup.select_scale =
      options.select_scale && !setup.use_exact && options.radius_m <= 0 && options.radius_in_spacings <= 0;
  tbb::task_group spacing_task;
  BuildSearchStructures(setup, out, spacing_task);
  tbb::enumerable_thread_specific<Scratch> scratch;
  if (setup.sheets) setup.mesh_noise_m = out.mesh_noise_m = MeshNoise(setup, scratch);
  const double setup_s = Since(t_setup);  // scale selection's work is the points' (timed in scratch)
  if (setup.select_scale && out.median_spacing_m > 0) {
    out.scale_pilot_count = SelectPatchRadii(setup, out.median_spacing_m, scratch);
    out.scale_shared_jet_count = static_cast<int>(setup.shared_jets.size());
  } else {
    setup.select_scale = false;
  }

  std::atomic<long> done{0};
  std::mutex progress_mutex;
  constexpr int kGrain = 256;
  tbb::parallel_for(tbb::blocked_range<int>(0, nv, kGrain), [&](const tbb::blocked_range<int>& r) {
    Scratch& s = scratch.local();
    for (int v = r.begin(); v != r.end(); ++v) AnalysePoint(setup, v, s, out.points[v]);
    const long now = done.fetch_add(r.size()) + r.size();
    if (progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      progress(now, nv);
    }
  });
  spacing_task.wait();
  for (const SurfacePoint& p : out.points) ++out.status_counts[static_cast<int>(p.status)];
  out.median_residual_rms_m = MedianResidual(out.points);
  SummariseSelectedRadii(out);
  if (timings) {
    *timings = SurfaceTimings{};
    timings->setup_s = setup_s;
    for (const Scratch& s : scratch) {
      timings->neighbourhood_cpu_s += s.neighbourhood_s;
      timings->fit_cpu_s += s.fit_s;
    }
  }
  return out;
}

}  // namespace surfcap
