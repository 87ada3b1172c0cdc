// The internals the parts of Phase A share (geometry/analysis/surface_analysis*.cc): the setup every
// point's analysis reads, the per-thread scratch, and the functions one part calls in another. Not for
// use outside geometry/analysis/.
#pragma once

#include <tbb/enumerable_thread_specific.h>

#include <Eigen/Core>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <unordered_map>
#include <vector>

#include "geometry/analysis/surface_analysis.h"
#include "geometry/fit/determined_jet_fit.h"
#include "geometry/fit/fit_plausibility.h"
#include "geometry/fit/native_jet_fit.h"
#include "geometry/fit/primitive_surface.h"
#include "geometry/mesh/mesh_sheets.h"
#include "geometry/mesh/point_neighbours.h"

namespace surfcap::analysis_internal {

struct Scratch {
  RingScratch ring;
  std::vector<Eigen::Vector3d> points;
  std::vector<Eigen::Vector3d> ring_points;  // CheckOnCoarseRing's one-ring
  std::vector<int> ring_ids;                 // the same vertices, by index
  FitContext context;
  double fitted_k_max = 0;    // of the last fit, 1/m
  double refit_radius_m = 0;  // > 0 while RefitCloser refits on the points this close (see there)
  double neighbourhood_s = 0, fit_s = 0;
};

using Clock = std::chrono::steady_clock;
inline double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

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
inline CellKey CellOf(const Eigen::Vector3d& p, double cell_m, int sheet) {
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
  int core_site_count = 0;             // the sites holding a core point (a tile's; else every site)
  double mesh_noise_m = 0;             // MeshNoise: the heights' noise over the part
  double primitive_tolerance_m = 0;    // a vertex is on a recognised primitive within this
  std::vector<Primitive> primitives;   // recognised on a coarse mesh (surface_analysis_primitives.cc)
  std::vector<int> vertex_primitive;   // per vertex: the primitive holding it, -1: none
};

// Neighbourhoods and patches (surface_analysis_patches.cc) ------------------------------------------

// The outward normal known before the fit: the mesh sheet's, the file's, or zero (none).
Eigen::Vector3d PriorNormal(const Setup& setup, int v);
// The side a fit at v is oriented towards: the known outward normal, else the viewpoint, else the
// approach direction.
Eigen::Vector3d OrientTowards(const Setup& setup, int v, const Eigen::Vector3d& prior_normal);
// The vertices the fit at v uses: within the radius, on the mesh rings, or the k nearest.
std::vector<int> Neighbourhood(const Setup& setup, int v, Scratch& s);
// v's mesh sheet (0 on a cloud).
int SheetOf(const Setup& setup, int v);
// The vertices within radius_m of v that may join its patch, v first, subsampled to `points`.
std::vector<int> PatchAtRadius(const Setup& setup, int v, double radius_m, int points, Scratch& s);

// The per-point fit (surface_analysis_point_fit.cc) ----------------------------------------------------

// The point's Monge record, ok.
void SetOkFrame(const Eigen::Vector3d& normal, const Eigen::Vector3d& d1, const Eigen::Vector3d& d2,
                double k1_per_m, double k2_per_m, SurfacePoint& point);
// The fit checked against the samples: on a mesh, against the faces around v on its sheet.
bool FitIsPlausible(const Setup& setup, int v, const Eigen::Vector3d& prior_normal, const JetFitResult& fit,
                    Scratch& s);
// CAD input with cad_faces: whether v's face is analysed.
bool IsWantedFace(const Setup& setup, int v);
// Whether vertex v is fitted: finite, on an analysed face and sheet, facing the approach cone.
bool IsFitted(const Setup& setup, int v);
// Selection, neighbourhood and fit at vertex v (times added to s).
void AnalysePoint(const Setup& setup, int v, Scratch& s, SurfacePoint& point);

// The exact CAD values (surface_analysis_exact.cc) -------------------------------------------------------

// The record of vertex v from the CAD surface's exact values.
void ExactPoint(const Setup& setup, int v, SurfacePoint& point);

// Scale selection and shared jets (surface_analysis_scale.cc) ---------------------------------------------

// Coordinates are taken to carry float32's precision: half an ulp of the largest finite coordinate, m.
double CoordinatePrecision(const SurfaceSamples& samples);
// The distance within which a vertex lies on a recognised primitive: 4 roundings of its coordinates.
double PrimitiveTolerance(const SurfaceSamples& samples, double coordinate_precision_m);
// The status counts, the ok points on primitives, the median residual and the selected radii of
// out.points, into out.
void SummarisePoints(SurfaceAnalysis& out);

// Whether v's result is kept: every point, or a tile's core.
inline bool IsCore(const Setup& setup, int v) { return !setup.options.tile || setup.options.tile->core[v]; }

// The cube sizes of scale selection's subsampled levels 1, 2, ...: 2, 4, ... spacings, up to half the
// ladder's largest patch radius.
std::vector<double> LevelCellSizes(const SurfaceAnalysisOptions& options, double spacing_m);

// The pilots' ladders, then every fitted vertex's patch radius and the shared jets; returns the count
// of pilots in core cubes (every pilot but in a tile). In a tile only the pilots a core point reads (of
// its cube and the 26 around) climb their ladders, and only the sites holding a core point get a jet.
int SelectPatchRadii(Setup& setup, double spacing_m, tbb::enumerable_thread_specific<Scratch>& scratch);

// Coarse tessellations (surface_analysis_coarse.cc) ------------------------------------------------------

// v's one-ring on its side of any crease, into s.ring_points: the other vertices of the faces of
// its sector (s.ring_ids: the same, by index; both reused, no allocation per vertex); returns the
// longest chord, m.
double RingOf(const Setup& setup, int v, Scratch& s);
// An ok fit of mesh vertex v whose one-ring chords span >= 0.2 rad of its curvature, checked against
// the chords' curvatures: kept, replaced by theirs, or kCoarseMesh where neither can be vouched for.
void CheckOnCoarseRing(const Setup& setup, int v, Scratch& s, SurfacePoint& point);

// Recognised primitives (surface_analysis_primitives.cc) ------------------------------------------------

// The primitives the coarse vertices of a mesh lie on (CGAL's RANSAC, refined), into setup.primitives
// and setup.vertex_primitive; returns how many.
int DetectMeshPrimitives(Setup& setup);
// Vertex v's record from the primitive its sector's faces lie on, where there is one and the fit is
// not ok, or its ring is coarse, or it agrees with the fit (else `point`, the fit, untouched).
void TakePrimitive(const Setup& setup, int v, Scratch& s, SurfacePoint& point);

// Noise (surface_analysis_noise.cc) --------------------------------------------------------------------

// The heights' noise on a mesh, m (0 where the fitter reports no residual).
double MeshNoise(const Setup& setup, tbb::enumerable_thread_specific<Scratch>& scratch);

}  // namespace surfcap::analysis_internal
