#include "pipeline/analysis_job.h"

#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>
#include <tbb/task_group.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <future>
#include <iterator>
#include <map>
#include <mutex>
#include <random>
#include <stdexcept>
#include <utility>

#include "geometry/parallel_touch_allocator.h"
#include "pipeline/colormap.h"
#include "pipeline/errors.h"
#include "pipeline/file_io.h"
#include "pipeline/glyphs.h"
#include "pipeline/ply_writer.h"
#include "pipeline/progress.h"
#include "pipeline/text_format.h"
#include "pipeline/top_view.h"

#ifndef SURFCAP_VERSION
#define SURFCAP_VERSION "dev"
#endif

namespace surfcap {

void GlyphOptions::Check() const {
  if (!(spacing_m >= 0) || !(surface_scale >= 0) || !(velocity_scale >= 0) || !std::isfinite(spacing_m) ||
      !std::isfinite(surface_scale) || !std::isfinite(velocity_scale)) {
    throw std::invalid_argument("glyph spacing and scales must be >= 0 (0 = automatic)");
  }
  if (!(width_fraction > 0 && width_fraction < 1))
    throw std::invalid_argument("glyph width fraction must be in (0, 1)");
}

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

std::string BaseName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  std::string name = slash == std::string::npos ? path : path.substr(slash + 1);
  const size_t dot = name.find_last_of('.');
  if (dot != std::string::npos && dot > 0) name = name.substr(0, dot);
  return name.empty() ? "surface" : name;
}

// Per-point value lists (8 MB each at 10^6 points, a dozen of them): first touched in parallel.
using Values = std::vector<double, ParallelTouchAllocator<double>>;

struct Stats {
  double min = 0, median = 0, max = 0;
  int count = 0;
};
/// Reorders v.
Stats StatsOf(Values& v) {
  Stats s;
  s.count = static_cast<int>(v.size());
  if (v.empty()) return s;
  // The element a full sort would put at size / 2, in O(n) (the summary has ten of these at 10^6 points).
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  s.median = v[v.size() / 2];
  const auto [lo, hi] = std::minmax_element(v.begin(), v.end());
  s.min = *lo;
  s.max = *hi;
  return s;
}
// value(v) at every point v with ok[v], 0 elsewhere; in parallel.
template <typename Value>
Values MapValues(const std::vector<bool>& ok, const Value& value) {
  Values out(ok.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, ok.size(), 1 << 14), [&](const tbb::blocked_range<size_t>& r) {
    for (size_t v = r.begin(); v != r.end(); ++v) out[v] = ok[v] ? value(static_cast<int>(v)) : 0.0;
  });
  return out;
}

// value(v) at the points v with ok[v], in index order; gathered in parallel (blocks counted, then
// filled from their offsets).
template <typename Value>
Values OkValues(const std::vector<bool>& ok, const Value& value) {
  constexpr size_t kBlock = 1 << 15;
  const size_t n = ok.size(), blocks = (n + kBlock - 1) / kBlock;
  std::vector<size_t> start(blocks + 1, 0);
  tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
    for (size_t v = b * kBlock; v < std::min(n, (b + 1) * kBlock); ++v) start[b + 1] += ok[v];
  });
  for (size_t b = 0; b < blocks; ++b) start[b + 1] += start[b];
  Values out(start[blocks]);
  tbb::parallel_for(size_t(0), blocks, [&](size_t b) {
    size_t at = start[b];
    for (size_t v = b * kBlock; v < std::min(n, (b + 1) * kBlock); ++v) {
      if (ok[v]) out[at++] = value(static_cast<int>(v));
    }
  });
  return out;
}

// The statistics of value(v) over the points v with ok[v].
template <typename Value>
Stats OkStats(const std::vector<bool>& ok, const Value& value) {
  Values values = OkValues(ok, value);
  return StatsOf(values);
}

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  const size_t k = std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + k, v.end());
  return v[k];
}

std::string StatsJson(const Stats& s) {
  return "{\"count\": " + std::to_string(s.count) + ", \"min\": " + JsonNumber(s.count ? s.min : NAN) +
         ", \"median\": " + JsonNumber(s.count ? s.median : NAN) +
         ", \"max\": " + JsonNumber(s.count ? s.max : NAN) + "}";
}

// Per point, in base axes, the result of Phase B.
struct PointResult {
  PointStatus status = PointStatus::kNotSelected;
  PointKinematics kin;
};

// The surface record of an ok point, moved into the base frame.
SurfacePointInBase InBase(const SurfaceFrame& f, const Eigen::Isometry3d& base_from_part) {
  const Eigen::Matrix3d R = base_from_part.linear();
  return {base_from_part * f.position_m, R * f.normal, R * f.S_v, R * f.S_w};
}

// Position and normal only (what the IK branch count needs), without rebuilding the full frame.
SurfacePointInBase PoseInBase(const MongeFrame& m, const Eigen::Isometry3d& base_from_part) {
  return {base_from_part * m.position_m, base_from_part.linear() * m.normal, Matrix32d::Zero(), Matrix32d::Zero()};
}

PointStatus FromSurface(SurfaceStatus s) {
  return s == SurfaceStatus::kNotSelected ? PointStatus::kNotSelected : PointStatus::kFitFailed;
}

// A coloured copy of the input (mesh or cloud) for one scalar, written into m (whose storage is reused:
// fresh memory is slow to touch on virtual machines).
void FillScalarMesh(PlyMesh& m, const SurfaceSamples& samples, const SurfaceAnalysis& analysis,
                    double metres_per_unit, const Values& value, const std::vector<bool>& ok,
                    ColourMap map, const std::array<double, 2>& range, const std::vector<std::string>& comments) {
  const int n = samples.VertexCount();
  m.positions.resize(n);
  m.normals.resize(n);
  m.colours.resize(n);
  m.quality.resize(n);
  tbb::parallel_for(tbb::blocked_range<int>(0, n, 1 << 14), [&](const tbb::blocked_range<int>& r) {
    for (int v = r.begin(); v != r.end(); ++v) {
      m.positions[v] = (samples.positions_m[v] / metres_per_unit).cast<float>();
      Eigen::Vector3d normal = analysis.points[v].frame.normal;
      if (!normal.allFinite() || !(normal.norm() > 0)) normal = Eigen::Vector3d::UnitZ();
      m.normals[v] = normal.cast<float>();
      if (ok[v]) {
        m.colours[v] = MapColour(map, (value[v] - range[0]) / (range[1] - range[0]));
        m.quality[v] = static_cast<float>(value[v]);
      } else {
        m.colours[v] = kNeutralGrey;
        m.quality[v] = 0.0f;
      }
    }
  });
  m.faces = samples.faces;
  m.comments = comments;
}

// One coloured copy of the input for one scalar, into `mesh`, with the comment lines that tell a
// MeshLab user what they see; returns its colour range (robust percentiles of `ok_values`, the
// values where ok, which it reorders and overwrites).
std::array<double, 2> MakeScalarMap(PlyMesh& mesh, const SurfaceSamples& samples, const SurfaceAnalysis& analysis,
                                    double metres_per_unit, const Values& value, const std::vector<bool>& ok,
                                    Values& ok_values, ColourMap map, const std::string& title,
                                    const std::string& quality, const std::string& value_unit,
                                    const std::string& positions_unit, const std::vector<std::string>& notes) {
  const std::array<double, 2> range = RobustRange(map, ok_values.data(), ok_values.size());
  std::vector<std::string> comments = {
      std::string("surfcap " SURFCAP_VERSION ": ") + title,
      "quality = " + quality + "; positions in " + positions_unit + " (input frame)",
      std::string("colour map ") + ColourMapName(map) + ", range [" + JsonNumber(range[0]) + ", " +
          JsonNumber(range[1]) + "] " + value_unit +
          (map == ColourMap::kCoolWarm ? " (98th percentile of |value|, clipped)"
                                       : " (2nd-98th percentile, clipped; yellow = high)")};
  comments.insert(comments.end(), notes.begin(), notes.end());
  FillScalarMesh(mesh, samples, analysis, metres_per_unit, value, ok, map, range, comments);
  return range;
}

// Writes output files on TBB's threads, a few at a time (two files written side by side fill the
// page cache twice as fast as one), each through a small buffer of its own. Their order in the
// OutputSet is the order they were asked for, whatever the thread count. What a writer reads must
// stay unchanged until Flush().
class ParallelWriter {
 public:
  ParallelWriter(OutputSet& files, int max_pending) : files_(files), max_pending_(std::max(1, max_pending)) {}
  ~ParallelWriter() {
    try {
      tasks_.wait();  // never leave a task running on meshes that are going away
    } catch (...) {
    }
  }
  /// `mesh` as a binary PLY at `path`.
  void Ply(const std::string& path, const PlyMesh& mesh) {
    Run(path, [&mesh](OutputSet& files, int index, std::string& buffer) {
      PlyPieces pieces(mesh);
      files.Write(index, [&]() -> const std::string* { return pieces.Next(buffer) ? &buffer : nullptr; });
    });
  }
  /// What `make` returns, at `path`.
  void File(const std::string& path, std::function<std::string()> make) {
    Run(path, [make = std::move(make)](OutputSet& files, int index, std::string& buffer) {
      buffer = make();
      files.Write(index, buffer);
    });
  }
  /// Waits for every pending file (rethrowing what a writer threw).
  void Flush() {
    tasks_.wait();
    running_ = 0;
  }

 private:
  // Writes output `index` of `files`, using `buffer` (its memory kept from file to file) as it likes.
  using Job = std::function<void(OutputSet& files, int index, std::string& buffer)>;
  void Run(const std::string& path, Job job) {
    if (running_ >= max_pending_) Flush();
    const int index = files_.Open(path);
    std::string* buffer = &buffers_[running_++];
    tasks_.run([this, index, buffer, job = std::move(job)] { job(files_, index, *buffer); });
  }
  OutputSet& files_;
  int max_pending_, running_ = 0;
  std::vector<std::string> buffers_{static_cast<size_t>(max_pending_)};  // one per file in flight, reused
  tbb::task_group tasks_;
};

}  // namespace

JobResult RunJob(const JobOptions& options) {
  const auto t_start = Clock::now();
  try {
    options.surface.Check();
    options.glyphs.Check();
    if (options.robot.enabled) {
      options.robot.robot.Check();
      options.robot.point.Check();
    }
  } catch (const std::invalid_argument& e) {
    throw ConfigError(e.what());
  }
  const int threads =
      options.surface.threads > 0 ? options.surface.threads : tbb::info::default_concurrency();
  JobResult result;
  const std::string name = options.name.empty() ? BaseName(options.input) : options.name;
  const std::string prefix =
      (options.output_dir.empty() ? std::string(".") : options.output_dir) + "/" + name;
  std::map<std::string, double> stage_seconds;

  // 1. Load. The input is read while TBB starts (~1.5 ms on this project's VMs; reading 1 MB ~5 ms).
  auto t = Clock::now();
  std::future<std::string> input_bytes =
      std::async(std::launch::async, [&options] { return ReadWholeFile(options.input); });
  tbb::global_control thread_limit(tbb::global_control::max_allowed_parallelism, threads);
  LoadedSurface loaded = LoadSurface(options.input, input_bytes.get(), options.unit);
  stage_seconds["load"] = Seconds(t);
  result.warnings = loaded.warnings;
  const SurfaceSamples& samples = loaded.samples;
  const double metres_per_unit = MetresPerUnit(options.unit);
  const int n = samples.VertexCount();
  result.points = n;

  // 2. Phase A.
  t = Clock::now();
  SurfaceAnalysis analysis;
  {
    Progress progress("fitting", options.quiet);
    analysis = AnalyzeSurface(samples, options.surface,
                              [&](long done, long total) { progress.Update(done, total); });
  }
  stage_seconds["surface"] = Seconds(t);
  result.surface_counts = analysis.status_counts;
  if (analysis.inconsistent_edge_count > 0) {
    result.warnings.push_back(
        std::to_string(analysis.inconsistent_edge_count) +
        " edges join faces of opposite orientation: the mesh is not consistently oriented, so "
        "the outward side is ambiguous there (faces facing away from the approach are not analysed)");
  }
  if (analysis.non_manifold_edge_count > 0) {
    result.warnings.push_back(std::to_string(analysis.non_manifold_edge_count) +
                              " non-manifold edges (shared by more than two faces) are treated as sharp");
  }
  const int ok_surface = analysis.status_counts[static_cast<int>(SurfaceStatus::kOk)];
  if (ok_surface == 0) {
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

  // Bounding box (part frame, m): for the placement and the glyph spacing.
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Eigen::Vector3d& p : samples.positions_m) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }

  // 3. Phase B.
  ParallelTouchVector<PointResult> points;
  Eigen::Isometry3d base_from_part = options.robot.base_from_part;
  Branch global_branch = -1;
  std::array<int, kBranchCount> branch_reach{};
  int branch_sample_points = 0;  // most_reached: how many points branch_reach counts
  if (options.robot.enabled) {
    t = Clock::now();
    const RobotJobOptions& ro = options.robot;
    if (ro.place_by_bottom_centre) {
      base_from_part = Eigen::Isometry3d::Identity();
      base_from_part.linear() = ro.base_from_part_rotation;
      const Eigen::Vector3d bottom_centre_in_part(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), lo.z());
      base_from_part.translation() =
          ro.bottom_centre_in_base_m - ro.base_from_part_rotation * bottom_centre_in_part;
    }
    points.resize(n);
    for (int v = 0; v < n; ++v) {
      const SurfacePoint& sp = analysis.points[v];
      points[v].status = sp.status == SurfaceStatus::kOk ? PointStatus::kUnreachable : FromSurface(sp.status);
    }
    if (ro.branch_policy == RobotJobOptions::BranchPolicy::kNamed) {
      global_branch = ro.named_branch;
    } else if (ro.branch_policy == RobotJobOptions::BranchPolicy::kMostReached) {
      const auto t_branches = Clock::now();
      // The analysable points, or a random sample of them (RobotJobOptions::branch_sample_points).
      std::vector<int> candidates;
      for (int v = 0; v < n; ++v) {
        if (points[v].status == PointStatus::kUnreachable) candidates.push_back(v);  // = surface ok
      }
      const size_t limit = ro.branch_sample_points > 0 ? static_cast<size_t>(ro.branch_sample_points) : 0;
      if (limit > 0 && candidates.size() > limit) {
        std::vector<int> sample;
        sample.reserve(limit);
        std::mt19937 rng(20240110);  // fixed: the same sample, and so the same branch, every run
        std::sample(candidates.begin(), candidates.end(), std::back_inserter(sample), limit, rng);
        candidates.swap(sample);
      }
      branch_sample_points = static_cast<int>(candidates.size());
      std::vector<std::uint8_t> reached(candidates.size(), 0);  // bit b: branch b reaches the point
      tbb::parallel_for(tbb::blocked_range<size_t>(0, candidates.size(), 256),
                        [&](const tbb::blocked_range<size_t>& r) {
                          for (size_t i = r.begin(); i != r.end(); ++i) {
                            const int v = candidates[i];
                            const auto st = BranchStatuses(
                                ro.robot, PoseInBase(analysis.points[v].frame, base_from_part), ro.point);
                            for (int b = 0; b < kBranchCount; ++b) reached[i] |= (st[b] == PointStatus::kOk) << b;
                          }
                        });
      for (std::uint8_t bits : reached) {
        for (int b = 0; b < kBranchCount; ++b) branch_reach[b] += (bits >> b) & 1;
      }
      global_branch = static_cast<Branch>(std::max_element(branch_reach.begin(), branch_reach.end()) -
                                          branch_reach.begin());
      stage_seconds["branches"] = Seconds(t_branches);  // choosing the branch (part of "kinematics")
    }
    {
      Progress progress("kinematics", options.quiet);
      std::atomic<long> done{0};
      std::mutex m;
      tbb::parallel_for(tbb::blocked_range<int>(0, n, 512), [&](const tbb::blocked_range<int>& r) {
        for (int v = r.begin(); v != r.end(); ++v) {
          if (points[v].status == PointStatus::kNotSelected || points[v].status == PointStatus::kFitFailed)
            continue;
          points[v].kin = AnalyzeSurfacePoint(ro.robot, InBase(FullFrame(analysis.points[v]), base_from_part),
                                              global_branch, ro.point);
          points[v].status = points[v].kin.status;
        }
        const long now = done.fetch_add(r.size()) + r.size();
        std::lock_guard<std::mutex> lock(m);
        progress.Update(now, n);
      });
    }
    for (const PointResult& p : points) ++result.point_counts[static_cast<int>(p.status)];
    stage_seconds["kinematics"] = Seconds(t);
  }

  // 4. Outputs, built in memory, then written atomically.
  t = Clock::now();
  OutputSet files(options.output_dir, options.input);
  const std::string unit = LengthUnitName(options.unit);
  std::vector<bool> surface_ok(n);
  for (int v = 0; v < n; ++v) surface_ok[v] = analysis.points[v].status == SurfaceStatus::kOk;
  const auto frame = [&](int v) -> const MongeFrame& { return analysis.points[v].frame; };
  const Values H = MapValues(surface_ok, [&](int v) { return frame(v).mean_curvature_per_m; });
  const Values K = MapValues(surface_ok, [&](int v) { return frame(v).gauss_curvature_per_m2; });
  // The ok values of H and K give the summary's statistics first (StatsOf reorders them), then
  // their maps' colour ranges (which overwrite them).
  Values ok_H = OkValues(surface_ok, [&](int v) { return H[v]; });
  Values ok_K = OkValues(surface_ok, [&](int v) { return K[v]; });
  Stats H_stats, K_stats, k1_stats, k2_stats;
  tbb::parallel_invoke([&] { H_stats = StatsOf(ok_H); }, [&] { K_stats = StatsOf(ok_K); },
                       [&] { k1_stats = OkStats(surface_ok, [&](int v) { return frame(v).k1_per_m; }); },
                       [&] { k2_stats = OkStats(surface_ok, [&](int v) { return frame(v).k2_per_m; }); });
  const std::string convention =
      "curvature sign: H > 0 where the surface curves towards the outward normal (a valley), H < 0 on a bump";
  ParallelWriter writer(files, threads);
  PlyMesh curvature_mesh, gauss_mesh, surface_glyphs, velocity_mesh, feed_mesh, ellipses, verification;
  std::array<double, 2> H_range{}, cap_range{}, feed_range{};
  {
    H_range = MakeScalarMap(curvature_mesh, samples, analysis, metres_per_unit, H, surface_ok, ok_H,
                            ColourMap::kCoolWarm, "mean curvature H", "H in 1/m", "1/m", unit,
                            {convention, "grey = not analysed (see NAME_points.csv status)"});
    writer.Ply(prefix + "_curvature.ply", curvature_mesh);
    MakeScalarMap(gauss_mesh, samples, analysis, metres_per_unit, K, surface_ok, ok_K, ColourMap::kCoolWarm,
                  "Gauss curvature K", "K in 1/m^2", "1/m^2", unit, {"grey = not analysed"});
    writer.Ply(prefix + "_gauss.ply", gauss_mesh);
  }

  // Glyph placement (shared by every glyph file so that they overlay).
  const Eigen::Vector3d extent = hi - lo;
  const double spacing_m = options.glyphs.spacing_m > 0 ? options.glyphs.spacing_m : extent.maxCoeff() / 20;
  const double width_m = options.glyphs.width_fraction * spacing_m;
  const double lift_m = 0.5 * width_m;
  const std::vector<int> glyph_points =
      EvenlySpacedSubset(samples.positions_m, surface_ok, spacing_m, options.surface.approach);
  double surface_scale = options.glyphs.surface_scale;
  if (surface_scale == 0) {
    std::vector<double> k;
    for (int v : glyph_points) {
      const auto& f = analysis.points[v].frame;
      k.push_back(std::max(std::abs(f.k1_per_m), std::abs(f.k2_per_m)));
    }
    // The 90th percentile of the glyphs' largest semi-axis fills 0.45 spacing: big ones barely touch.
    const double k90 = Percentile(k, 0.9);
    surface_scale = k90 > 0 ? 0.45 * spacing_m / k90 : 1e-3;
  }
  {
    PlyMesh& glyphs = surface_glyphs;
    glyphs.comments = {"surfcap " SURFCAP_VERSION ": surface velocity ellipses (paper Figs. 5-7)",
                       "omega = S_C v for unit tangent v: semi-axes |k2| along d1 and |k1| along d2",
                       "scale " + JsonNumber(surface_scale) + " m per 1/m; positions in " + unit};
    for (int v : glyph_points) {
      const MongeFrame& f = analysis.points[v].frame;
      // S_C v for v = cos t d1 + sin t d2 is -k1 cos t d2 + k2 sin t d1: an ellipse in the tangent plane.
      const Eigen::Vector3d a = -f.k1_per_m * f.d2 * surface_scale, b = f.k2_per_m * f.d1 * surface_scale;
      AddEllipseRibbon(glyphs, f.position_m / metres_per_unit, a / metres_per_unit, b / metres_per_unit,
                       f.normal, width_m / metres_per_unit, lift_m / metres_per_unit, {20, 20, 20, 255});
    }
    writer.Ply(prefix + "_surface_ellipses.ply", surface_glyphs);
  }
  // Pictures are top views along the approach direction, each rendered as soon as its meshes exist,
  // so that the meshes can go before the next ones are built (at 10^6 vertices each is ~56 MB).
  TopViewOptions view;
  view.view_direction = -options.surface.approach;
  if (options.write_png) {
    view.map = ColourMap::kCoolWarm;
    view.range = H_range;
    view.caption = name + ": mean curvature H (1/m), surface velocity ellipses";
    writer.File(prefix + "_curvature.png",
                [&, view] { return RenderTopView(curvature_mesh, {&surface_glyphs}, view); });
  }
  writer.Flush();
  surface_glyphs = PlyMesh();
  // The velocity and feed maps reuse the curvature and Gauss meshes' storage.
  velocity_mesh = std::move(curvature_mesh);
  feed_mesh = std::move(gauss_mesh);

  std::vector<bool> robot_ok(n, false);
  Stats cap_stats, minor_stats, major_stats, feed_min_stats, feed_max_stats, sigma_stats;
  double velocity_scale = options.glyphs.velocity_scale;
  double worst_verification = 0;
  if (options.robot.enabled) {
    for (int v = 0; v < n; ++v) robot_ok[v] = points[v].status == PointStatus::kOk;
    const auto capability = [&](int v) -> const Capability& { return points[v].kin.capability; };
    const Values cap = MapValues(robot_ok, [&](int v) { return capability(v).capability_m_s; });
    const Values feed = MapValues(robot_ok, [&](int v) { return capability(v).feed_min_m_s; });
    // As for H and K: statistics first, then the colour ranges.
    Values ok_cap = OkValues(robot_ok, [&](int v) { return cap[v]; });
    Values ok_feed_min = OkValues(robot_ok, [&](int v) { return feed[v]; });
    tbb::parallel_invoke([&] { cap_stats = StatsOf(ok_cap); }, [&] { feed_min_stats = StatsOf(ok_feed_min); },
                         [&] { minor_stats = OkStats(robot_ok, [&](int v) { return capability(v).minor_m_s; }); },
                         [&] { major_stats = OkStats(robot_ok, [&](int v) { return capability(v).major_m_s; }); },
                         [&] { feed_max_stats = OkStats(robot_ok, [&](int v) { return capability(v).feed_max_m_s; }); },
                         [&] { sigma_stats = OkStats(robot_ok, [&](int v) { return points[v].kin.sigma_min_J; }); });
    const std::string robot_note = "robot " + options.robot.robot.name + "; grey = not ok (see status)";
    cap_range = MakeScalarMap(velocity_mesh, samples, analysis, metres_per_unit, cap, robot_ok, ok_cap,
                              ColourMap::kViridis, "velocity capability (paper Fig. 10)",
                              "mean semi-axis of the J_C# ellipse, m/s per rad/s of joint-speed 2-norm",
                              "m/s per rad/s", unit, {robot_note});
    writer.Ply(prefix + "_velocity.ply", velocity_mesh);
    feed_range = MakeScalarMap(feed_mesh, samples, analysis, metres_per_unit, feed, robot_ok, ok_feed_min,
                               ColourMap::kViridis,
                               "feed safe in every tangent direction",
                               "min over directions u of 1/||W^-1 J_C# u||_inf, m/s, W = joint speed limits",
                               "m/s", unit, {robot_note});
    writer.Ply(prefix + "_feed.ply", feed_mesh);
    const std::vector<int> vel_points =
        EvenlySpacedSubset(samples.positions_m, robot_ok, spacing_m, options.surface.approach);
    if (velocity_scale == 0) {
      std::vector<double> major;
      for (int v : vel_points) major.push_back(points[v].kin.capability.major_m_s);
      const double major90 = Percentile(major, 0.9);
      velocity_scale = major90 > 0 ? 0.45 * spacing_m / major90 : 0.05;
    }
    const Eigen::Matrix3d part_from_base = base_from_part.linear().transpose();
    ellipses.comments = {"surfcap " SURFCAP_VERSION ": manipulability ellipses of J_C# (paper Figs. 8-9)",
                         "semi-axes 1/sigma_i (m/s per rad/s) times scale " + JsonNumber(velocity_scale) +
                             " m per (m/s); positions in " + unit};
    verification.comments = {"surfcap " SURFCAP_VERSION ": verification vectors of eq. 68 (paper Fig. 11)",
                             "8 directions per ellipse, length 1/||J_C# u|| times scale " +
                                 JsonNumber(velocity_scale) + "; they end on the ellipses"};
    for (int v : vel_points) {
      const PointKinematics& k = points[v].kin;
      const MongeFrame& f = analysis.points[v].frame;
      const Eigen::Vector3d minor = part_from_base * k.ellipse.minor_axis,
                            major = part_from_base * k.ellipse.major_axis;
      const Eigen::Vector3d a = minor * k.ellipse.minor_m_s() * velocity_scale;
      const Eigen::Vector3d b = major * k.ellipse.major_m_s() * velocity_scale;
      const Eigen::Vector3d c = f.position_m / metres_per_unit;
      AddEllipseRibbon(ellipses, c, a / metres_per_unit, b / metres_per_unit, f.normal,
                       width_m / metres_per_unit, lift_m / metres_per_unit, {20, 20, 20, 255});
      for (int j = 0; j < 8; ++j) {
        const double phi = j * M_PI / 4;
        const Eigen::Vector3d u_base =
            std::cos(phi) * k.ellipse.major_axis + std::sin(phi) * k.ellipse.minor_axis;
        const double speed = SpeedAlongDirection(k.JC, u_base);  // eq. 68
        // Distance of the tip from the ellipse, relative: (x/a)^2 + (y/b)^2 - 1 with x, y in the axes.
        const double x = speed * std::cos(phi) / k.ellipse.major_m_s(),
                     y = speed * std::sin(phi) / k.ellipse.minor_m_s();
        worst_verification = std::max(worst_verification, std::abs(x * x + y * y - 1));
        const Eigen::Vector3d tip = c + (part_from_base * u_base) * speed * velocity_scale / metres_per_unit;
        AddSegmentRibbon(verification, c, tip, f.normal, 0.5 * width_m / metres_per_unit,
                         2 * lift_m / metres_per_unit, {255, 160, 200, 255});
      }
    }
    writer.Ply(prefix + "_velocity_ellipses.ply", ellipses);
    writer.Ply(prefix + "_verification.ply", verification);
  }

  if (options.write_png) {
    if (options.robot.enabled) {
      view.map = ColourMap::kViridis;
      view.range = cap_range;
      view.caption = name + ": velocity capability (m/s per rad/s), J_C# ellipses and eq. 68 vectors";
      writer.File(prefix + "_velocity.png",
                  [&, view] { return RenderTopView(velocity_mesh, {&ellipses, &verification}, view); });
      view.range = feed_range;
      view.caption = name + ": feed safe in every direction under the joint speed limits (m/s)";
      writer.File(prefix + "_feed.png", [&, view] { return RenderTopView(feed_mesh, {}, view); });
    }
  }

  // The coloured meshes are not needed any more: free them before the table is built.
  writer.Flush();
  velocity_mesh = feed_mesh = ellipses = verification = PlyMesh();

  // The per-point table.
  double table_mb = 0;
  if (options.write_table) {
    const auto t_table = Clock::now();
    std::string csv;
    csv +=
        "vertex,status,surface_status,k1,k2,H,K,part_x_m,part_y_m,part_z_m,part_nx,part_ny,part_nz,"
        "part_d1x,part_d1y,part_d1z,part_d2x,part_d2y,part_d2z,"
        "r_u_x,r_u_y,r_u_z,r_v_x,r_v_y,r_v_z,r_uu_x_per_m,r_uu_y_per_m,r_uu_z_per_m,r_uv_x_per_m,r_uv_y_per_"
        "m,"
        "r_uv_z_per_m,r_vv_x_per_m,r_vv_y_per_m,r_vv_z_per_m,E,F,G,L_per_m,M_per_m,N_per_m,"
        "W00_per_m,W01_per_m,W10_per_m,W11_per_m,Sv00,Sv01,Sv10,Sv11,Sv20,Sv21,"
        "Svp00,Svp01,Svp02,Svp10,Svp11,Svp12,Sw00_per_m,Sw01_per_m,Sw10_per_m,Sw11_per_m,Sw20_per_m,Sw21_per_"
        "m,"
        "SC00_per_m,SC01_per_m,SC02_per_m,SC10_per_m,SC11_per_m,SC12_per_m,SC20_per_m,SC21_per_m,SC22_per_m,"
        "fit_condition,pca_ratio,neighbours";
    if (options.robot.enabled) {
      csv += ",px,py,pz,nx,ny,nz,q1,q2,q3,q4,q5,q6,branch";
      for (int i = 0; i < 6; ++i) {
        for (int j = 0; j < 3; ++j) csv += ",jc_" + std::to_string(i) + std::to_string(j);
      }
      csv +=
          ",sigma1,sigma2,major_x,major_y,major_z,minor_x,minor_y,minor_z,capability,minor_m_s,major_m_s,"
          "feed_min,feed_max,feed_max_x,feed_max_y,feed_max_z,sigma_min_J";
    }
    csv += '\n';
    // Rows are formatted in parallel, in blocks that keep their order (deterministic), a round of
    // blocks at a time, each round written before the next is formatted: the table (~2 KB per row)
    // never sits in memory whole.
    constexpr int kRowsPerBlock = 2048, kBlocksPerRound = 16;
    const int blocks = (n + kRowsPerBlock - 1) / kRowsPerBlock;
    auto format_block = [&](int block, std::string& csv) {
      csv.reserve(static_cast<size_t>(kRowsPerBlock) * (options.robot.enabled ? 2200 : 1400));
      auto put = [&csv](double v) {
        csv += ',';
        AppendNumber(csv, v);
      };
      auto put3 = [&](const Eigen::Vector3d& v) {
        for (int k = 0; k < 3; ++k) put(v[k]);
      };
      for (int v = block * kRowsPerBlock; v < std::min(n, (block + 1) * kRowsPerBlock); ++v) {
        const SurfacePoint& sp = analysis.points[v];
        AppendNumber(csv, static_cast<long>(v));
        csv += ',';
        csv += options.robot.enabled ? PointStatusName(points[v].status)
                                     : (sp.status == SurfaceStatus::kOk                       ? "ok"
                                        : FromSurface(sp.status) == PointStatus::kNotSelected ? "not_selected"
                                                                                              : "fit_failed");
        csv += ',';
        csv += SurfaceStatusName(sp.status);
        const bool ok = sp.status == SurfaceStatus::kOk;
        const SurfaceFrame f = FullFrame(sp);  // rebuilt per row (SurfacePoint keeps the Monge frame only)
        const double nan = NAN;
        put(ok ? f.k1_per_m : nan);
        put(ok ? f.k2_per_m : nan);
        put(ok ? f.mean_curvature_per_m : nan);
        put(ok ? f.gauss_curvature_per_m2 : nan);
        put3(f.position_m);
        if (ok) {
          put3(f.normal);
          put3(f.d1);
          put3(f.d2);
          put3(f.r_u);
          put3(f.r_v);
          put3(f.r_uu);
          put3(f.r_uv);
          put3(f.r_vv);
          for (double x : {f.E, f.F, f.G, f.L, f.M, f.N}) put(x);
          for (int i = 0; i < 2; ++i) {
            for (int j = 0; j < 2; ++j) put(f.weingarten(i, j));
          }
          for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 2; ++j) put(f.S_v(i, j));
          }
          for (int i = 0; i < 2; ++i) {
            for (int j = 0; j < 3; ++j) put(f.S_v_pinv(i, j));
          }
          for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 2; ++j) put(f.S_w(i, j));
          }
          for (int i = 0; i < 3; ++i) {
            for (int j = 0; j < 3; ++j) put(f.S_C(i, j));
          }
        } else {
          csv.append(3 * 8 + 6 + 4 + 6 + 6 + 6 + 9, ',');
        }
        put(sp.fit_condition);
        put(sp.pca_ratio);
        csv += ',';
        AppendNumber(csv, static_cast<long>(sp.neighbour_count));
        if (options.robot.enabled) {
          const PointResult& pr = points[v];
          const PointKinematics& k = pr.kin;
          const bool has_pose = ok;
          if (has_pose) {
            put3(base_from_part * f.position_m);
            put3(base_from_part.linear() * f.normal);
          } else {
            csv.append(6, ',');
          }
          if (k.branch >= 0) {
            for (int i = 0; i < 6; ++i) put(k.q[i]);
            csv += ',';
            csv += BranchName(k.branch);
          } else {
            csv.append(7, ',');
          }
          if (pr.status == PointStatus::kOk) {
            for (int i = 0; i < 6; ++i) {
              for (int j = 0; j < 3; ++j) put(k.JC(i, j));
            }
            put(k.ellipse.sigma1);
            put(k.ellipse.sigma2);
            put3(k.ellipse.major_axis);
            put3(k.ellipse.minor_axis);
            const Capability& c = k.capability;
            for (double x : {c.capability_m_s, c.minor_m_s, c.major_m_s, c.feed_min_m_s, c.feed_max_m_s})
              put(x);
            put3(c.feed_max_direction);
            put(k.sigma_min_J);
          } else {
            csv.append(18 + 2 + 6 + 5 + 3, ',');
            if (k.branch >= 0) {
              put(k.sigma_min_J);
            } else {
              csv += ',';
            }
          }
        }
        csv += '\n';
      }
    };
    std::vector<std::string> round;
    size_t in_round = 0;
    int next_block = -1;  // -1: the header first
    files.Add(prefix + "_points.csv", [&]() -> const std::string* {
      if (next_block < 0) {
        next_block = 0;
        table_mb += csv.size() / 1e6;
        return &csv;
      }
      if (in_round == round.size()) {
        if (next_block >= blocks) return nullptr;
        round.assign(std::min(kBlocksPerRound, blocks - next_block), std::string());
        tbb::parallel_for(0, static_cast<int>(round.size()),
                          [&](int i) { format_block(next_block + i, round[i]); });
        next_block += static_cast<int>(round.size());
        in_round = 0;
      }
      table_mb += round[in_round].size() / 1e6;
      return &round[in_round++];
    });
    stage_seconds["table"] = Seconds(t_table);  // formatting and writing NAME_points.csv (part of "encode")
  }
  stage_seconds["encode"] = Seconds(t);

  // The summary.
  const auto surface_stats = [&](const char* key, const Stats& stats) {
    return std::string("    ") + JsonString(key) + ": " + StatsJson(stats);
  };
  std::string json = "{\n";
  json += "  \"surfcap_version\": " + JsonString(SURFCAP_VERSION) + ",\n";
  json += "  \"command_line\": " + JsonString(options.command_line) + ",\n";
  json += "  \"input\": {\"file\": " + JsonString(options.input) +
          ", \"format\": " + JsonString(InputFormatName(loaded.info.format)) +
          ", \"unit\": " + JsonString(unit) + ", \"points\": " + std::to_string(n) +
          ", \"faces\": " + std::to_string(samples.faces.size()) +
          ", \"median_spacing_m\": " + JsonNumber(analysis.median_spacing_m) +
          ", \"sheets\": " + std::to_string(analysis.sheet_count) +
          ", \"sharp_edges\": " + std::to_string(analysis.sharp_edge_count) +
          ", \"non_manifold_edges\": " + std::to_string(analysis.non_manifold_edge_count) +
          ", \"inconsistently_oriented_edges\": " + std::to_string(analysis.inconsistent_edge_count) + "},\n";
  const SurfaceAnalysisOptions& so = options.surface;
  json +=
      "  \"surface_options\": {\"jet_degree\": " + std::to_string(so.jet_degree) +
      ", \"neighbours\": " + std::to_string(so.neighbours) + ", \"radius_m\": " + JsonNumber(so.radius_m) +
      ", \"selection\": " + JsonString(so.selection == Selection::kAll ? "all" : "cone") +
      ", \"cone_half_angle_deg\": " + JsonNumber(so.cone_half_angle_deg) + ", \"approach\": [" +
      JsonNumber(so.approach.x()) + ", " + JsonNumber(so.approach.y()) + ", " + JsonNumber(so.approach.z()) +
      "], \"sharp_edge_angle_deg\": " + JsonNumber(so.sharp_edge_angle_deg) +
      ", \"max_condition\": " + JsonNumber(so.max_condition) +
      ", \"max_pca_ratio\": " + JsonNumber(so.max_pca_ratio) + "},\n";
  json += "  \"surface_status_counts\": {";
  for (int s = 0; s < kSurfaceStatusCount; ++s) {
    json += std::string(s ? ", " : "") + JsonString(SurfaceStatusName(static_cast<SurfaceStatus>(s))) + ": " +
            std::to_string(analysis.status_counts[s]);
  }
  json += "},\n  \"surface_maps\": {\n" + surface_stats("H_per_m", H_stats) + ",\n" +
          surface_stats("K_per_m2", K_stats) + ",\n" + surface_stats("k1_per_m", k1_stats) + ",\n" +
          surface_stats("k2_per_m", k2_stats) + "\n  },\n";
  json += "  \"glyphs\": {\"spacing_m\": " + JsonNumber(spacing_m) +
          ", \"surface_points\": " + std::to_string(glyph_points.size()) +
          ", \"surface_scale_m_per_per_m\": " + JsonNumber(surface_scale);
  if (options.robot.enabled) json += ", \"velocity_scale_m_per_m_s\": " + JsonNumber(velocity_scale);
  json += "},\n";
  if (options.robot.enabled) {
    const RobotModel& r = options.robot.robot;
    json += "  \"robot\": {\"model\": " + JsonString(r.name) + ", \"tcp_in_flange_m\": [" +
            JsonNumber(r.flange_from_tcp.translation().x()) + ", " +
            JsonNumber(r.flange_from_tcp.translation().y()) + ", " +
            JsonNumber(r.flange_from_tcp.translation().z()) + "], \"max_speed_rad_s\": [";
    for (int i = 0; i < 6; ++i) json += std::string(i ? ", " : "") + JsonNumber(r.max_speed_rad_s[i]);
    json += "], \"base_from_part\": [";
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j)
        json += std::string(i || j ? ", " : "") + JsonNumber(base_from_part.matrix()(i, j));
    }
    json +=
        "], \"branch_policy\": " +
        JsonString(options.robot.branch_policy == RobotJobOptions::BranchPolicy::kMostReached ? "most_reached"
                   : options.robot.branch_policy == RobotJobOptions::BranchPolicy::kNamed     ? "named"
                                                                                          : "best_per_point");
    if (global_branch >= 0) json += ", \"branch\": " + JsonString(BranchName(global_branch));
    json += ", \"singular_threshold\": " + JsonNumber(options.robot.point.singular_threshold) +
            ", \"roll_reference\": [" + JsonNumber(options.robot.point.roll_reference_in_base.x()) + ", " +
            JsonNumber(options.robot.point.roll_reference_in_base.y()) + ", " +
            JsonNumber(options.robot.point.roll_reference_in_base.z()) + "]";
    if (options.robot.branch_policy == RobotJobOptions::BranchPolicy::kMostReached) {
      json += ", \"points_reached_per_branch\": {";
      for (int b = 0; b < kBranchCount; ++b) {
        json +=
            std::string(b ? ", " : "") + JsonString(BranchName(b)) + ": " + std::to_string(branch_reach[b]);
      }
      json += "}, \"branch_sample_points\": " + std::to_string(branch_sample_points);
    }
    json += "},\n  \"status_counts\": {";
    for (int s = 0; s < kPointStatusCount; ++s) {
      json += std::string(s ? ", " : "") + JsonString(PointStatusName(static_cast<PointStatus>(s))) + ": " +
              std::to_string(result.point_counts[s]);
    }
    json += "},\n  \"robot_maps\": {\n" + surface_stats("capability_m_s", cap_stats) + ",\n" +
            surface_stats("minor_m_s", minor_stats) + ",\n" + surface_stats("major_m_s", major_stats) + ",\n" +
            surface_stats("feed_min_m_s", feed_min_stats) + ",\n" +
            surface_stats("feed_max_m_s", feed_max_stats) + ",\n" + surface_stats("sigma_min_J", sigma_stats) +
            "\n  },\n";
    json += "  \"verification_worst_relative_misfit\": " + JsonNumber(worst_verification) + ",\n";
  }
  json += "  \"warnings\": [";
  for (size_t i = 0; i < result.warnings.size(); ++i)
    json += std::string(i ? ", " : "") + JsonString(result.warnings[i]);
  json += "],\n  \"files\": [";
  for (size_t i = 0; i < files.paths().size(); ++i)
    json += std::string(i ? ", " : "") + JsonString(files.paths()[i]);
  json += "],\n  \"seconds\": {";
  stage_seconds["total_before_write"] = Seconds(t_start);
  bool first = true;
  for (const auto& [stage, sec] : stage_seconds) {
    json += std::string(first ? "" : ", ") + JsonString(stage) + ": " + JsonNumber(sec);
    first = false;
  }
  const double elapsed = Seconds(t_start);
  json += "},\n  \"points_per_second\": " + JsonNumber(n / std::max(elapsed, 1e-9));
  if (options.write_table) {
    json += ",\n  \"table_mb\": " + JsonNumber(table_mb) +
            ", \"table_mb_per_s\": " + JsonNumber(table_mb / std::max(stage_seconds["table"], 1e-9));
  }
  json += "\n}\n";
  files.Add(prefix + "_summary.json", std::move(json));

  t = Clock::now();
  files.Commit();
  const std::vector<std::string> written = files.paths();
  result.files = written;
  stage_seconds["write"] = Seconds(t);
  result.stage_seconds = stage_seconds;
  const double surface_cpu = analysis.neighbourhood_cpu_s + analysis.fit_cpu_s;
  result.neighbourhood_share = surface_cpu > 0 ? analysis.neighbourhood_cpu_s / surface_cpu : 0;
  result.surface_setup_s = analysis.setup_s;
  result.seconds_total = Seconds(t_start);
  return result;
}

}  // namespace surfcap
