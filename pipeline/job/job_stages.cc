#include "pipeline/job/job_stages.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <stdexcept>

#include "geometry/mesh/mesh_sheets.h"
#include "kinematics/arms/workspace_reach.h"
#include "pipeline/io/errors.h"
#include "pipeline/job/progress.h"

namespace surfcap {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

std::vector<std::string> MeshWarnings(const SurfaceAnalysis& analysis) {
  std::vector<std::string> warnings;
  if (analysis.inconsistent_edge_count > 0) {
    warnings.push_back(
        std::to_string(analysis.inconsistent_edge_count) +
        " edges join faces of opposite orientation: the mesh is not consistently oriented, so "
        "the outward side is ambiguous there (faces facing away from the approach are not analysed)");
  }
  if (analysis.non_manifold_edge_count > 0) {
    warnings.push_back(std::to_string(analysis.non_manifold_edge_count) +
                       " non-manifold edges (shared by more than two faces) are treated as sharp");
  }
  return warnings;
}

std::string Percent(int part, int whole) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f %%", 100.0 * part / std::max(whole, 1));
  return text;
}

// Median fit residual, as a share of the median point spacing, above which an input is a noisy scan:
// CAD meshes stay below 1e-3 (WP1, WP2: ~1e-6), the 0.05 mm noise on a 0.25 mm-spaced sphere of the
// tests gives ~0.15.
constexpr double kNoisyResidual = 0.01;

// What a new user should hear about the statuses: three quarters of a part facing away (it stands
// upright; a closed block sampled evenly has about half facing away, its bottom and walls),
// many fits disagreeing with a coarse mesh.
std::vector<std::string> StatusWarnings(const SurfaceAnalysis& analysis, int n, const JobOptions& options,
                                        bool exact_values) {
  std::vector<std::string> warnings;
  const int away = analysis.status_counts[static_cast<int>(SurfaceStatus::kNotSelected)];
  const Eigen::Vector3d a = options.surface.approach.normalized();
  if (options.surface.selection == Selection::kApproachCone && away > 3 * (n / 4)) {
    char approach[96];
    std::snprintf(approach, sizeof approach, "%g,%g,%g", a.x(), a.y(), a.z());
    warnings.push_back(
        Percent(away, n) + " of the points face away from the approach direction (" + approach +
        ") and are not analysed: if the part stands another way up, give "
        "--approach auto (the part's largest smooth sheet), --approach X,Y,Z (the side the tool comes "
        "from, part frame) or --select all");
  }
  const double residual = analysis.median_residual_rms_m, spacing = analysis.median_spacing_m;
  if (residual > kNoisyResidual * spacing && spacing > 0 && options.surface.radius_in_spacings <= 0 &&
      options.surface.radius_m <= 0) {
    char text[480];
    if (analysis.scale_selected_count > 0) {
      std::snprintf(
          text, sizeof text,
          "the fits' residuals (median %.3g mm) are large against the point spacing (%.3g mm): the "
          "input looks like a noisy scan. Scale selection grew the patches of %s of the points to "
          "a median radius of %.3g mm (95 %%: %.3g mm) against the noise, which also smooths every "
          "feature narrower than that; on heavy noise (residuals of a fifth of the spacing and more) "
          "--preset scan (degree 2 within 20 spacings) does better",
          residual * 1e3, spacing * 1e3, Percent(analysis.scale_selected_count, n).c_str(),
          analysis.selected_radius_median_m * 1e3, analysis.selected_radius_p95_m * 1e3);
    } else {
      std::snprintf(text, sizeof text,
                    "the fits' residuals (median %.3g mm) are large against the point spacing (%.3g mm): the "
                    "input looks like a noisy scan, whose noise the fixed neighbourhood turns into "
                    "curvature; --preset scan fits a jet of degree 2 on every point within 20 spacings",
                    residual * 1e3, spacing * 1e3);
    }
    warnings.push_back(text);
  }
  // A CAD model's points take the surface's exact values: its tessellation's facets stand in for
  // nothing there, however coarse.
  const int near_sharp = analysis.near_sharp_edge_count, smooth = analysis.smooth_edge_count;
  if (!exact_values && smooth > 0 && near_sharp > smooth / 20) {
    const double sharp_deg = options.surface.sharp_edge_angle_deg;
    char text[480];
    std::snprintf(
        text, sizeof text,
        "%d of the mesh's %d smooth edges (%s) turn by %.0f-%.0f deg: a coarse tessellation, whose "
        "facets stand in for the surface; curvature next to them is the facets', and where faces "
        "meet at about %.0f deg a crease and a coarse curve look alike (%d of those edges continue a "
        "crease and were taken as sharp; --sharp-edge); export it finer (an angular tolerance below "
        "%.0f deg)",
        near_sharp, smooth, Percent(near_sharp, smooth).c_str(), kNearSharpShare * sharp_deg, sharp_deg,
        sharp_deg, analysis.crease_continuation_count, 0.5 * sharp_deg);
    warnings.push_back(text);
  }
  const int off = analysis.status_counts[static_cast<int>(SurfaceStatus::kFitOffMesh)];
  if (off > n / 20) {
    warnings.push_back(
        std::to_string(off) + " points (" + Percent(off, n) +
        ") are fit_off_mesh: their fits disagree with the mesh around them, as on a coarse CAD "
        "tessellation whose large flat triangles meet fillets; export it finer, or give surfcap the "
        "STEP file (exact curvature)");
  }
  const int coarse = analysis.status_counts[static_cast<int>(SurfaceStatus::kCoarseMesh)];
  if (coarse > 0) {
    warnings.push_back(
        std::to_string(coarse) + " points (" + Percent(coarse, n) +
        ") are coarse_mesh: the facets there span 0.1 rad or more of the curvature and the jet and the "
        "one-ring disagree; export it finer (an angular tolerance below 15 deg), or give surfcap the STEP "
        "file (exact curvature)");
  }
  return warnings;
}

// When most analysed points are unreachable: where the part lies against the arm's reach, and what
// to change.
std::vector<std::string> ReachWarnings(const SurfaceAnalysis& analysis, const RobotStage& stage,
                                       const RobotJobOptions& ro) {
  const int unreachable = stage.status_counts[static_cast<int>(PointStatus::kUnreachable)];
  const int analysed = analysis.status_counts[static_cast<int>(SurfaceStatus::kOk)];
  if (unreachable <= analysed / 2) return {};
  std::vector<Eigen::Vector3d> in_base;
  for (const SurfacePoint& p : analysis.points) {
    if (p.status == SurfaceStatus::kOk) in_base.push_back(stage.base_from_part * p.frame.position_m);
  }
  const ReachReport reach = ReportReach(ro.robot, in_base);
  char text[512];
  if (reach.move_closer_m() > 0) {
    std::snprintf(text, sizeof text,
                  "%s of the points are unreachable: the part lies %.3f-%.3f m from the robot base, and %s "
                  "with this tool reaches %.3f m at most: move the part at least %.3f m closer "
                  "(--bottom-centre X,Y,Z mm, base frame)",
                  Percent(unreachable, analysed).c_str(), reach.nearest_m, reach.farthest_m,
                  ro.robot.name.c_str(), reach.reach_m, reach.move_closer_m());
  } else {
    std::snprintf(
        text, sizeof text,
        "%s of the points are unreachable although the part lies within the arm's reach (%.3f-%.3f m "
        "from the base, %s reaches %.3f m): the tool cannot stand normal to them there; check the "
        "part's orientation (--rotation-rpy), the approach side (--approach) and --branch",
        Percent(unreachable, analysed).c_str(), reach.nearest_m, reach.farthest_m, ro.robot.name.c_str(),
        reach.reach_m);
  }
  return {text};
}

// When many analysed points fail on joint limits (industrial arms have them; UR arms' +-360 deg rarely
// bind): which joints, and how often, so that the user knows what to move.
std::vector<std::string> LimitWarnings(const SurfaceAnalysis& analysis, const RobotStage& stage,
                                       const RobotJobOptions& ro) {
  const int outside = stage.status_counts[static_cast<int>(PointStatus::kOutsideJointLimits)];
  const int analysed = analysis.status_counts[static_cast<int>(SurfaceStatus::kOk)];
  if (outside == 0 || outside * 10 < analysed) return {};
  const RobotModel& r = ro.robot;
  std::array<int, 6> by_joint{};
  for (size_t v = 0; v < stage.points.size(); ++v) {
    const PointKinematics& k = stage.points[v];
    if (k.status != PointStatus::kOutsideJointLimits) continue;
    for (int i = 0; i < 6; ++i) by_joint[i] += k.q[i] < r.lower_limit_rad[i] || k.q[i] > r.upper_limit_rad[i];
  }
  std::string joints;
  for (int i = 0; i < 6; ++i) {
    if (by_joint[i] == 0) continue;
    char part[160];
    std::snprintf(part, sizeof part, "%sjoint %d for %d (limits %.0f..%.0f deg)", joints.empty() ? "" : ", ",
                  i + 1, by_joint[i], r.lower_limit_rad[i] * 180 / M_PI, r.upper_limit_rad[i] * 180 / M_PI);
    joints += part;
  }
  const std::string branch = stage.branch >= 0 ? " on branch " + BranchName(stage.branch, r.structure) : "";
  return {Percent(outside, analysed) + " of the points need a joint beyond its limits" + branch + ": " +
          joints +
          "; move or turn the part (--bottom-centre, --rotation-rpy) or try --branch best_per_point"};
}

void RequireSomeOkPoint(const SurfaceAnalysis& analysis, int n, const JobOptions& options) {
  if (analysis.status_counts[static_cast<int>(SurfaceStatus::kOk)] > 0) return;
  const int selected = n - analysis.status_counts[static_cast<int>(SurfaceStatus::kNotSelected)];
  if (selected == 0) {
    throw InputError(options.input,
                     "no point faces the approach direction (within " +
                         std::to_string(static_cast<int>(options.surface.cone_half_angle_deg)) +
                         " deg); try --select all or another --approach");
  }
  throw InputError(options.input, "no point could be fitted (" + std::to_string(selected) +
                                      " selected; too few neighbours or degenerate geometry)");
}

// Position and normal only (what the IK branch count needs), without rebuilding the full frame.
SurfacePointInBase PoseInBase(const MongeFrame& m, const Eigen::Isometry3d& base_from_part) {
  return {base_from_part * m.position_m, base_from_part.linear() * m.normal, Matrix32d::Zero(),
          Matrix32d::Zero()};
}

// most_reached: the branch that reaches most of the analysable points (or of a sample of them).
BranchReach CountReach(const SurfaceAnalysis& analysis, const Eigen::Isometry3d& base_from_part,
                       const RobotJobOptions& ro, const ItemShare& share) {
  std::vector<int> candidates;
  for (int v = 0; v < static_cast<int>(analysis.points.size()); ++v) {
    if (analysis.points[v].status == SurfaceStatus::kOk) candidates.push_back(v);
  }
  candidates = BranchCountSample(std::move(candidates), ro.branch_sample_points);
  // CountBranchReach's steps, the points split between processes (when shared).
  std::vector<std::uint8_t> reached(candidates.size(), 0);
  ShareItems(share, reached.data(), long(reached.size()), [&](long begin, long end) {
    tbb::parallel_for(tbb::blocked_range<long>(begin, end, 256), [&](const tbb::blocked_range<long>& r) {
      for (long i = r.begin(); i != r.end(); ++i) {
        reached[i] = ReachedBranches(
            ro.robot, PoseInBase(analysis.points[candidates[i]].frame, base_from_part), ro.point);
      }
    });
  });
  return TallyBranchReach(reached);
}

// Phase B at every analysable point on `branch` (-1: the best at each point), with progress.
void AnalyzeEveryPoint(const SurfaceAnalysis& analysis, const RobotJobOptions& ro, Branch branch, bool quiet,
                       const ItemShare& share, RobotStage& stage) {
  const int n = static_cast<int>(analysis.points.size());
  stage.points.resize(n);
  if (ro.best_roll) stage.fixed_roll_feed_min_m_s.assign(n, std::nan(""));
  Progress progress("kinematics", quiet);
  std::atomic<long> done{0};
  std::mutex m;
  ShareItems(share, stage.points.data(), n, [&](long begin, long end) {
    tbb::parallel_for(
        tbb::blocked_range<int>(int(begin), int(end), 512), [&](const tbb::blocked_range<int>& r) {
          for (int v = r.begin(); v != r.end(); ++v) {
            const SurfacePoint& sp = analysis.points[v];
            if (sp.status != SurfaceStatus::kOk) {
              stage.points[v].status = sp.status == SurfaceStatus::kNotSelected ? PointStatus::kNotSelected
                                                                                : PointStatus::kFitFailed;
              continue;
            }
            const SurfacePointInBase point = InBase(FullFrame(sp), stage.base_from_part);
            if (!ro.best_roll) {
              stage.points[v] = AnalyzeSurfacePoint(ro.robot, point, branch, ro.point);
              continue;
            }
            const BestRoll best = AnalyzeSurfacePointAtBestRoll(ro.robot, point, branch, ro.point, ro.roll);
            stage.points[v] = best.kinematics;
            stage.points[v].tool_roll_rad = best.tool_roll_rad;
            if (best.fixed.status == PointStatus::kOk)
              stage.fixed_roll_feed_min_m_s[v] = best.fixed.capability.feed_min_m_s;
          }
          const long now = done.fetch_add(r.size()) + r.size();
          std::lock_guard<std::mutex> lock(m);
          progress.Update(now, end - begin);
        });
  });
  // The fixed roll's feeds were computed with the kinematics, block by block: only exchanged here (the
  // blocks are the same for the same n, so there is nothing left to fill).
  if (ro.best_roll) ShareItems(share, stage.fixed_roll_feed_min_m_s.data(), n, [](long, long) {});
  for (const PointKinematics& p : stage.points) ++stage.status_counts[static_cast<int>(p.status)];
}

}  // namespace

SurfacePointInBase InBase(const SurfaceFrame& f, const Eigen::Isometry3d& base_from_part) {
  const Eigen::Matrix3d R = base_from_part.linear();
  return {base_from_part * f.position_m, R * f.normal, R * f.S_v, R * f.S_w};
}

void CheckJobOptions(const JobOptions& options) {
  try {
    options.surface.Check();
    options.glyphs.Check();
    options.cad.Check();
    if (options.tile_points < 0) throw std::invalid_argument("the tile size must be >= 0 points");
    if (!(options.memory_gb >= 0) || !std::isfinite(options.memory_gb))
      throw std::invalid_argument("the memory cap must be >= 0 GB");
    if (options.memory_gb > 0 && options.tile_points > 0)
      throw std::invalid_argument("--memory and --tile-points: give one (the memory cap chooses the tiles)");
    if (options.robot.enabled) {
      options.robot.robot.Check();
      options.robot.point.Check();
      options.robot.roll.Check();
    }
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
}

PartBounds BoundsOf(const std::vector<Eigen::Vector3d>& positions_m) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Eigen::Vector3d& p : positions_m) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  return {lo, hi};
}

namespace {

// --faces names faces of a CAD model that exist.
void CheckFaceSelection(const SurfaceSamples& samples, const JobOptions& options) {
  const std::vector<int>& faces = options.surface.cad_faces;
  if (faces.empty()) return;
  if (samples.cad_face_types.empty()) {
    throw SurfcapError(
        kExitUsage, "--faces: " + options.input + " is not a CAD model (faces are STEP, IGES or BREP faces)");
  }
  const int count = static_cast<int>(samples.cad_face_types.size());
  for (int f : faces) {
    if (f < 0 || f >= count) {
      throw SurfcapError(kExitUsage, "--faces: " + options.input + " has faces 0 to " +
                                         std::to_string(count - 1) + ", not " + std::to_string(f) +
                                         " (surfcap faces lists them)");
    }
  }
}

}  // namespace

SurfaceStage RunSurfaceStage(const SurfaceSamples& samples, const JobOptions& options) {
  CheckFaceSelection(samples, options);
  SurfaceStage stage;
  {
    Progress progress("fitting", options.quiet);
    SurfaceAnalysisOptions surface = options.surface;
    surface.share = options.share;
    const ProgressFn update = [&](long done, long total) { progress.Update(done, total); };
    if (options.tile_points > 0 && !samples.IsMesh()) {
      TiledAnalysisOptions tiling;
      tiling.tile_points = options.tile_points;
      stage.tiles.emplace();
      stage.analysis = AnalyzeSurfaceInTiles(samples, surface, tiling, update, &*stage.tiles);
    } else {
      stage.analysis = AnalyzeSurface(samples, surface, update, &stage.timings);
    }
  }
  stage.warnings = MeshWarnings(stage.analysis);
  if (options.tile_points > 0 && samples.IsMesh())
    stage.warnings.push_back("--tile-points: " + options.input +
                             " is a mesh, analysed whole (tiles are for point clouds)");
  const bool exact_values = !samples.exact.empty() && options.surface.curvature == CurvatureSource::kExact;
  for (std::string& w : StatusWarnings(stage.analysis, samples.VertexCount(), options, exact_values))
    stage.warnings.push_back(std::move(w));
  RequireSomeOkPoint(stage.analysis, samples.VertexCount(), options);
  if (exact_values) {
    SurfaceAnalysisOptions jet = options.surface;
    jet.curvature = CurvatureSource::kJet;
    jet.share = options.share;
    stage.jet_vs_exact = CompareCurvature(AnalyzeSurface(samples, jet), stage.analysis);
  }
  return stage;
}

RobotStage RunRobotStage(const SurfaceAnalysis& analysis, const PartBounds& bounds,
                         const JobOptions& options) {
  const RobotJobOptions& ro = options.robot;
  RobotStage stage;
  const auto t = Clock::now();
  stage.base_from_part = BaseFromPart(ro.placement, bounds.lo, bounds.hi);
  if (ro.branch.policy == BranchPolicy::kNamed) {
    stage.branch = ro.branch.named;
  } else if (ro.branch.policy == BranchPolicy::kMostReached) {
    const auto t_branches = Clock::now();
    stage.reach = CountReach(analysis, stage.base_from_part, ro, options.share);
    stage.branch = stage.reach->most_reached;
    stage.branch_seconds = Seconds(t_branches);
  }
  AnalyzeEveryPoint(analysis, ro, stage.branch, options.quiet, options.share, stage);
  stage.kinematics_seconds = Seconds(t);
  stage.warnings = ReachWarnings(analysis, stage, ro);
  for (std::string& w : LimitWarnings(analysis, stage, ro)) stage.warnings.push_back(std::move(w));
  return stage;
}

}  // namespace surfcap
