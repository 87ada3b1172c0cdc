// Phase A of the paper at every point of a sampled surface: selection of the machinable surface,
// neighbourhoods, CGAL jet fit, and the full SurfaceFrame (eqs. 8-21, 32, 40, 46) per point.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "geometry/analysis/scale_selection.h"
#include "geometry/fit/jet_fit.h"
#include "geometry/surface/item_share.h"
#include "geometry/surface/parallel_touch_allocator.h"
#include "geometry/surface/surface_frame.h"
#include "geometry/surface/surface_samples.h"

namespace surfcap {

enum class SurfaceStatus {
  kOk = 0,
  kNotSelected,       ///< Outside the analysed surface (normal outside the approach cone).
  kTooFewNeighbours,  ///< The neighbourhood has fewer points than the jet needs.
  kIllConditioned,    ///< The fit's condition number, or the neighbourhood's PCA ratio, is too high.
  kNonFiniteInput,    ///< The point or the fit's result is NaN or infinite.
  kFitOffMesh,        ///< The fit disagrees with the samples: its normal is outside the incident faces'
                      ///< normals, or the patch reaches beyond the fitted curvature radius.
  kCrease,            ///< On a sharp edge of a mesh, and the fit on its sheet failed (off the mesh or
                      ///< ill-conditioned): a crease has the values of the faces on either side.
  kCoarseMesh,        ///< The mesh's facets span too much of the curvature here: the jet and the
                      ///< one-ring's chords disagree, and the chords fit no single curvature.
};
constexpr int kSurfaceStatusCount = 8;
/// Stable snake_case name used in every output ("ok", "not_selected", ...).
const char* SurfaceStatusName(SurfaceStatus s);
/// One sentence for people: what the status means and what to do about it.
const char* SurfaceStatusMeaning(SurfaceStatus s);

enum class Selection { kApproachCone, kAll };

/// Where the curvature comes from when the samples carry exact values (CAD input): the CAD surface
/// (kExact) or the jet fit on the samples, as for a mesh (kJet).
enum class CurvatureSource { kExact, kJet };
/// "exact", "jet".
const char* CurvatureSourceName(CurvatureSource source);
/// Throws std::invalid_argument saying what is expected.
CurvatureSource ParseCurvatureSource(const std::string& name);
/// "cone", "all".
const char* SelectionName(Selection selection);
/// Throws std::invalid_argument saying what is expected.
Selection ParseSelection(const std::string& name);

/// Fits whose QR condition estimate exceeds this are redone by FitJetDetermined (geometry/
/// determined_jet_fit.h), which decides what the points determine; below it the two agree to rounding.
constexpr double kDeterminedAboveCondition = 1e5;

/// A tile of a larger cloud (geometry/analysis/tiled_analysis.h): what its run must take from the whole
/// input, which of its points are its own, and the box in which it holds every input point.
struct TileContext {
  double median_spacing_m = 0;        ///< The whole input's (PointIndex::MedianSpacing's value).
  double coordinate_precision_m = 0;  ///< Half a float32 ulp of the whole input's largest coordinate.
  long long finite_point_count = 0;   ///< The whole input's finite points.
  /// Scale selection's subsampled levels: how many points the whole input's level 1, 2, ... holds
  /// (its non-empty cubes of 2, 4, ... spacings).
  std::vector<long long> level_point_counts;
  Eigen::AlignedBox3d complete_box_m;  ///< Every finite input point inside is one of the tile's.
  /// Per tile point: 1 where its result is kept (the tile's core: whole pilot cubes), 0 in the halo.
  std::vector<char> core;
};

struct SurfaceAnalysisOptions {
  int jet_degree = 4;             ///< Jet degree d (2..4): 4 on CAD meshes, 2 on noisy scans.
  int neighbours = 32;            ///< k: mesh rings grown until at least k points, or k nearest in a cloud.
  int max_neighbours = 96;        ///< Mesh rings are cut by distance to this many points.
  double radius_m = 0;            ///< > 0: use every point within this radius instead (clouds and meshes).
  double radius_in_spacings = 0;  ///< > 0 and radius_m == 0: radius = this times the median point spacing.
  int max_radius_points = 256;    ///< A radius neighbourhood is evenly subsampled to this many points.
  double max_condition = 1e12;    ///< Fits with a larger condition number are ill-conditioned.
  double max_pca_ratio = 0.1;     ///< Neighbourhoods with l3/l2 above this are not a smooth patch.
  Selection selection = Selection::kApproachCone;
  double cone_half_angle_deg = 75;  ///< Analysed: outward normal within this angle of `approach`.
  Eigen::Vector3d approach = Eigen::Vector3d::UnitZ();  ///< Part frame: the side the tool comes from.
  bool use_viewpoint = false;  ///< Clouds without normals: orient normals towards `viewpoint_m`.
  Eigen::Vector3d viewpoint_m = Eigen::Vector3d::Zero();
  double sharp_edge_angle_deg = 30;  ///< Mesh neighbourhoods never cross edges sharper than this.
  /// Mesh rings only cross faces whose normal is within this angle of the vertex's: the patch stays a
  /// height function over the tangent plane, and a degree-4 jet's truncation error on a circular arc
  /// of +-35 deg is 1 % of its curvature (6 % at +-52 deg).
  double max_patch_normal_angle_deg = 35;
  int threads = 0;                                      ///< 0: all cores. The result does not depend on it.
  CurvatureSource curvature = CurvatureSource::kExact;  ///< Used when the samples carry exact values.
  std::vector<int> cad_faces;  ///< CAD input: analyse only the points of these faces (empty: all).
  JetFitter fitter =
      JetFitter::kFixedQr;  ///< The linear algebra under CGAL's jet fit (kCgalDefault: the baseline).
  /// Choose each region's patch from the data (geometry/analysis/scale_selection.h): at pilot points, one per
  /// (cube of `pilot_cell_in_spacings` median spacings, sheet), fits on patches growing from the
  /// ring or k-nearest neighbourhood; every point then takes the smallest patch radius chosen around
  /// it (the pilots of its cube and the 26 next to it, on its sheet). Not with a fixed radius.
  bool select_scale = true;
  ScaleSelectionOptions scale;
  double pilot_cell_in_spacings = 16;  ///< Size of the pilots' cubes, in median spacings.
  /// Meshes: recognise the planes, spheres, cylinders, cones and tori the coarse vertices lie on
  /// (geometry/fit/primitive_detection.h) and give their vertices the primitives' exact values where
  /// the fit is the worse (surface_analysis_primitives.cc). On by default: a CAD export's facets may
  /// span 30 deg of a fillet, where a jet is 10 % off.
  bool recognise_primitives = true;
  /// The points' fits split between processes (mpirun; geometry/surface/item_share.h): each computes its
  /// block and all end with every point. Empty: this process fits every point. The result does not
  /// depend on it.
  ItemShare share;
  /// Set by the tiled analysis: this run is one tile's (only its core points are analysed). Null: the
  /// samples are the whole input.
  const TileContext* tile = nullptr;
  void Check() const;                  ///< Throws std::invalid_argument naming the bad field.
};

/// The preset for noisy scans (measured in tests/geometry/surface_analysis_test.cc, NoisyScanPreset:
/// a sphere of radius 50 mm at 0.25 mm spacing with 0.05 mm noise has a median H error of ~4 %, where
/// every fit of up to 128 nearest neighbours is more than 10 % wrong): jet degree 2 on every point
/// within 20 median spacings, subsampled evenly to 128.
SurfaceAnalysisOptions ScanPreset(SurfaceAnalysisOptions base = {});

/// The neighbourhood presets: kCad (jet degree 4 on mesh rings of >= 32 points, for exact CAD
/// tessellations, the default) and kScan (ScanPreset).
enum class SurfacePreset { kCad, kScan };
/// "cad", "scan".
const char* SurfacePresetName(SurfacePreset preset);
/// Throws std::invalid_argument saying what is expected.
SurfacePreset ParseSurfacePreset(const std::string& name);
/// `base` with the preset's neighbourhood settings.
SurfaceAnalysisOptions WithPreset(SurfacePreset preset, SurfaceAnalysisOptions base);

/// What the fit determines at a point (128 bytes). The full record of eqs. 8-46 (derivatives, S_v, S_w,
/// S_C) is rebuilt from it by FullFrame: SurfaceFrameFromMonge is cheap and deterministic, and storing
/// SurfaceFrame itself (480 bytes) cost 0.35 GB more at 10^6 points.
struct MongeFrame {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< The input point, m.
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();     ///< The fit's outward unit normal.
  Eigen::Vector3d d1 = Eigen::Vector3d::UnitX();         ///< Principal direction of k1 (d1 x d2 = normal).
  Eigen::Vector3d d2 = Eigen::Vector3d::UnitY();         ///< Principal direction of k2.
  double k1_per_m = 0, k2_per_m = 0;                     ///< k1 >= k2, 1/m.
  double mean_curvature_per_m = 0;                       ///< H of FullFrame (eq. 21), 1/m.
  double gauss_curvature_per_m2 = 0;                     ///< K of FullFrame (eq. 20), 1/m^2.
};

struct SurfacePoint {
  SurfaceStatus status = SurfaceStatus::kNotSelected;
  MongeFrame frame;          ///< Valid when status == kOk (position always set).
  double fit_condition = 0;  ///< The jet fit's condition number.
  double pca_ratio = 0;      ///< l3 / l2 of the neighbourhood.
  int neighbour_count = 0;
  std::int8_t fit_degree = 0;          ///< The jet degree the fit used (0: none; lower than asked where the
                                       ///< points did not determine the higher one).
  std::int8_t dropped_directions = 0;  ///< Jet coefficients the points left undetermined (strips).
  float residual_rms_m = -1;           ///< The fit's RMS residual, m (-1: not reported by the fitter).
  float patch_radius_m = 0;            ///< The patch radius scale selection chose for the fit, m (0: the base
                                       ///< neighbourhood, rings or k nearest).
  /// 1 + PrimitiveKind (geometry/fit/primitive_surface.h) where the values are a recognised primitive's
  /// (a coarse CAD export's vertex on a plane, sphere, cylinder, cone or torus), 0 where fitted.
  std::int8_t on_primitive = 0;
};

/// The full surface record (eqs. 8-46) of a point, from its Monge frame: meaningful when status == kOk.
SurfaceFrame FullFrame(const SurfacePoint& point);

struct SurfaceAnalysis {
  ParallelTouchVector<SurfacePoint> points;  ///< One per input vertex, in input order.
  std::array<int, kSurfaceStatusCount> status_counts{};
  double median_spacing_m = 0;  ///< Median nearest-neighbour distance of the input.
  double radius_m = 0;          ///< The neighbourhood radius used (0: k nearest / mesh rings).
  /// Median of the ok fits' RMS residuals, m (-1 if none reported). Against median_spacing_m it tells
  /// a noisy scan (residuals of a tenth of the spacing) from a CAD mesh (~1e-5 of it).
  double median_residual_rms_m = -1;
  /// Meshes: the heights' noise the mesh check allows for, m (the median residual of fits at up to
  /// 1000 vertices; 0 when not measured).
  double mesh_noise_m = 0;
  int sheet_count = 0, sharp_edge_count = 0, non_manifold_edge_count = 0;  ///< Meshes only.
  int inconsistent_edge_count = 0;  ///< Meshes: edges between faces of opposite orientation.
  int smooth_edge_count = 0, near_sharp_edge_count = 0;  ///< Meshes: MeshSheets' (a coarse mesh's sign).
  int crease_continuation_count = 0;  ///< Meshes: near-sharp edges taken as sharp (MeshSheets').
  /// Scale selection: pilots that ran the ladder, shared jets fitted (one per site cube), ok points
  /// fitted on a selected (larger) patch, and the median and 95th percentile of those patches'
  /// radii, m (0 when none).
  int scale_pilot_count = 0, scale_shared_jet_count = 0, scale_selected_count = 0;
  double selected_radius_median_m = 0, selected_radius_p95_m = 0;
  /// Meshes: primitives recognised where the facets are coarse, and the ok points that took one's
  /// exact values instead of a fit.
  int primitive_count = 0, primitive_point_count = 0;
  double primitive_tolerance_m = 0;  ///< A vertex lies on a primitive within this (4 coordinate roundings).
  /// A tile's run (options.tile): the searches whose ball left the tile's complete box, for the core's
  /// points, their pilots or their sites. > 0: the core's results may differ from the whole input's.
  long incomplete_queries = 0;
  double incomplete_reach_m = 0;  ///< The farthest one of them reached beyond the box, m.
};

/// Where AnalyzeSurface spent its time (for the bench and the summary).
struct SurfaceTimings {
  double setup_s = 0;  ///< Wall time building the neighbourhood structures before the fits start (mesh
                       ///< sheets, and the kd-tree unless it is built beside the fits).
  double neighbourhood_cpu_s = 0;  ///< CPU time spent gathering neighbourhoods, summed over threads
                                   ///< (scale selection's pilots and shared patches included).
  double fit_cpu_s = 0;            ///< CPU time spent in the jet fits and the surface records (scale
                                   ///< selection's ladders and shared jets included).
};

/// Called with (points done, points total) from worker threads, serialised; may be empty.
using ProgressFn = std::function<void(long done, long total)>;

/// Phase A at every sample; `timings`, when given, receives where the time went.
SurfaceAnalysis AnalyzeSurface(const SurfaceSamples& samples, const SurfaceAnalysisOptions& options,
                               const ProgressFn& progress = {}, SurfaceTimings* timings = nullptr);

}  // namespace surfcap
