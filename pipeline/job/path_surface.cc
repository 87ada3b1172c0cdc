#include "pipeline/job/path_surface.h"

#include <tbb/parallel_for.h>

#include <cstdio>

#include "geometry/paths/chord_refinement.h"
#include "pipeline/io/errors.h"
#include "pipeline/io/input_validation.h"
#include "pipeline/io/load_surface.h"
#include "pipeline/job/job_stages.h"

namespace surfcap {
namespace {

// Each analysed point's jet is fitted on the points within this many spacings (about 45 on a grid;
// SampleJet wants at least 30).
constexpr double kJetRadiusInSpacings = 3.75;

std::vector<SurfaceFrame> Frames(const PathSurface& surface, const SurfaceAnalysis& analysis) {
  std::vector<SurfaceFrame> f;
  for (int v : surface.sample) f.push_back(FullFrame(analysis.points[v]));
  return f;
}

}  // namespace

PathSurface OkSurface(const SurfaceAnalysis& analysis) {
  PathSurface s;
  for (int v = 0; v < static_cast<int>(analysis.points.size()); ++v) {
    if (analysis.points[v].status != SurfaceStatus::kOk) continue;
    s.positions_m.push_back(analysis.points[v].frame.position_m);
    s.normals.push_back(analysis.points[v].frame.normal);
    s.sample.push_back(v);
  }
  s.spacing_m = analysis.median_spacing_m;
  return s;
}

PathFrames::PathFrames(const PathSurface& s, const SurfaceAnalysis& analysis, double radius_m)
    : surface(s),
      frames(Frames(s, analysis)),
      index(s.positions_m, radius_m, false),
      jet_radius_m(kJetRadiusInSpacings * s.spacing_m),
      wide(s.positions_m, jet_radius_m, false),
      jets(s.positions_m.size()) {
  blend.radius_m = radius_m;
}

void PathFrames::FitJetsNear(const std::vector<PathPoint>& points) const {
  std::vector<char> wanted(jets.size(), 0);
  for (const PathPoint& p : points) {
    for (int i : index.AllWithin(p.position_m, blend.radius_m)) wanted[i] = !jets[i];
  }
  std::vector<int> todo;
  for (size_t i = 0; i < wanted.size(); ++i) {
    if (wanted[i]) todo.push_back(static_cast<int>(i));
  }
  tbb::parallel_for(size_t(0), todo.size(), [&](size_t k) {
    jets[todo[k]] = std::make_unique<JetPolynomial>(
        SampleJet(surface.positions_m, surface.normals, wide, todo[k], jet_radius_m));
  });
}

std::vector<const JetPolynomial*> PathFrames::JetPointers() const {
  std::vector<const JetPolynomial*> out;
  for (const auto& j : jets) out.push_back(j.get());
  return out;
}

std::vector<PathPointInBase> PathInBase(std::vector<PathPoint>& points, const PathFrames& frames,
                                        const Eigen::Isometry3d& base_from_part,
                                        const std::vector<double>& feed_m_s, const ExactSurfaceAt& exact) {
  frames.FitJetsNear(points);
  const std::vector<const JetPolynomial*> jets = frames.JetPointers();
  std::vector<SurfaceFrame> f(points.size());
  tbb::parallel_for(size_t(0), points.size(), [&](size_t i) {
    PathPoint& p = points[i];
    const std::optional<SurfaceFrame> blended =
        BlendedJetFrame(p.position_m, frames.frames, jets,
                        frames.index.AllWithin(p.position_m, frames.blend.radius_m), p.nearest, frames.blend);
    f[i] = blended ? *blended : frames.frames[p.nearest];
    if (!blended) f[i].position_m = p.position_m;  // (the nearest point's tangent plane, with its frame)
  });
  if (exact) {
    std::vector<Eigen::Vector3d> at;
    std::vector<int> nearest;
    for (size_t i = 0; i < points.size(); ++i)
      at.push_back(f[i].position_m), nearest.push_back(points[i].nearest);
    const std::vector<std::optional<SurfaceFrame>> on = exact(at, nearest);
    // Taken where it is the surface the blend approximates: near it, facing the same way.
    const double reach_m = frames.blend.radius_m, min_cos = std::cos(20 * M_PI / 180);
    for (size_t i = 0; i < points.size() && i < on.size(); ++i) {
      if (on[i] && (on[i]->position_m - f[i].position_m).norm() <= reach_m &&
          on[i]->normal.dot(f[i].normal) >= min_cos)
        f[i] = *on[i];
    }
  }
  std::vector<PathPointInBase> out(points.size());
  for (size_t i = 0; i < points.size(); ++i) {
    points[i].position_m = f[i].position_m;
    out[i] = {InBase(f[i], base_from_part), points[i].gap_before, i < feed_m_s.size() ? feed_m_s[i] : 0.0};
  }
  return out;
}

// Each point onto the blended surface of the analysed points around it (as PathInBase puts the path's
// points there), with its nearest analysed point; none where no analysed point is near.
std::vector<std::optional<PathPoint>> OntoBlendedSurface(const PathFrames& frames,
                                                         const std::vector<Eigen::Vector3d>& points_m) {
  std::vector<PathPoint> probes(points_m.size());
  for (size_t i = 0; i < points_m.size(); ++i) probes[i].position_m = points_m[i];
  frames.FitJetsNear(probes);
  const std::vector<const JetPolynomial*> jets = frames.JetPointers();
  std::vector<std::optional<PathPoint>> out(points_m.size());
  tbb::parallel_for(size_t(0), points_m.size(), [&](size_t i) {
    const Eigen::Vector3d& p = points_m[i];
    const std::optional<int> nearest = frames.index.Find(p, frames.blend.radius_m);
    if (!nearest) return;
    const std::optional<SurfaceFrame> f = BlendedJetFrame(
        p, frames.frames, jets, frames.index.AllWithin(p, frames.blend.radius_m), *nearest, frames.blend);
    if (!f) return;
    PathPoint on;
    on.position_m = f->position_m;
    on.nearest = *nearest;
    out[i] = on;
  });
  return out;
}

// The points on the surface, with points inserted where a chord between two strays more than the
// tolerance from it (chord_refinement.h).
std::vector<PathPoint> ByChordTolerance(const PathFrames& frames, std::vector<PathPoint> points,
                                        double tolerance_m) {
  const SurfaceProjection onto = [&](const std::vector<Eigen::Vector3d>& p) {
    return OntoBlendedSurface(frames, p);
  };
  std::vector<Eigen::Vector3d> given;
  for (const PathPoint& p : points) given.push_back(p.position_m);
  const std::vector<std::optional<PathPoint>> on = onto(given);  // the chords run between surface points
  for (size_t i = 0; i < points.size(); ++i) {
    if (on[i]) points[i].position_m = on[i]->position_m;
  }
  ChordOptions options;
  options.tolerance_m = tolerance_m;
  return RefineChords(std::move(points), onto, options);
}

ExactSurfaceAt CadFacesOf(const AnalysedPart& part, const PathSurface& surface, const std::string& input) {
  if (!IsCadFormat(part.loaded.info.format) || part.loaded.samples.cad_face.empty()) return {};
  return [&part, &surface, input](const std::vector<Eigen::Vector3d>& points_m,
                                  const std::vector<int>& nearest) {
    std::vector<int> hints;
    for (int k : nearest) hints.push_back(k >= 0 ? part.loaded.samples.cad_face[surface.sample[k]] : -1);
    std::vector<std::optional<SurfaceFrame>> out(points_m.size());
    SurfaceSamples on;
    try {
      on = ProjectOntoCadFile(input, part.loaded.info, points_m, hints);
    } catch (const SurfcapError& e) {  // (read once already: a time-out on a huge part, say)
      std::fprintf(
          stderr,
          "surfcap path: warning: the path stays on the tessellation's blended surface, not on the CAD "
          "faces: %s\n",
          e.what());
      return out;
    }
    for (size_t i = 0; i < points_m.size() && i < on.exact.size(); ++i) {
      const ExactCurvature& e = on.exact[i];
      if (e.defined)
        out[i] = SurfaceFrameFromMonge(on.positions_m[i], e.d1, e.d2, e.normal, e.k1_per_m, e.k2_per_m);
    }
    return out;
  };
}

}  // namespace surfcap
