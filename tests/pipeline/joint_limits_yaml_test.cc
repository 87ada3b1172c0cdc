#include "pipeline/io/joint_limits_yaml.h"

#include <gtest/gtest.h>

#include "pipeline/io/errors.h"

namespace surfcap {
namespace {

const std::array<std::string, 6> kUr = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                                        "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};

std::string MoveItFile(const std::string& prefix, const std::string& last_joint_extra = "") {
  std::string text = "# These limits are used by MoveIt\njoint_limits:\n";
  for (int j = 0; j < 6; ++j) {
    text += "  " + prefix + kUr[j] + ":\n    has_acceleration_limits: true\n    max_acceleration: " +
            std::to_string(5 + j) + ".0\n";
    if (j == 1) text += "    has_velocity_limits: true\n    max_velocity: 2.5\n";
    if (j == 5) text += last_joint_extra;
  }
  return text;
}

std::string ErrorOf(const std::string& text) {
  try {
    ReadJointLimitsYaml("limits.yaml", text, kUr);
  } catch (const SurfcapError& e) {
    EXPECT_EQ(e.code(), kExitBadConfig);
    return e.what();
  }
  return "";
}

TEST(JointLimitsYaml, MoveItFileWithAndWithoutPrefix) {
  for (const std::string prefix : {"", "ur5_"}) {
    const JointLimitsYaml l = ReadJointLimitsYaml("limits.yaml", MoveItFile(prefix), kUr);
    for (int j = 0; j < 6; ++j) EXPECT_EQ(l.max_accel_rad_s2[j], 5 + j) << prefix << j;
    EXPECT_EQ(l.max_speed_rad_s[1], 2.5);
    EXPECT_FALSE(l.max_speed_rad_s[0]);
  }
}

TEST(JointLimitsYaml, AnchorsAndAliasesResolve) {
  std::string text = "acc: &acc 7.5\njoint_limits:\n";
  for (const std::string& j : kUr) text += "  " + j + ": {has_acceleration_limits: true, max_acceleration: *acc}\n";
  const JointLimitsYaml l = ReadJointLimitsYaml("limits.yaml", text, kUr);
  for (double a : l.max_accel_rad_s2) EXPECT_EQ(a, 7.5);
}

TEST(JointLimitsYaml, ProblemsNameTheFileAndTheJoint) {
  std::string no_accel = MoveItFile("");
  no_accel.replace(no_accel.rfind("has_acceleration_limits: true"), 29, "has_acceleration_limits: false");
  EXPECT_NE(ErrorOf(no_accel).find("limits.yaml: joint 'wrist_3_joint' has no acceleration limit"), std::string::npos);
  std::string zero = MoveItFile("");
  zero.replace(zero.rfind("max_acceleration: 10.0"), 22, "max_acceleration: 0");
  EXPECT_NE(ErrorOf(zero).find("max_acceleration is not a number > 0"), std::string::npos) << ErrorOf(zero);
  std::string missing = MoveItFile("");
  missing.replace(missing.find("elbow_joint"), 11, "elbow");
  EXPECT_NE(ErrorOf(missing).find("no entry for joint 'elbow_joint'"), std::string::npos);
  EXPECT_NE(ErrorOf(MoveItFile("a_") + MoveItFile("b_").substr(MoveItFile("b_").find('\n', 40) + 1))
                .find("limits.yaml: two entries for joint 'shoulder_pan_joint'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("joint_limits: [1, 2").find("limits.yaml: not a joint_limits YAML file"), std::string::npos);
  EXPECT_NE(ErrorOf("robot: ur5\n").find("limits.yaml: no joint_limits map"), std::string::npos);
  EXPECT_NE(ErrorOf("").find("limits.yaml: no joint_limits map"), std::string::npos);
}

}  // namespace
}  // namespace surfcap
