// Phase A as a stage: the options, statuses and presets, and AnalyzeSurface, which sets up the
// search structures, estimates the noise, selects the patch radii and runs every point's analysis
// in parallel, then counts and summarises. The parts it calls are in surface_analysis_*.cc (one file
// per step, their shared internals in surface_analysis_impl.h).

#include "geometry/analysis/surface_analysis.h"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <stdexcept>

#include "geometry/analysis/surface_analysis_impl.h"
#include "geometry/surface/name_table.h"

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
    case SurfaceStatus::kCoarseMesh:
      return "coarse_mesh";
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
    case SurfaceStatus::kCoarseMesh:
      return "the mesh is too coarse here for its curvature (the jet and the one-ring disagree): export "
             "finer, with an angular tolerance below 15 deg";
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

SurfaceFrame FullFrame(const SurfacePoint& point) {
  const MongeFrame& m = point.frame;
  return SurfaceFrameFromMonge(m.position_m, m.d1, m.d2, m.normal, m.k1_per_m, m.k2_per_m);
}

namespace {

using namespace analysis_internal;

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
    if (const TileContext* tile = setup.options.tile) {
      setup.index->SetCompleteBox(tile->complete_box_m);
      out.median_spacing_m = tile->median_spacing_m;
    } else {
      out.median_spacing_m = setup.index->MedianSpacing();
    }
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

}  // namespace

namespace analysis_internal {
namespace {

double MedianResidual(const ParallelTouchVector<SurfacePoint>& points) {
  std::vector<float> residuals;
  for (const SurfacePoint& p : points) {
    if (p.status == SurfaceStatus::kOk && p.residual_rms_m >= 0) residuals.push_back(p.residual_rms_m);
  }
  if (residuals.empty()) return -1;
  std::nth_element(residuals.begin(), residuals.begin() + residuals.size() / 2, residuals.end());
  return residuals[residuals.size() / 2];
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

}  // namespace

// Coordinates are taken to carry float32's precision (STL, PLY, PCD and most exports store float32;
// double inputs are at least as good): half an ulp of the largest coordinate.
double CoordinatePrecision(const SurfaceSamples& samples) {
  double largest = 0;
  for (const Eigen::Vector3d& p : samples.positions_m) {
    if (p.allFinite()) largest = std::max(largest, p.cwiseAbs().maxCoeff());
  }
  return largest * 0x1p-24;
}

// A vertex is on a recognised primitive within 4 roundings of its coordinates: float32's (given), or the
// file's where it says it carries fewer digits (an ASCII export).
double PrimitiveTolerance(const SurfaceSamples& samples, double coordinate_precision_m) {
  return 4 * std::max(coordinate_precision_m, samples.coordinate_precision_m);
}

void SummarisePoints(SurfaceAnalysis& out) {
  out.status_counts = {};
  out.primitive_point_count = 0;
  for (const SurfacePoint& p : out.points) {
    ++out.status_counts[static_cast<int>(p.status)];
    out.primitive_point_count += p.status == SurfaceStatus::kOk && p.on_primitive;
  }
  out.median_residual_rms_m = MedianResidual(out.points);
  SummariseSelectedRadii(out);
}

}  // namespace analysis_internal

SurfaceAnalysis AnalyzeSurface(const SurfaceSamples& samples, const SurfaceAnalysisOptions& options,
                               const ProgressFn& progress, SurfaceTimings* timings) {
  options.Check();
  const int nv = samples.VertexCount();
  if (options.tile && (samples.IsMesh() || options.tile->core.size() != static_cast<size_t>(nv)))
    throw std::invalid_argument("a tile is a point cloud with one core flag per point");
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
  setup.determined_options.coordinate_precision_m =
      options.tile ? options.tile->coordinate_precision_m : CoordinatePrecision(samples);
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
  setup.primitive_tolerance_m = out.primitive_tolerance_m =
      PrimitiveTolerance(samples, setup.determined_options.coordinate_precision_m);
  if (options.recognise_primitives) out.primitive_count = DetectMeshPrimitives(setup);
  const double setup_s = Since(t_setup);  // scale selection's work is the points' (timed in scratch)
  if (setup.select_scale && out.median_spacing_m > 0) {
    out.scale_pilot_count = SelectPatchRadii(setup, out.median_spacing_m, scratch);
    out.scale_shared_jet_count = setup.core_site_count;
  } else {
    setup.select_scale = false;
  }

  std::atomic<long> done{0};
  std::mutex progress_mutex;
  constexpr int kGrain = 256;
  // Every point on its own (or, shared between processes, this process's block of them).
  ShareItems(options.share, out.points.data(), nv, [&](long begin, long end) {
    tbb::parallel_for(tbb::blocked_range<int>(int(begin), int(end), kGrain),
                      [&](const tbb::blocked_range<int>& r) {
                        Scratch& s = scratch.local();
                        for (int v = r.begin(); v != r.end(); ++v) {
                          if (IsCore(setup, v)) AnalysePoint(setup, v, s, out.points[v]);
                        }
                        const long now = done.fetch_add(r.size()) + r.size();
                        if (progress) {
                          std::lock_guard<std::mutex> lock(progress_mutex);
                          progress(now, end - begin);
                        }
                      });
  });
  spacing_task.wait();
  if (setup.index) {
    out.incomplete_queries = setup.index->IncompleteQueries();
    out.incomplete_reach_m = setup.index->IncompleteReach();
  }
  for (const PointLevel& level : setup.levels) {
    if (!level.owned) continue;
    out.incomplete_queries += level.owned->IncompleteQueries();
    out.incomplete_reach_m = std::max(out.incomplete_reach_m, level.owned->IncompleteReach());
  }
  if (!options.tile) SummarisePoints(out);  // a tile's are summarised over the whole cloud's points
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
