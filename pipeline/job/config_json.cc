// The effective configuration as a configuration file: `surfcap analyze --print-config`, the
// report's configuration and `surfcap place`'s NAME_placement.json, in the schema ApplyConfig
// (pipeline/job/config.h) reads back.
#include "pipeline/job/config_json.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>

#include "pipeline/io/json_format.h"
#include "pipeline/io/text_format.h"
#include "pipeline/job/job_stages.h"

namespace surfcap {
namespace {

constexpr double kDeg = M_PI / 180;
using Json = nlohmann::ordered_json;

// 12 significant digits: unit conversions (mm <-> m, deg <-> rad) print as the numbers people typed.
double Rounded(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.12g", v);
  return std::strtod(buffer, nullptr) + 0.0;
}

Json Array(const Eigen::Vector3d& v, double scale = 1) {
  return Json::array({Rounded(v.x() * scale), Rounded(v.y() * scale), Rounded(v.z() * scale)});
}
template <size_t N>
Json Array(const std::array<double, N>& v, double scale = 1) {
  Json a = Json::array();
  for (size_t i = 0; i < N; ++i) a.push_back(Rounded(v[i] * scale));
  return a;
}

}  // namespace

std::string ConfigJson(const JobOptions& job) {
  const SurfaceAnalysisOptions& so = job.surface;
  const RobotModel& r = job.robot.robot;
  Json j;
  j["unit"] = LengthUnitName(job.unit);
  j["threads"] = so.threads;
  Json surface = {{"jet_degree", so.jet_degree},
                  {"fitter", JetFitterName(so.fitter)},
                  {"neighbours", so.neighbours},
                  {"max_neighbours", so.max_neighbours},
                  {"radius_mm", so.radius_m * 1e3},
                  {"radius_in_spacings", so.radius_in_spacings},
                  {"max_radius_points", so.max_radius_points},
                  {"scale", so.select_scale ? "auto" : "fixed"},
                  {"primitives", so.recognise_primitives ? "on" : "off"},
                  {"selection", SelectionName(so.selection)},
                  {"cone_half_angle_deg", so.cone_half_angle_deg},
                  {"approach", job.approach_auto ? Json("auto") : Array(so.approach)}};
  if (so.use_viewpoint) surface["viewpoint_mm"] = Array(so.viewpoint_m, 1e3);
  surface["sharp_edge_angle_deg"] = so.sharp_edge_angle_deg;
  surface["max_patch_normal_angle_deg"] = so.max_patch_normal_angle_deg;
  surface["max_condition"] = so.max_condition;
  surface["max_pca_ratio"] = so.max_pca_ratio;
  surface["curvature"] = CurvatureSourceName(so.curvature);
  j["surface"] = surface;
  j["cad"] = {{"deflection_mm", job.cad.deflection_mm},
              {"angular_deflection_deg", job.cad.angular_deflection_deg},
              {"spacing_mm", job.cad.spacing_mm}};
  Json table;
  if (!job.robot.urdf.path.empty()) {
    table = {"urdf",
             {{"file", job.robot.urdf.path},
              {"base_link", job.robot.urdf.base_link},
              {"tip_link", job.robot.urdf.tip_link}}};
  } else if (r.structure == RobotStructure::kOpw) {
    const OpwGeometry& g = r.opw;
    table = {"opw",
             {{"name", r.name},
              {"a1_m", g.a1_m},
              {"a2_m", g.a2_m},
              {"b_m", g.b_m},
              {"c1_m", g.c1_m},
              {"c2_m", g.c2_m},
              {"c3_m", g.c3_m},
              {"c4_m", g.c4_m},
              {"offset_deg", Array(g.offset_rad, 1 / kDeg)},
              {"sign", Array(g.sign)}}};
  } else {
    table = {"dh",
             {{"name", r.name},
              {"d_m", Array(r.d_m)},
              {"a_m", Array(r.a_m)},
              {"alpha_deg", Array(r.alpha_rad, 1 / kDeg)}}};
  }
  j["robot"] = {table,
                {"max_speed_deg_s", Array(r.max_speed_rad_s, 1 / kDeg)},
                {"lower_limit_deg", Array(r.lower_limit_rad, 1 / kDeg)},
                {"upper_limit_deg", Array(r.upper_limit_rad, 1 / kDeg)},
                {"tool_mm", Array(Eigen::Vector3d(r.flange_from_tcp.translation()), 1e3)},
                {"tool_rpy_deg", Array(RpyDegFromRotation(r.flange_from_tcp.linear()))}};
  if (r.HasAccelLimits()) j["robot"]["max_accel_deg_s2"] = Array(r.max_accel_rad_s2, 1 / kDeg);
  if (!job.robot.collision_radii_m.empty()) j["robot"]["collision_radii_m"] = job.robot.collision_radii_m;
  const RobotJobOptions& ro = job.robot;
  if (const auto* by_centre = std::get_if<BottomCentrePlacement>(&ro.placement)) {
    j["placement"] = {{"bottom_centre_mm", Array(by_centre->bottom_centre_in_base_m, 1e3)},
                      {"rotation_rpy_deg", Array(RpyDegFromRotation(by_centre->base_from_part_rotation))}};
  } else {
    const Eigen::Isometry3d& T = std::get<OriginPlacement>(ro.placement).base_from_part;
    j["placement"] = {{"translation_mm", Array(Eigen::Vector3d(T.translation()), 1e3)},
                      {"rotation_rpy_deg", Array(RpyDegFromRotation(T.linear()))}};
  }
  j["kinematics"] = {
      {"branch", BranchSettingName(ro.branch, r.structure)},
      {"roll_reference", Array(ro.point.roll_reference_in_base)},
      {"tool_roll_deg", ro.best_roll ? Json("best") : Json(Rounded(ro.point.tool_roll_rad / kDeg))},
      {"singular_threshold", ro.point.singular_threshold},
      {"branch_sample_points", ro.branch_sample_points}};
  j["output"] = {{"table", job.write_table},
                 {"pictures", job.write_png},
                 {"report", job.write_report},
                 {"plot_format", PlotFormatName(job.plot_format)},
                 {"name", job.name},
                 {"glyph_spacing_mm", job.glyphs.spacing_m * 1e3},
                 {"surface_scale", job.glyphs.surface_scale},
                 {"velocity_scale", job.glyphs.velocity_scale},
                 {"glyph_width_fraction", job.glyphs.width_fraction}};
  return PrettyJson(j);
}

}  // namespace surfcap
