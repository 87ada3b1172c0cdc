#include "pipeline/outputs/scalar_map.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "pipeline/io/text_format.h"

#ifndef SURFCAP_VERSION
#define SURFCAP_VERSION "dev"
#endif

namespace surfcap {
namespace {

void FillScalarMesh(PlyMesh& m, const MapSources& sources, const Values& value, const std::vector<bool>& ok,
                    ColourMap map, const std::array<double, 2>& range,
                    const std::vector<std::string>& comments) {
  const SurfaceSamples& samples = sources.samples;
  const SurfaceAnalysis& analysis = sources.analysis;
  const double metres_per_unit = sources.metres_per_unit;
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

}  // namespace

GlyphLayout LayOutGlyphs(const GlyphOptions& options, const Eigen::Vector3d& extent_m) {
  GlyphLayout g;
  g.spacing_m = options.spacing_m > 0 ? options.spacing_m : extent_m.maxCoeff() / 20;
  g.width_m = options.width_fraction * g.spacing_m;
  g.lift_m = 0.5 * g.width_m;
  return g;
}

double CurvatureColourFloor(const Eigen::Vector3d& extent_m) {
  const double diagonal = extent_m.norm();
  return diagonal > 0 ? 1 / (100 * diagonal) : 0;
}

std::array<double, 2> MakeScalarMap(PlyMesh& mesh, const MapSources& sources, const Values& value,
                                    const std::vector<bool>& ok, Values& ok_values, ColourMap map,
                                    const ScalarMapText& text) {
  const std::array<double, 2> range =
      RobustRange(map, ok_values.data(), ok_values.size(), 0.98, text.min_half_range);
  std::vector<std::string> comments = {
      std::string("surfcap " SURFCAP_VERSION ": ") + text.title,
      "quality = " + text.quality + "; positions in " + sources.unit + " (input frame)",
      std::string("colour map ") + ColourMapName(map) + ", range [" + JsonNumber(range[0]) + ", " +
          JsonNumber(range[1]) + "] " + text.value_unit +
          (map == ColourMap::kCoolWarm ? " (98th percentile of |value| or the part's floor, clipped)"
                                       : " (2nd-98th percentile, clipped; yellow = high)")};
  comments.insert(comments.end(), text.notes.begin(), text.notes.end());
  FillScalarMesh(mesh, sources, value, ok, map, range, comments);
  return range;
}

}  // namespace surfcap
