// Reading the configuration file: each section of the JSON document applied on top of the job's
// options, every key checked for its type and range and every unused key reported with its line.
// Writing it back is pipeline/job/config_json.cc.
#include "pipeline/job/config.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "pipeline/io/errors.h"
#include "pipeline/io/file_io.h"
#include "pipeline/io/json.h"
#include "pipeline/io/json_format.h"
#include "pipeline/io/load_urdf.h"
#include "pipeline/io/text_format.h"
#include "pipeline/job/job_stages.h"

namespace surfcap {
namespace {

constexpr double kDeg = M_PI / 180;

// Walks one JSON object, remembering which keys were used so that the rest can be reported.
class Section {
 public:
  Section(const std::string& file, const std::string& path, const JsonValue& v)
      : file_(file), path_(path), v_(v) {
    if (v.type != JsonValue::Type::kObject)
      Fail(v, "must be an object, not " + std::string(JsonTypeName(v.type)));
  }
  /// Throws for the first key that no Get() asked for.
  void Finish() const {
    for (const auto& [key, value] : v_.object) {
      if (!used_.count(key)) {
        std::string known;
        for (const std::string& k : used_or_known_) known += (known.empty() ? "" : ", ") + k;
        throw ConfigError(file_ + ": line " + std::to_string(value.line) + ": unknown key '" + Name(key) +
                          "' (known here: " + known + ")");
      }
    }
  }
  const JsonValue* Get(const std::string& key) {
    used_or_known_.insert(key);
    for (const auto& [k, value] : v_.object) {
      if (k == key) {
        used_.insert(key);
        return &value;
      }
    }
    return nullptr;
  }
  [[noreturn]] void Fail(const JsonValue& at, const std::string& what, const std::string& key = "") const {
    throw ConfigError(file_ + ": line " + std::to_string(at.line) + ": '" +
                      (key.empty() ? path_ : Name(key)) + "' " + what);
  }
  std::string Name(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  const std::string& file() const { return file_; }

  bool Number(const std::string& key, double& out, double lo, double hi) {
    const JsonValue* v = Get(key);
    if (!v) return false;
    if (v->type != JsonValue::Type::kNumber) Fail(*v, "must be a number", key);
    if (!(v->number >= lo && v->number <= hi)) {
      Fail(*v, "is " + JsonNumber(v->number) + ", outside [" + JsonNumber(lo) + ", " + JsonNumber(hi) + "]",
           key);
    }
    out = v->number;
    return true;
  }
  bool Integer(const std::string& key, int& out, int lo, int hi) {
    double d;
    if (!Number(key, d, lo, hi)) return false;
    if (d != std::floor(d)) Fail(*Get(key), "must be an integer", key);
    out = static_cast<int>(d);
    return true;
  }
  bool Bool(const std::string& key, bool& out) {
    const JsonValue* v = Get(key);
    if (!v) return false;
    if (v->type != JsonValue::Type::kBool) Fail(*v, "must be true or false", key);
    out = v->boolean;
    return true;
  }
  bool String(const std::string& key, std::string& out) {
    const JsonValue* v = Get(key);
    if (!v) return false;
    if (v->type != JsonValue::Type::kString) Fail(*v, "must be a string", key);
    out = v->string;
    return true;
  }
  /// Whether `key` is present and a string (for keys that take a string or another type).
  bool IsString(const std::string& key) {
    const JsonValue* v = Get(key);
    return v && v->type == JsonValue::Type::kString;
  }
  bool Numbers(const std::string& key, std::vector<double>& out, size_t count) {
    const JsonValue* v = Get(key);
    if (!v) return false;
    if (v->type != JsonValue::Type::kArray || v->array.size() != count) {
      Fail(*v, "must be an array of " + std::to_string(count) + " numbers", key);
    }
    out.clear();
    for (const JsonValue& x : v->array) {
      if (x.type != JsonValue::Type::kNumber) Fail(x, "must contain only numbers", key);
      out.push_back(x.number);
    }
    return true;
  }
  /// An array of 1 .. max_count numbers.
  bool NumberList(const std::string& key, std::vector<double>& out, size_t max_count) {
    const JsonValue* v = Get(key);
    if (!v) return false;
    if (v->type != JsonValue::Type::kArray || v->array.empty() || v->array.size() > max_count)
      Fail(*v, "must be an array of 1 to " + std::to_string(max_count) + " numbers", key);
    return Numbers(key, out, v->array.size());
  }
  bool Vector3(const std::string& key, Eigen::Vector3d& out, bool nonzero = false) {
    std::vector<double> v;
    if (!Numbers(key, v, 3)) return false;
    out = Eigen::Vector3d(v[0], v[1], v[2]);
    if (nonzero && !(out.norm() > 0)) Fail(*Get(key), "must not be the zero vector", key);
    return true;
  }
  /// parse(text), or a failure naming the key with what parse says is expected.
  template <typename Parser>
  auto Parse(const std::string& key, const std::string& text, Parser parse) {
    try {
      return parse(text);
    } catch (const std::invalid_argument& e) {
      Fail(*Get(key), std::string("is not valid (") + e.what() + ")", key);
    }
  }
  std::unique_ptr<Section> Child(const std::string& key) {
    const JsonValue* v = Get(key);
    if (!v) return nullptr;
    return std::make_unique<Section>(file_, Name(key), *v);
  }

 private:
  std::string file_, path_;
  const JsonValue& v_;
  std::set<std::string> used_, used_or_known_;
};

void ApplySurfaceSection(Section& sec, SurfaceAnalysisOptions& so, bool& approach_auto) {
  std::string s;
  if (sec.String("preset", s)) so = WithPreset(sec.Parse("preset", s, ParseSurfacePreset), so);
  sec.Integer("jet_degree", so.jet_degree, 2, 4);
  if (sec.String("fitter", s)) so.fitter = sec.Parse("fitter", s, ParseJetFitter);
  sec.Integer("neighbours", so.neighbours, 6, 4096);
  sec.Integer("max_neighbours", so.max_neighbours, 6, 8192);
  double mm;
  if (sec.Number("radius_mm", mm, 0, 1e6)) so.radius_m = mm / 1000.0;
  sec.Number("radius_in_spacings", so.radius_in_spacings, 0, 1000);
  sec.Integer("max_radius_points", so.max_radius_points, 6, 4096);
  if (sec.String("scale", s)) {
    so.select_scale = sec.Parse("scale", s, [](const std::string& text) {
      if (text != "auto" && text != "fixed") throw std::invalid_argument("expected \"auto\" or \"fixed\"");
      return text == "auto";
    });
  }
  if (sec.String("primitives", s)) {
    so.recognise_primitives = sec.Parse("primitives", s, [](const std::string& text) {
      if (text != "on" && text != "off") throw std::invalid_argument("expected \"on\" or \"off\"");
      return text == "on";
    });
  }
  if (sec.String("selection", s)) so.selection = sec.Parse("selection", s, ParseSelection);
  sec.Number("cone_half_angle_deg", so.cone_half_angle_deg, 1e-6, 180);
  if (sec.IsString("approach")) {  // "auto", or [x, y, z]
    sec.String("approach", s);
    approach_auto = sec.Parse("approach", s, [](const std::string& text) {
      if (text != "auto") throw std::invalid_argument("expected \"auto\" or [x, y, z]");
      return true;
    });
  } else if (sec.Vector3("approach", so.approach, true)) {
    approach_auto = false;
  }
  Eigen::Vector3d vp;
  if (sec.Vector3("viewpoint_mm", vp)) {
    so.use_viewpoint = true;
    so.viewpoint_m = vp / 1000.0;
  }
  sec.Number("sharp_edge_angle_deg", so.sharp_edge_angle_deg, 1e-6, 180);
  sec.Number("max_patch_normal_angle_deg", so.max_patch_normal_angle_deg, 1e-6, 180);
  sec.Number("max_condition", so.max_condition, 1.000001, 1e300);
  sec.Number("max_pca_ratio", so.max_pca_ratio, 1e-9, 1);
  if (sec.String("curvature", s)) so.curvature = sec.Parse("curvature", s, ParseCurvatureSource);
  sec.Finish();
}

void ApplyDhSection(Section& dh, RobotModel& r) {
  std::vector<double> d, a, alpha;
  if (!dh.Numbers("d_m", d, 6) || !dh.Numbers("a_m", a, 6)) {
    throw ConfigError(dh.file() +
                      ": 'robot.dh' needs d_m and a_m, 6 numbers each (alpha_deg defaults to the UR's)");
  }
  std::vector<double> alpha_deg{90, 0, 0, 90, -90, 0};
  dh.Numbers("alpha_deg", alpha_deg, 6);
  for (int i = 0; i < 6; ++i) {
    r.d_m[i] = d[i];
    r.a_m[i] = a[i];
    r.alpha_rad[i] = alpha_deg[i] * kDeg;
  }
  std::string name = "custom";
  dh.String("name", name);
  r.name = name;
  r.structure = RobotStructure::kUr;
  dh.Finish();
}

// An OPW arm's seven lengths (m), offsets (deg) and signs; its limits must come with it (the previous
// model's would be another arm's).
void ApplyOpwSection(Section& sec, Section& robot, RobotModel& r) {
  OpwGeometry g;
  const std::pair<const char*, double*> lengths[] = {{"a1_m", &g.a1_m}, {"a2_m", &g.a2_m}, {"b_m", &g.b_m},
                                                     {"c1_m", &g.c1_m}, {"c2_m", &g.c2_m}, {"c3_m", &g.c3_m},
                                                     {"c4_m", &g.c4_m}};
  for (const auto& [key, value] : lengths) {
    if (!sec.Number(key, *value, -100, 100)) {
      throw ConfigError(sec.file() + ": 'robot.opw' needs a1_m, a2_m, b_m, c1_m, c2_m, c3_m and c4_m (m)");
    }
  }
  std::vector<double> v;
  if (sec.Numbers("offset_deg", v, 6)) {
    for (int i = 0; i < 6; ++i) g.offset_rad[i] = v[i] * kDeg;
  }
  if (sec.Numbers("sign", v, 6)) {
    for (int i = 0; i < 6; ++i) {
      if (v[i] != 1 && v[i] != -1) sec.Fail(*sec.Get("sign"), "must contain only 1 and -1", "sign");
      g.sign[i] = v[i];
    }
  }
  std::string name = "custom_opw";
  sec.String("name", name);
  std::vector<double> lower, upper, speed;
  if (!robot.Numbers("lower_limit_deg", lower, 6) || !robot.Numbers("upper_limit_deg", upper, 6) ||
      !robot.Numbers("max_speed_deg_s", speed, 6)) {
    throw ConfigError(sec.file() +
                      ": 'robot.opw' needs the arm's own limits beside it: robot.lower_limit_deg, "
                      "robot.upper_limit_deg and robot.max_speed_deg_s, 6 numbers each");
  }
  const RobotModel keep = r;
  std::array<double, 6> lo, hi, sp;
  std::copy(lower.begin(), lower.end(), lo.begin());
  std::copy(upper.begin(), upper.end(), hi.begin());
  std::copy(speed.begin(), speed.end(), sp.begin());
  r = OpwRobot(name, g, lo, hi, sp);
  r.flange_from_tcp = keep.flange_from_tcp;
  sec.Finish();
}

// A URDF's path relative to the configuration file's folder (as written in it), unless absolute.
std::string BesideConfig(const std::string& config_path, const std::string& path) {
  if (path.empty() || path[0] == '/') return path;
  const size_t slash = config_path.rfind('/');
  return slash == std::string::npos ? path : config_path.substr(0, slash + 1) + path;
}

void ApplyUrdfSection(Section& sec, RobotJobOptions& robot) {
  RobotJobOptions::UrdfSource source{"", "base_link", "tool0"};
  if (!sec.String("file", source.path) || source.path.empty())
    throw ConfigError(sec.file() +
                      ": 'robot.urdf' needs \"file\" (the URDF, relative to this file's folder)");
  sec.String("base_link", source.base_link);
  sec.String("tip_link", source.tip_link);
  sec.Finish();
  source.path = std::filesystem::absolute(BesideConfig(sec.file(), source.path)).lexically_normal().string();
  const Eigen::Isometry3d tool = robot.robot.flange_from_tcp;
  const UrdfArm arm = WarnAboutToolAxis(LoadUrdfArm(source.path, source.base_link, source.tip_link));
  robot.robot = arm.robot;
  robot.robot.flange_from_tcp = tool;
  source.collision_radii_m = arm.collision.radii_m;
  source.collision_note = arm.collision.note;
  robot.urdf = source;
}

void ApplyRobotSection(Section& sec, RobotJobOptions& robot) {
  RobotModel& r = robot.robot;
  std::string s;
  auto dh = sec.Child("dh");
  auto opw = sec.Child("opw");
  auto urdf = sec.Child("urdf");
  if ((dh != nullptr) + (opw != nullptr) + (urdf != nullptr) > 1)
    throw ConfigError(sec.file() +
                      ": 'robot' takes one of a 'dh' table, an 'opw' table or a 'urdf', not several");
  if (sec.String("model", s)) {
    if (opw || urdf)
      throw ConfigError(sec.file() + ": 'robot' takes a built-in 'model' or an '" + (opw ? "opw" : "urdf") +
                        "' arm, not both");
    try {
      r = BuiltInRobot(s);
    } catch (const std::invalid_argument& e) {
      sec.Fail(*sec.Get("model"), std::string("is not a built-in model: ") + e.what(), "model");
    }
    robot.urdf = {};
  }
  if (urdf) ApplyUrdfSection(*urdf, robot);
  if (dh || opw) robot.urdf = {};
  if (dh) ApplyDhSection(*dh, r);
  if (opw) ApplyOpwSection(*opw, sec, r);
  std::vector<double> v;
  if (sec.Numbers("max_speed_deg_s", v, 6)) {
    for (int i = 0; i < 6; ++i) r.max_speed_rad_s[i] = v[i] * kDeg;
  }
  if (sec.Numbers("max_accel_deg_s2", v, 6)) {
    for (int i = 0; i < 6; ++i) r.max_accel_rad_s2[i] = v[i] * kDeg;
  }
  // One radius per capsule of the arm's collision model (kinematics/collision/arm_capsules.h), checked
  // against the arm when it is used (--robot-urdf may change the arm after the config).
  if (sec.NumberList("collision_radii_m", v, 16)) robot.collision_radii_m = v;
  if (sec.Numbers("lower_limit_deg", v, 6)) {
    for (int i = 0; i < 6; ++i) r.lower_limit_rad[i] = v[i] * kDeg;
  }
  if (sec.Numbers("upper_limit_deg", v, 6)) {
    for (int i = 0; i < 6; ++i) r.upper_limit_rad[i] = v[i] * kDeg;
  }
  Eigen::Vector3d t = r.flange_from_tcp.translation() * 1e3,
                  rpy = RpyDegFromRotation(r.flange_from_tcp.linear());
  const bool t_given = sec.Vector3("tool_mm", t), r_given = sec.Vector3("tool_rpy_deg", rpy);
  if (t_given || r_given) {
    r.flange_from_tcp = Eigen::Isometry3d::Identity();
    r.flange_from_tcp.linear() = RotationFromRpyDeg(rpy);
    r.flange_from_tcp.translation() = t / 1000.0;
  }
  try {
    r.Check();
  } catch (const std::invalid_argument& e) {
    throw ConfigError(sec.file() + ": robot: " + e.what());
  }
  sec.Finish();
}

void ApplyPlacementSection(Section& sec, PartPlacement& placement) {
  Eigen::Vector3d centre, translation, rpy = RpyDegFromRotation(PlacementRotation(placement));
  const bool by_centre = sec.Vector3("bottom_centre_mm", centre);
  const bool by_translation = sec.Vector3("translation_mm", translation);
  if (by_centre && by_translation) {
    throw ConfigError(sec.file() + ": 'placement' takes bottom_centre_mm or translation_mm, not both");
  }
  sec.Vector3("rotation_rpy_deg", rpy);
  const Eigen::Matrix3d R = RotationFromRpyDeg(rpy);
  if (by_translation) {
    OriginPlacement origin;
    origin.base_from_part.linear() = R;
    origin.base_from_part.translation() = translation / 1000.0;
    placement = origin;
  } else if (by_centre) {
    placement = BottomCentrePlacement{centre / 1000.0, R};
  } else {
    placement = WithRotation(placement, R);
  }
  sec.Finish();
}

void ApplyKinematicsSection(Section& sec, RobotJobOptions& robot) {
  std::string s;
  if (sec.String("branch", s)) robot.branch = sec.Parse("branch", s, ParseBranchSetting);
  sec.Vector3("roll_reference", robot.point.roll_reference_in_base, true);
  double roll_deg;
  if (sec.IsString("tool_roll_deg")) {
    std::string text;
    sec.String("tool_roll_deg", text);
    if (text != "best")
      sec.Fail(*sec.Get("tool_roll_deg"), "must be a number (deg) or \"best\"", "tool_roll_deg");
    robot.best_roll = true;
  } else if (sec.Number("tool_roll_deg", roll_deg, -360, 360)) {
    robot.point.tool_roll_rad = roll_deg * kDeg;
    robot.best_roll = false;
  }
  sec.Number("singular_threshold", robot.point.singular_threshold, 0, 10);
  sec.Integer("branch_sample_points", robot.branch_sample_points, 0, 1 << 30);
  sec.Finish();
}

void ApplyCadSection(Section& sec, CadMeshOptions& cad) {
  sec.Number("deflection_mm", cad.deflection_mm, 0, 1e3);  // 0: the default for the part's size
  sec.Number("angular_deflection_deg", cad.angular_deflection_deg, 1e-3, 90);
  sec.Number("spacing_mm", cad.spacing_mm, 0, 1e4);
  sec.Finish();
}

void ApplyOutputSection(Section& sec, JobOptions& job) {
  sec.Bool("table", job.write_table);
  sec.Bool("pictures", job.write_png);
  sec.Bool("report", job.write_report);
  std::string format;
  if (sec.String("plot_format", format)) job.plot_format = sec.Parse("plot_format", format, ParsePlotFormat);
  sec.String("name", job.name);
  double mm;
  if (sec.Number("glyph_spacing_mm", mm, 0, 1e6)) job.glyphs.spacing_m = mm / 1000.0;
  sec.Number("surface_scale", job.glyphs.surface_scale, 0, 1e6);
  sec.Number("velocity_scale", job.glyphs.velocity_scale, 0, 1e6);
  sec.Number("glyph_width_fraction", job.glyphs.width_fraction, 1e-6, 0.999);
  sec.Finish();
}

}  // namespace

// Millimetres become metres as mm / 1000.0, never mm * 1e-3: the correctly rounded quotient is the
// double nearest the decimal value, as the defaults' literals are, so that a configuration printed by
// --print-config reads back to the same bits (284.5 * 1e-3 is 0.28450000000000003, not 0.2845).
void ApplyConfig(const std::string& path, const std::string& text, JobOptions& job) {
  JsonValue doc;
  try {
    doc = ParseJson(text);
  } catch (const std::runtime_error& e) {
    throw ConfigError(path + ": " + e.what());
  }
  Section root(path, "", doc);
  std::string s;
  if (root.String("unit", s)) job.unit = root.Parse("unit", s, ParseLengthUnit);
  root.Integer("threads", job.surface.threads, 0, 1024);
  if (auto sec = root.Child("surface")) ApplySurfaceSection(*sec, job.surface, job.approach_auto);
  if (auto sec = root.Child("cad")) ApplyCadSection(*sec, job.cad);
  if (auto sec = root.Child("robot")) ApplyRobotSection(*sec, job.robot);
  if (auto sec = root.Child("placement")) ApplyPlacementSection(*sec, job.robot.placement);
  if (auto sec = root.Child("kinematics")) ApplyKinematicsSection(*sec, job.robot);
  if (auto sec = root.Child("output")) ApplyOutputSection(*sec, job);
  root.Finish();
  try {
    CheckJobOptions(job);  // values valid one by one may still not go together
  } catch (const SurfcapError& e) {
    throw ConfigError(path + ": " + e.what());
  }
}

void ApplyConfigFile(const std::string& path, JobOptions& job) {
  std::string text;
  try {
    text = ReadWholeFile(path);
  } catch (const SurfcapError& e) {
    throw ConfigError(e.what());
  }
  ApplyConfig(path, text, job);
}

}  // namespace surfcap
