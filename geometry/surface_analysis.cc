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

#include "geometry/determined_jet_fit.h"
#include "geometry/fit_plausibility.h"
#include "geometry/mesh_sheets.h"
#include "geometry/name_table.h"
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
  double fitted_k_max = 0;  // of the last fit, 1/m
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
  bool use_exact = false;         // CAD input with CurvatureSource::kExact
  std::vector<char> face_wanted;  // CAD input with cad_faces: per CAD face, whether it is analysed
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

// The vertices the fit at v uses: within the radius, on the mesh rings, or the k nearest.
std::vector<int> Neighbourhood(const Setup& setup, int v, Scratch& s) {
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
  if (setup.sheets) {
    const MeshSheets& sheets = *setup.sheets;
    for (int k = sheets.vertex_face_offsets[v]; k < sheets.vertex_face_offsets[v + 1]; ++k) {
      const int f = sheets.vertex_faces[k];
      if (sheets.face_sheet[f] != sheets.vertex_sheet[v]) continue;
      const auto& t = setup.samples.faces[f];
      c.face_normals.push_back(
          (positions[t[1]] - positions[t[0]]).cross(positions[t[2]] - positions[t[0]]).normalized());
      for (int u : t) {
        if (u != v) c.mesh_neighbours_m.push_back(positions[u]);
      }
    }
  }
  return CheckFitPlausibility(fit, c, FitPlausibilityOptions{}) == FitDoubt::kNone;
}

// The jet fit on s.points and the point's record; the status says what failed.
void FitPoint(const Setup& setup, int v, const Eigen::Vector3d& prior_normal, Scratch& s,
              SurfacePoint& point) {
  const SurfaceAnalysisOptions& options = setup.options;
  const bool has_prior = prior_normal.squaredNorm() > 0;
  Eigen::Vector3d orient = setup.approach;
  if (has_prior) {
    orient = prior_normal;
  } else if (options.use_viewpoint) {
    orient = options.viewpoint_m - setup.samples.positions_m[v];
  }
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
  if (fit.pca_ratio > options.max_pca_ratio) {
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
// allows a height function (FitPlausibilityOptions::max_reach_in_radii radii): a vertex of a corner
// sphere whose rings ran out along a fillet's strip, 100 mm long, is fitted on the sphere alone.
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
  FitPoint(setup, v, prior_normal, s, point);
}

// Selection, neighbourhood and fit at vertex v (times added to s).
void AnalysePoint(const Setup& setup, int v, Scratch& s, SurfacePoint& point) {
  if (point.status == SurfaceStatus::kNonFiniteInput) return;
  if (!setup.face_wanted.empty()) {
    const int face = setup.samples.cad_face[v];
    if (face < 0 || face >= static_cast<int>(setup.face_wanted.size()) || !setup.face_wanted[face]) return;
  }
  if (setup.use_exact) return ExactPoint(setup, v, point);
  if (setup.sheets && setup.sheets->vertex_sheet[v] < 0) return;  // isolated vertex: nothing to analyse on
  const Eigen::Vector3d prior_normal = PriorNormal(setup, v);
  const bool has_prior = prior_normal.squaredNorm() > 0;
  if (setup.options.selection == Selection::kApproachCone && has_prior &&
      prior_normal.dot(setup.approach) < setup.cos_cone) {
    return;  // kNotSelected
  }
  const auto t_neighbours = Clock::now();
  const std::vector<int> ids = Neighbourhood(setup, v, s);
  point.neighbour_count = static_cast<int>(ids.size());
  const auto t_fit = Clock::now();
  s.neighbourhood_s += std::chrono::duration<double>(t_fit - t_neighbours).count();
  s.points.clear();
  for (int id : ids) s.points.push_back(setup.samples.positions_m[id]);
  FitPoint(setup, v, prior_normal, s, point);
  if (point.status == SurfaceStatus::kFitOffMesh) RefitCloser(setup, v, prior_normal, s, point);
  s.fit_s += Since(t_fit);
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
    out.non_manifold_edge_count = setup.sheets->non_manifold_edge_count;
    out.inconsistent_edge_count = setup.sheets->inconsistent_edge_count;
  }
  const bool rings_only = setup.sheets && options.radius_m <= 0 && options.radius_in_spacings <= 0;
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
  tbb::task_group spacing_task;
  BuildSearchStructures(setup, out, spacing_task);

  tbb::enumerable_thread_specific<Scratch> scratch;
  std::atomic<long> done{0};
  std::mutex progress_mutex;
  const double setup_s = Since(t_setup);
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
