#include "pipeline/outputs/summary.h"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "pipeline/io/json_format.h"

#ifndef SURFCAP_VERSION
#define SURFCAP_VERSION "dev"
#endif

namespace surfcap {
namespace {

using Json = nlohmann::ordered_json;

Json StatsJson(const Stats& s) {
  const double nan = NAN;  // written as null
  return {{"count", s.count},
          {"min", s.count ? s.min : nan},
          {"median", s.count ? s.median : nan},
          {"max", s.count ? s.max : nan}};
}

Json Vector(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json InputJson(const SummaryInputs& in) {
  const SurfaceAnalysis& a = in.analysis;
  return {{"file", in.input_file},
          {"format", in.input_format},
          {"unit", in.unit},
          {"points", in.points},
          {"faces", in.faces},
          {"size_m", Vector(in.size_m)},
          {"median_spacing_m", a.median_spacing_m},
          {"sheets", a.sheet_count},
          {"sharp_edges", a.sharp_edge_count},
          {"smooth_edges", a.smooth_edge_count},
          {"near_sharp_edges", a.near_sharp_edge_count},
          {"crease_continuations", a.crease_continuation_count},
          {"non_manifold_edges", a.non_manifold_edge_count},
          {"inconsistently_oriented_edges", a.inconsistent_edge_count}};
}

// The neighbourhood each fit actually used: every point within the radius (as set, or as the
// preset's multiple of the measured spacing), mesh rings, or the nearest points of a cloud.
// What scale selection did: the base neighbourhood above is where it kept the base patch.
Json ScaleSelectionJson(const SurfaceAnalysisOptions& so, const SurfaceAnalysis& analysis) {
  return {{"pilots", analysis.scale_pilot_count},
          {"pilot_cell_in_spacings", so.pilot_cell_in_spacings},
          {"interval_half_width", so.scale.interval_half_width},
          {"steps", so.scale.steps},
          {"points_per_fit", so.scale.points_per_fit},
          {"shared_jets", analysis.scale_shared_jet_count},
          {"points_on_selected_patches", analysis.scale_selected_count},
          {"selected_radius_median_m", analysis.selected_radius_median_m},
          {"selected_radius_p95_m", analysis.selected_radius_p95_m}};
}

Json NeighbourhoodJson(const SurfaceAnalysisOptions& so, const SurfaceAnalysis& analysis, bool mesh) {
  if (analysis.radius_m > 0) {
    Json j = {{"kind", "radius"}, {"radius_m", analysis.radius_m}};
    if (so.radius_m <= 0) j["radius_in_spacings"] = so.radius_in_spacings;
    j["max_points"] = so.max_radius_points;
    if (mesh) j["same_sheet_only"] = true;
    return j;
  }
  Json j = mesh ? Json{{"kind", "mesh_rings"},
                       {"min_points", so.neighbours},
                       {"max_points", so.max_neighbours},
                       {"max_patch_normal_angle_deg", so.max_patch_normal_angle_deg}}
                : Json{{"kind", "nearest"}, {"points", so.neighbours}};
  if (so.select_scale) j["scale_selection"] = ScaleSelectionJson(so, analysis);
  return j;
}

Json SurfaceOptionsJson(const SurfaceAnalysisOptions& so, const SurfaceAnalysis& analysis, bool mesh) {
  Json j = {{"jet_degree", so.jet_degree},
            {"neighbourhood", NeighbourhoodJson(so, analysis, mesh)},
            {"selection", SelectionName(so.selection)},
            {"cone_half_angle_deg", so.cone_half_angle_deg},
            {"approach", Vector(so.approach)},
            {"sharp_edge_angle_deg", so.sharp_edge_angle_deg},
            {"max_condition", so.max_condition},
            {"max_pca_ratio", so.max_pca_ratio}};
  // Meshes: the primitives recognised where the facets are coarse, and the ok points on them.
  if (mesh) {
    j["primitives"] = {{"recognise", so.recognise_primitives},
                       {"found", analysis.primitive_count},
                       {"points", analysis.primitive_point_count},
                       {"tolerance_m", analysis.primitive_tolerance_m}};
  }
  return j;
}

Json RobotJson(const RobotSummary& r) {
  Json speeds = Json::array(), pose = Json::array();
  for (double s : r.robot.max_speed_rad_s) speeds.push_back(s);
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) pose.push_back(r.base_from_part.matrix()(i, j));
  }
  Json j = {{"model", r.robot.name},
            {"structure", RobotStructureName(r.robot.structure)},
            {"tcp_in_flange_m", Vector(r.robot.flange_from_tcp.translation())},
            {"max_speed_rad_s", speeds},
            {"base_from_part", pose},
            {"branch_policy", BranchPolicyName(r.branch_setting.policy)}};
  if (r.branch >= 0) j["branch"] = BranchName(r.branch, r.robot.structure);
  j["singular_threshold"] = r.point.singular_threshold;
  j["roll_reference"] = Vector(r.point.roll_reference_in_base);
  if (r.point.tool_roll_rad != 0 && !r.roll) j["tool_roll_deg"] = r.point.tool_roll_rad * 180 / M_PI;
  if (r.roll) {
    j["tool_roll"] = {{"policy", "best"},
                      {"feed_min_at_best_roll_m_s", StatsJson(r.roll->feed_min_best_m_s)},
                      {"feed_min_at_fixed_roll_m_s", StatsJson(r.roll->feed_min_fixed_m_s)},
                      {"median_gain", r.roll->median_gain},
                      {"largest_neighbour_jump_deg", r.roll->largest_neighbour_jump_deg},
                      {"edges_jumping_over_a_sweep_step", r.roll->edges_over_sweep_step}};
  }
  if (r.reach) {
    Json reached = Json::object();
    for (int b = 0; b < kBranchCount; ++b)
      reached[BranchName(b, r.robot.structure)] = r.reach->points_reached[b];
    j["points_reached_per_branch"] = reached;
    j["branch_sample_points"] = r.reach->points_counted;
  }
  return j;
}

Json CadJson(const CadMeshOptions& cad, CurvatureSource curvature,
             const std::optional<CurvatureAgreement>& jet) {
  Json j = {{"deflection_mm", cad.deflection_mm},
            {"angular_deflection_deg", cad.angular_deflection_deg},
            {"spacing_mm", cad.spacing_mm},
            {"curvature", CurvatureSourceName(curvature)}};
  if (jet) {
    const double nan = NAN;  // no point to compare: null
    const auto figure = [&](double x) { return jet->points > 0 ? x : nan; };
    j["jet_vs_exact"] = {{"points", jet->points},
                         {"jet_failed_points", jet->failed},
                         {"max_abs_H_per_m", figure(jet->max_abs_H_per_m)},
                         {"H_error_median", figure(jet->H_median)},
                         {"H_error_p95", figure(jet->H_p95)},
                         {"normal_angle_median_deg", figure(jet->normal_median_deg)},
                         {"normal_angle_p95_deg", figure(jet->normal_p95_deg)}};
  }
  return j;
}

// Per CAD face: its type, points, ok points, H's range and median, and with a robot the points it
// reaches and the median feed there.
Json FacesJson(const SummaryInputs& in) {
  const std::vector<int>& face_of = *in.cad_face;
  const size_t faces = in.cad_face_types->size();
  std::vector<std::vector<double>> H(faces), feed(faces);
  std::vector<int> points(faces, 0), robot_ok(faces, 0);
  for (size_t v = 0; v < face_of.size() && v < in.analysis.points.size(); ++v) {
    const size_t f = static_cast<size_t>(face_of[v]);
    if (f >= faces) continue;
    ++points[f];
    if (in.analysis.points[v].status == SurfaceStatus::kOk)
      H[f].push_back(in.analysis.points[v].frame.mean_curvature_per_m);
    if (in.robot_points && (*in.robot_points)[v].status == PointStatus::kOk) {
      ++robot_ok[f];
      feed[f].push_back((*in.robot_points)[v].capability.feed_min_m_s);
    }
  }
  Json list = Json::array();
  for (size_t f = 0; f < faces; ++f) {
    Values h(H[f].begin(), H[f].end());
    Json face = {{"face", f},
                 {"type", CadSurfaceTypeName(static_cast<CadSurfaceType>((*in.cad_face_types)[f]))},
                 {"points", points[f]},
                 {"H_per_m", StatsJson(StatsOf(h))}};
    if (in.robot_points) {
      Values fd(feed[f].begin(), feed[f].end());
      face["robot_ok"] = robot_ok[f];
      face["feed_min_m_s"] = StatsJson(StatsOf(fd));
    }
    list.push_back(face);
  }
  return list;
}

Json RobotMapsJson(const RobotMaps& m) {
  return {{"capability_m_s", StatsJson(m.capability_m_s)}, {"minor_m_s", StatsJson(m.minor_m_s)},
          {"major_m_s", StatsJson(m.major_m_s)},           {"feed_min_m_s", StatsJson(m.feed_min_m_s)},
          {"feed_max_m_s", StatsJson(m.feed_max_m_s)},     {"sigma_min_J", StatsJson(m.sigma_min_J)}};
}

}  // namespace

std::string SummaryJson(const SummaryInputs& in) {
  Json j;
  j["surfcap_version"] = SURFCAP_VERSION;
  j["command_line"] = in.command_line;
  j["input"] = InputJson(in);
  j["surface_options"] = SurfaceOptionsJson(in.surface_options, in.analysis, in.faces > 0);
  if (in.analysis.median_residual_rms_m >= 0) {
    j["surface_fit"] = {{"median_residual_rms_m", in.analysis.median_residual_rms_m},
                        {"median_spacing_m", in.analysis.median_spacing_m},
                        {"mesh_noise_m", in.analysis.mesh_noise_m}};
  }
  if (in.approach_auto)
    j["surface_options"]["approach_from"] = "auto: the largest smooth sheet's mean normal";
  if (in.cad) j["cad"] = CadJson(*in.cad, in.surface_options.curvature, in.jet_vs_exact);
  if (in.cad && in.cad_face && in.cad_face_types) j["cad"]["faces"] = FacesJson(in);
  Json counts = Json::object();
  for (int s = 0; s < kSurfaceStatusCount; ++s)
    counts[SurfaceStatusName(static_cast<SurfaceStatus>(s))] = in.analysis.status_counts[s];
  j["surface_status_counts"] = counts;
  const SurfaceMaps& sm = in.surface_maps;
  j["surface_maps"] = {{"H_per_m", StatsJson(sm.H_per_m)},
                       {"K_per_m2", StatsJson(sm.K_per_m2)},
                       {"k1_per_m", StatsJson(sm.k1_per_m)},
                       {"k2_per_m", StatsJson(sm.k2_per_m)}};
  j["glyphs"] = {{"spacing_m", in.glyph_spacing_m},
                 {"surface_points", sm.glyph_points},
                 {"surface_scale_m_per_per_m", sm.surface_scale}};
  if (in.robot) {
    j["glyphs"]["velocity_scale_m_per_m_s"] = in.robot->maps.velocity_scale;
    j["robot"] = RobotJson(*in.robot);
    Json robot_counts = Json::object();
    for (int s = 0; s < kPointStatusCount; ++s)
      robot_counts[PointStatusName(static_cast<PointStatus>(s))] = in.robot->status_counts[s];
    j["status_counts"] = robot_counts;
    j["robot_maps"] = RobotMapsJson(in.robot->maps);
    j["verification_worst_relative_misfit"] = in.robot->maps.worst_verification_misfit;
  }
  j["warnings"] = in.warnings;
  j["files"] = in.files;
  if (in.tiles || in.memory) {
    const TiledAnalysisStats t = in.tiles ? *in.tiles : TiledAnalysisStats{};
    j["tiles"] = {
        {"tiles", t.tiles},
        {"tiles_redone", t.tiles_redone},
        {"core_points", t.core_points},
        {"loaded_points", t.loaded_points},
        {"halo_share", t.core_points > 0 ? double(t.loaded_points - t.core_points) / t.core_points : 0.0},
        {"largest_tile_points", t.largest_tile_points}};
    if (in.memory) {
      const MemoryFigures& m = *in.memory;
      j["tiles"]["memory_cap_gb"] = m.cap_bytes / 1e9;
      j["tiles"]["memory_estimate_gb"] = m.estimate_bytes / 1e9;
      j["tiles"]["peak_memory_gb"] = m.peak_bytes / 1e9;
      j["tiles"]["reader_peak_memory_gb"] = m.reader_peak_bytes / 1e9;
      j["tiles"]["within_memory_cap"] = m.within_cap;
    }
  }
  Json seconds = Json::object();
  for (const auto& [stage, s] : in.stage_seconds) seconds[stage] = s;
  j["seconds"] = seconds;
  j["points_per_second"] = in.points / std::max(in.elapsed_s, 1e-9);
  if (in.table_mb) {
    j["table_mb"] = *in.table_mb;
    const auto table_s = in.stage_seconds.find("table");
    j["table_mb_per_s"] =
        *in.table_mb / std::max(table_s == in.stage_seconds.end() ? 0.0 : table_s->second, 1e-9);
  }
  return PrettyJson(j);
}

}  // namespace surfcap
