#include "pipeline/config.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <stdexcept>

#include "pipeline/errors.h"
#include "pipeline/file_io.h"
#include "pipeline/json.h"
#include "pipeline/text_format.h"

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
  bool Vector3(const std::string& key, Eigen::Vector3d& out, bool nonzero = false) {
    std::vector<double> v;
    if (!Numbers(key, v, 3)) return false;
    out = Eigen::Vector3d(v[0], v[1], v[2]);
    if (nonzero && !(out.norm() > 0)) Fail(*Get(key), "must not be the zero vector", key);
    return true;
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

Eigen::Matrix3d RotationFromRpyDeg(const Eigen::Vector3d& rpy_deg) {
  // Fixed axes x, y, z (roll, pitch, yaw): R = Rz(yaw) Ry(pitch) Rx(roll).
  return (Eigen::AngleAxisd(rpy_deg.z() * kDeg, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy_deg.y() * kDeg, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy_deg.x() * kDeg, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d RpyDegFromRotation(const Eigen::Matrix3d& R) {
  const double pitch = std::asin(std::max(-1.0, std::min(1.0, -R(2, 0))));
  const double roll = std::atan2(R(2, 1), R(2, 2)), yaw = std::atan2(R(1, 0), R(0, 0));
  return Eigen::Vector3d(roll, pitch, yaw) / kDeg;
}

// 12 significant digits: unit conversions (mm <-> m, deg <-> rad) print as the numbers people typed.
std::string Rounded(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.12g", v);
  return JsonNumber(std::strtod(buffer, nullptr) + 0.0);
}

std::string Array(const Eigen::Vector3d& v, double scale = 1) {
  return "[" + Rounded(v.x() * scale) + ", " + Rounded(v.y() * scale) + ", " + Rounded(v.z() * scale) + "]";
}
template <size_t N>
std::string Array(const std::array<double, N>& v, double scale = 1) {
  std::string s = "[";
  for (size_t i = 0; i < N; ++i) s += (i ? ", " : "") + Rounded(v[i] * scale);
  return s + "]";
}

}  // namespace

void ApplyPreset(const std::string& preset, SurfaceAnalysisOptions& s) {
  if (preset == "cad") {
    s.jet_degree = 4;
    s.neighbours = 32;
    s.radius_m = 0;
    s.radius_in_spacings = 0;
    s.max_radius_points = 256;
  } else if (preset == "scan") {
    s = ScanPreset(s);
  } else {
    throw std::invalid_argument("unknown preset '" + preset + "' (expected cad or scan)");
  }
}

JobOptions DefaultAnalyzeJob() {
  JobOptions job;
  job.robot.enabled = true;
  job.robot.robot = BuiltInRobot("ur5");
  return job;
}

void ApplyConfig(const std::string& path, const std::string& text, JobOptions& job) {
  JsonValue doc;
  try {
    doc = ParseJson(text);
  } catch (const std::runtime_error& e) {
    throw ConfigError(path + ": " + e.what());
  }
  Section root(path, "", doc);
  std::string s;
  if (root.String("unit", s)) {
    if (s != "mm" && s != "m" && s != "in")
      root.Fail(*root.Get("unit"), "must be \"mm\", \"m\" or \"in\"", "unit");
    job.unit = ParseLengthUnit(s);
  }
  root.Integer("threads", job.surface.threads, 0, 1024);
  if (auto sec = root.Child("surface")) {
    SurfaceAnalysisOptions& so = job.surface;
    if (sec->String("preset", s)) {
      try {
        ApplyPreset(s, so);
      } catch (const std::invalid_argument& e) {
        sec->Fail(*sec->Get("preset"), "must be \"cad\" or \"scan\"", "preset");
      }
    }
    sec->Integer("jet_degree", so.jet_degree, 2, 4);
    if (sec->String("fitter", s)) {
      if (s == "cgal")
        so.fitter = JetFitter::kFixedQr;
      else if (s == "cgal-default")
        so.fitter = JetFitter::kCgalDefault;
      else if (s == "native")
        so.fitter = JetFitter::kNative;
      else
        sec->Fail(*sec->Get("fitter"), "must be \"cgal\", \"cgal-default\" or \"native\"", "fitter");
    }
    sec->Integer("neighbours", so.neighbours, 6, 4096);
    sec->Integer("max_neighbours", so.max_neighbours, 6, 8192);
    double mm;
    if (sec->Number("radius_mm", mm, 0, 1e6)) so.radius_m = mm * 1e-3;
    sec->Number("radius_in_spacings", so.radius_in_spacings, 0, 1000);
    sec->Integer("max_radius_points", so.max_radius_points, 6, 4096);
    if (sec->String("selection", s)) {
      if (s != "cone" && s != "all")
        sec->Fail(*sec->Get("selection"), "must be \"cone\" or \"all\"", "selection");
      so.selection = s == "all" ? Selection::kAll : Selection::kApproachCone;
    }
    sec->Number("cone_half_angle_deg", so.cone_half_angle_deg, 1e-6, 180);
    sec->Vector3("approach", so.approach, true);
    Eigen::Vector3d vp;
    if (sec->Vector3("viewpoint_mm", vp)) {
      so.use_viewpoint = true;
      so.viewpoint_m = vp * 1e-3;
    }
    sec->Number("sharp_edge_angle_deg", so.sharp_edge_angle_deg, 1e-6, 180);
    sec->Number("max_condition", so.max_condition, 1.000001, 1e300);
    sec->Number("max_pca_ratio", so.max_pca_ratio, 1e-9, 1);
    sec->Finish();
  }
  if (auto sec = root.Child("robot")) {
    RobotModel& r = job.robot.robot;
    if (sec->String("model", s)) {
      const Eigen::Isometry3d tool = r.flange_from_tcp;
      try {
        r = BuiltInRobot(s);
      } catch (const std::invalid_argument& e) {
        sec->Fail(*sec->Get("model"), std::string("is not a built-in model: ") + e.what(), "model");
      }
      (void)tool;
    }
    if (auto dh = sec->Child("dh")) {
      std::vector<double> d, a, alpha;
      if (!dh->Numbers("d_m", d, 6) || !dh->Numbers("a_m", a, 6)) {
        throw ConfigError(path +
                          ": 'robot.dh' needs d_m and a_m, 6 numbers each (alpha_deg defaults to the UR's)");
      }
      std::vector<double> alpha_deg{90, 0, 0, 90, -90, 0};
      dh->Numbers("alpha_deg", alpha_deg, 6);
      for (int i = 0; i < 6; ++i) {
        r.d_m[i] = d[i];
        r.a_m[i] = a[i];
        r.alpha_rad[i] = alpha_deg[i] * kDeg;
      }
      std::string name = "custom";
      dh->String("name", name);
      r.name = name;
      dh->Finish();
    }
    std::vector<double> v;
    if (sec->Numbers("max_speed_deg_s", v, 6)) {
      for (int i = 0; i < 6; ++i) r.max_speed_rad_s[i] = v[i] * kDeg;
    }
    if (sec->Numbers("lower_limit_deg", v, 6)) {
      for (int i = 0; i < 6; ++i) r.lower_limit_rad[i] = v[i] * kDeg;
    }
    if (sec->Numbers("upper_limit_deg", v, 6)) {
      for (int i = 0; i < 6; ++i) r.upper_limit_rad[i] = v[i] * kDeg;
    }
    Eigen::Vector3d t = r.flange_from_tcp.translation() * 1e3,
                    rpy = RpyDegFromRotation(r.flange_from_tcp.linear());
    const bool t_given = sec->Vector3("tool_mm", t), r_given = sec->Vector3("tool_rpy_deg", rpy);
    if (t_given || r_given) {
      r.flange_from_tcp = Eigen::Isometry3d::Identity();
      r.flange_from_tcp.linear() = RotationFromRpyDeg(rpy);
      r.flange_from_tcp.translation() = t * 1e-3;
    }
    try {
      r.Check();
    } catch (const std::invalid_argument& e) {
      throw ConfigError(path + ": robot: " + e.what());
    }
    sec->Finish();
  }
  if (auto sec = root.Child("placement")) {
    RobotJobOptions& ro = job.robot;
    Eigen::Vector3d v;
    Eigen::Vector3d rpy = RpyDegFromRotation(
        ro.place_by_bottom_centre ? ro.base_from_part_rotation : Eigen::Matrix3d(ro.base_from_part.linear()));
    const bool by_centre = sec->Vector3("bottom_centre_mm", v);
    Eigen::Vector3d translation;
    const bool by_translation = sec->Vector3("translation_mm", translation);
    if (by_centre && by_translation) {
      throw ConfigError(path + ": 'placement' takes bottom_centre_mm or translation_mm, not both");
    }
    sec->Vector3("rotation_rpy_deg", rpy);
    const Eigen::Matrix3d R = RotationFromRpyDeg(rpy);
    if (by_translation) {
      ro.place_by_bottom_centre = false;
      ro.base_from_part = Eigen::Isometry3d::Identity();
      ro.base_from_part.linear() = R;
      ro.base_from_part.translation() = translation * 1e-3;
    } else {
      if (by_centre) ro.bottom_centre_in_base_m = v * 1e-3;
      ro.base_from_part_rotation = R;
      if (!ro.place_by_bottom_centre) ro.base_from_part.linear() = R;
    }
    sec->Finish();
  }
  if (auto sec = root.Child("kinematics")) {
    if (sec->String("branch", s)) {
      if (s == "most_reached") {
        job.robot.branch_policy = RobotJobOptions::BranchPolicy::kMostReached;
      } else if (s == "best_per_point") {
        job.robot.branch_policy = RobotJobOptions::BranchPolicy::kBestPerPoint;
      } else if (ParseBranch(s) >= 0) {
        job.robot.branch_policy = RobotJobOptions::BranchPolicy::kNamed;
        job.robot.named_branch = ParseBranch(s);
      } else {
        sec->Fail(*sec->Get("branch"), "must be most_reached, best_per_point or a branch like left-up-noflip",
                  "branch");
      }
    }
    sec->Vector3("roll_reference", job.robot.point.roll_reference_in_base, true);
    sec->Number("singular_threshold", job.robot.point.singular_threshold, 0, 10);
    sec->Integer("branch_sample_points", job.robot.branch_sample_points, 0, 1 << 30);
    sec->Finish();
  }
  if (auto sec = root.Child("output")) {
    sec->Bool("table", job.write_table);
    sec->String("name", job.name);
    double mm;
    if (sec->Number("glyph_spacing_mm", mm, 0, 1e6)) job.glyphs.spacing_m = mm * 1e-3;
    sec->Number("surface_scale", job.glyphs.surface_scale, 0, 1e6);
    sec->Number("velocity_scale", job.glyphs.velocity_scale, 0, 1e6);
    sec->Number("glyph_width_fraction", job.glyphs.width_fraction, 1e-6, 0.999);
    sec->Finish();
  }
  root.Finish();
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

std::string ConfigJson(const JobOptions& job) {
  const SurfaceAnalysisOptions& so = job.surface;
  const RobotModel& r = job.robot.robot;
  std::string j = "{\n";
  j += "  \"unit\": " + JsonString(LengthUnitName(job.unit)) + ",\n";
  j += "  \"threads\": " + std::to_string(so.threads) + ",\n";
  const char* fitter = so.fitter == JetFitter::kFixedQr  ? "cgal"
                       : so.fitter == JetFitter::kNative ? "native"
                                                         : "cgal-default";
  j += "  \"surface\": {\n    \"jet_degree\": " + std::to_string(so.jet_degree) +
       ",\n    \"fitter\": " + JsonString(fitter) +
       ",\n    \"neighbours\": " + std::to_string(so.neighbours) +
       ",\n    \"max_neighbours\": " + std::to_string(so.max_neighbours) +
       ",\n    \"radius_mm\": " + JsonNumber(so.radius_m * 1e3) +
       ",\n    \"radius_in_spacings\": " + JsonNumber(so.radius_in_spacings) +
       ",\n    \"max_radius_points\": " + std::to_string(so.max_radius_points) +
       ",\n    \"selection\": " + JsonString(so.selection == Selection::kAll ? "all" : "cone") +
       ",\n    \"cone_half_angle_deg\": " + JsonNumber(so.cone_half_angle_deg) +
       ",\n    \"approach\": " + Array(so.approach);
  if (so.use_viewpoint) j += ",\n    \"viewpoint_mm\": " + Array(so.viewpoint_m, 1e3);
  j += ",\n    \"sharp_edge_angle_deg\": " + JsonNumber(so.sharp_edge_angle_deg) +
       ",\n    \"max_condition\": " + JsonNumber(so.max_condition) +
       ",\n    \"max_pca_ratio\": " + JsonNumber(so.max_pca_ratio) + "\n  },\n";
  j += "  \"robot\": {\n    \"dh\": {\"name\": " + JsonString(r.name) + ", \"d_m\": " + Array(r.d_m) +
       ", \"a_m\": " + Array(r.a_m) + ", \"alpha_deg\": " + Array(r.alpha_rad, 1 / kDeg) +
       "},\n    \"max_speed_deg_s\": " + Array(r.max_speed_rad_s, 1 / kDeg) +
       ",\n    \"lower_limit_deg\": " + Array(r.lower_limit_rad, 1 / kDeg) +
       ",\n    \"upper_limit_deg\": " + Array(r.upper_limit_rad, 1 / kDeg) +
       ",\n    \"tool_mm\": " + Array(Eigen::Vector3d(r.flange_from_tcp.translation()), 1e3) +
       ",\n    \"tool_rpy_deg\": " + Array(RpyDegFromRotation(r.flange_from_tcp.linear())) + "\n  },\n";
  const RobotJobOptions& ro = job.robot;
  if (ro.place_by_bottom_centre) {
    j += "  \"placement\": {\"bottom_centre_mm\": " + Array(ro.bottom_centre_in_base_m, 1e3) +
         ", \"rotation_rpy_deg\": " + Array(RpyDegFromRotation(ro.base_from_part_rotation)) + "},\n";
  } else {
    j += "  \"placement\": {\"translation_mm\": " +
         Array(Eigen::Vector3d(ro.base_from_part.translation()), 1e3) +
         ", \"rotation_rpy_deg\": " + Array(RpyDegFromRotation(ro.base_from_part.linear())) + "},\n";
  }
  std::string branch = ro.branch_policy == RobotJobOptions::BranchPolicy::kMostReached ? "most_reached"
                       : ro.branch_policy == RobotJobOptions::BranchPolicy::kBestPerPoint
                           ? "best_per_point"
                           : BranchName(ro.named_branch);
  j += "  \"kinematics\": {\"branch\": " + JsonString(branch) +
       ", \"roll_reference\": " + Array(ro.point.roll_reference_in_base) +
       ", \"singular_threshold\": " + JsonNumber(ro.point.singular_threshold) +
       ", \"branch_sample_points\": " + std::to_string(ro.branch_sample_points) + "},\n";
  j += "  \"output\": {\"table\": " + std::string(job.write_table ? "true" : "false") +
       ", \"name\": " + JsonString(job.name) +
       ", \"glyph_spacing_mm\": " + JsonNumber(job.glyphs.spacing_m * 1e3) +
       ", \"surface_scale\": " + JsonNumber(job.glyphs.surface_scale) +
       ", \"velocity_scale\": " + JsonNumber(job.glyphs.velocity_scale) +
       ", \"glyph_width_fraction\": " + JsonNumber(job.glyphs.width_fraction) + "}\n}\n";
  return j;
}

}  // namespace surfcap
