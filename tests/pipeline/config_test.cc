#include "pipeline/job/config.h"
#include "pipeline/job/config_json.h"

#include <gtest/gtest.h>

#include "kinematics/arms/forward_kinematics.h"
#include "pipeline/io/errors.h"

namespace surfcap {
namespace {

std::string ErrorOf(const std::string& text) {
  JobOptions job = DefaultAnalyzeJob();
  try {
    ApplyConfig("c.json", text, job);
  } catch (const SurfcapError& e) {
    EXPECT_EQ(e.code(), kExitBadConfig);
    return e.what();
  }
  return "";
}

TEST(Config, AppliesEveryKeyKind) {
  JobOptions job = DefaultAnalyzeJob();
  ApplyConfig("c.json", R"({
    "unit": "m", "threads": 2,
    "surface": {"preset": "scan", "jet_degree": 3, "selection": "all", "approach": [0, 0, 2]},
    "robot": {"model": "ur10", "tool_mm": [0, 0, 100], "max_speed_deg_s": [90, 90, 90, 90, 90, 90]},
    "placement": {"bottom_centre_mm": [100, -600, 0], "rotation_rpy_deg": [0, 0, 90]},
    "kinematics": {"branch": "left-down-flip", "roll_reference": [0, 1, 0], "singular_threshold": 0.02},
    "output": {"table": false, "glyph_spacing_mm": 10, "velocity_scale": 0.05}
  })",
              job);
  EXPECT_EQ(job.unit, LengthUnit::kMetre);
  EXPECT_EQ(job.surface.threads, 2);
  EXPECT_EQ(job.surface.jet_degree, 3);  // after the preset's 2
  EXPECT_EQ(job.surface.radius_in_spacings, ScanPreset().radius_in_spacings);
  EXPECT_EQ(job.surface.selection, Selection::kAll);
  EXPECT_EQ(job.robot.robot.name, "ur10");
  EXPECT_NEAR(job.robot.robot.flange_from_tcp.translation().z(), 0.1, 1e-15);
  EXPECT_NEAR(job.robot.robot.max_speed_rad_s[3], M_PI / 2, 1e-15);
  const auto* placement = std::get_if<BottomCentrePlacement>(&job.robot.placement);
  ASSERT_NE(placement, nullptr);
  EXPECT_NEAR(placement->bottom_centre_in_base_m.y(), -0.6, 1e-15);
  EXPECT_NEAR(placement->base_from_part_rotation(1, 0), 1, 1e-15);
  EXPECT_EQ(job.robot.branch.policy, BranchPolicy::kNamed);
  EXPECT_EQ(BranchName(job.robot.branch.named), "left-down-flip");
  EXPECT_FALSE(job.write_table);
  EXPECT_NEAR(job.glyphs.spacing_m, 0.01, 1e-15);
}

TEST(Config, ErrorsNameTheKeyAndLine) {
  EXPECT_NE(ErrorOf("{\"surface\": {\"jet_degre\": 4}}").find("line 1: unknown key 'surface.jet_degre'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{\n\"surface\": {\"jet_degree\": 7}}")
                .find("line 2: 'surface.jet_degree' is 7, outside [2, 4]"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{\"robot\": {\"model\": \"ur99\"}}").find("'robot.model' is not a built-in model"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{\"kinematics\": {\"branch\": \"up\"}}")
                .find("'kinematics.branch' is not valid (expected most_reached"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{\"unit\": 5}").find("'unit' must be a string"), std::string::npos);
  EXPECT_NE(ErrorOf("{\"surface\": {\"approach\": [0, 0]}}").find("must be an array of 3 numbers"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{\"surface\": {\"approach\": [0, 0, 0]}}").find("must not be the zero vector"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{\"a\": 1,}").find("c.json: line 1:"), std::string::npos);
  EXPECT_NE(ErrorOf("[1, 2]").find("must be an object"), std::string::npos);
  EXPECT_NE(ErrorOf("{\"x\": 1, \"x\": 2}").find("duplicate key 'x'"), std::string::npos);
  EXPECT_NE(ErrorOf("{\"robot\": {\"max_speed_deg_s\": [1, 1, 1, 1, 1, 0]}}")
                .find("joint speed limits must be > 0"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("{}"), "");
}

// --print-config's output is a configuration that reproduces itself.
TEST(Config, PrintedConfigRoundTrips) {
  JobOptions job = DefaultAnalyzeJob();
  ApplyConfig(
      "c.json",
      R"({"robot": {"model": "ur3e"}, "placement": {"translation_mm": [1, 2, 3], "rotation_rpy_deg": [10, 20, 30]},
                            "surface": {"viewpoint_mm": [0, 0, 500]}, "kinematics": {"branch": "best_per_point"}})",
      job);
  const std::string printed = ConfigJson(job);
  JobOptions again = DefaultAnalyzeJob();
  ApplyConfig("printed.json", printed, again);
  EXPECT_EQ(ConfigJson(again), printed);
  const auto base_from_part = [](const JobOptions& j) {
    return std::get<OriginPlacement>(j.robot.placement).base_from_part.matrix();
  };
  EXPECT_LT((base_from_part(again) - base_from_part(job)).norm(), 1e-12);
  EXPECT_EQ(again.robot.robot.name, "ur3e");
  EXPECT_EQ(again.robot.robot.d_m, job.robot.robot.d_m);
}

// An OPW table: the arm it describes, with its own limits (required), printed back as an OPW table;
// the built-in KR 6 R700 sixx written as a table is the same arm (FK equal to 1e-12).
TEST(Config, OpwTableMakesThatArm) {
  const std::string kr6 = R"({"robot": {"opw": {"name": "my_kr6", "a1_m": 0.025, "a2_m": -0.035, "b_m": 0,
      "c1_m": 0.4, "c2_m": 0.315, "c3_m": 0.365, "c4_m": 0.08, "offset_deg": [0, -90, 0, 0, 0, 0],
      "sign": [-1, 1, 1, -1, 1, -1]},
    "lower_limit_deg": [-170, -190, -120, -185, -120, -350], "upper_limit_deg": [170, 45, 156, 185, 120, 350],
    "max_speed_deg_s": [360, 300, 360, 381, 388, 615]},
    "kinematics": {"branch": "back-down-flip"}})";
  JobOptions job = DefaultAnalyzeJob();
  ApplyConfig("c.json", kr6, job);
  const RobotModel& r = job.robot.robot;
  EXPECT_EQ(r.structure, RobotStructure::kOpw);
  EXPECT_EQ(r.name, "my_kr6");
  const RobotModel builtin = BuiltInRobot("kr6_r700_sixx");
  Joints q;
  q << 0.3, -1.2, 0.8, 0.4, 0.9, -0.5;
  EXPECT_LT((TcpPose(r, q).matrix() - TcpPose(builtin, q).matrix()).norm(), 1e-12);
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(r.upper_limit_rad[i], builtin.upper_limit_rad[i], 1e-14);
    EXPECT_NEAR(r.max_speed_rad_s[i], builtin.max_speed_rad_s[i], 1e-14);
  }
  EXPECT_EQ(BranchName(job.robot.branch.named, r.structure), "back-down-flip");
  const std::string printed = ConfigJson(job);
  EXPECT_NE(printed.find("\"opw\""), std::string::npos);
  EXPECT_NE(printed.find("\"branch\": \"back-down-flip\""), std::string::npos);
  JobOptions again = DefaultAnalyzeJob();
  ApplyConfig("printed.json", printed, again);
  EXPECT_EQ(ConfigJson(again), printed);
}

TEST(Config, UrdfSectionErrors) {
  EXPECT_NE(ErrorOf("{\"robot\": {\"urdf\": {}}}").find("needs \"file\""), std::string::npos);
  EXPECT_NE(ErrorOf("{\"robot\": {\"model\": \"ur5\", \"urdf\": {\"file\": \"a.urdf\"}}}").find("not both"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{\"robot\": {\"urdf\": {\"file\": \"/nonexistent/a.urdf\"}}}").find("a.urdf: cannot open"),
            std::string::npos);
}

TEST(Config, OpwTableErrorsSayWhatIsMissing) {
  const std::string lengths =
      R"("a1_m": 0.1, "a2_m": -0.135, "b_m": 0, "c1_m": 0.615, "c2_m": 0.705, "c3_m": 0.755, "c4_m": 0.085)";
  const std::string limits = R"("lower_limit_deg": [-180, -100, -60, -200, -120, -400],
      "upper_limit_deg": [180, 110, 65, 200, 120, 400], "max_speed_deg_s": [150, 150, 150, 360, 360, 450])";
  EXPECT_EQ(ErrorOf("{\"robot\": {\"opw\": {" + lengths + "}, " + limits + "}}"), "");
  EXPECT_NE(ErrorOf("{\"robot\": {\"opw\": {" + lengths + "}}}").find("needs the arm's own limits"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{\"robot\": {\"opw\": {\"a1_m\": 0.1}, " + limits + "}}").find("needs a1_m, a2_m"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{\"robot\": {\"opw\": {" + lengths + ", \"sign\": [1, 1, 0, 1, 1, 1]}, " + limits + "}}")
                .find("must contain only 1 and -1"),
            std::string::npos);
  std::string zero_c2 = lengths;
  zero_c2.replace(zero_c2.find("0.705"), 5, "0");
  EXPECT_NE(ErrorOf("{\"robot\": {\"opw\": {" + zero_c2 + "}, " + limits + "}}").find("c2"),
            std::string::npos);
  EXPECT_NE(ErrorOf("{\"robot\": {\"opw\": {" + lengths + "}, \"dh\": {}, " + limits + "}}").find("not several"),
            std::string::npos);
}

}  // namespace
}  // namespace surfcap

namespace surfcap {
namespace {

// The commented example documents the defaults: applying it changes nothing.
TEST(Config, ExampleConfigStatesTheDefaults) {
  JobOptions job = DefaultAnalyzeJob();
  ApplyConfigFile(std::string(SURFCAP_SOURCE_DIR) + "/tools/example-config.json", job);
  EXPECT_EQ(ConfigJson(job), ConfigJson(DefaultAnalyzeJob()));
}

}  // namespace
}  // namespace surfcap
