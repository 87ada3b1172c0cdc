// OPW detection: the manufacturers' URDF chains are recognised, with the published lengths and a
// geometry whose chain reproduces the URDF's to 1e-9 at random joints; chains that are not OPW arms
// (the UR5, an OPW arm whose wrist axes miss each other) are not; joint 5 turned about the forearm is
// still an OPW arm (an offset on joint 4).
#include "kinematics/chain/opw_detection.h"

#include <gtest/gtest.h>

#include "kinematics/arms/forward_kinematics.h"
#include "tests/kinematics/test_chains.h"

namespace surfcap {
namespace {

TEST(OpwDetection, FindsTheBuiltInArmsInTheirUrdfs) {
  for (const test::UrdfCase& c : test::UrdfCases()) {
    const std::optional<OpwGeometry> g = DetectOpwGeometry(c.chain);
    ASSERT_TRUE(g.has_value()) << c.model;
    const OpwGeometry& published = BuiltInRobot(c.model).opw;
    // The lengths are the published ones; offsets and signs may be another equivalent choice (a joint
    // axis reversed and its neighbour's offset by pi), so the chain is compared instead.
    EXPECT_NEAR(g->a1_m, published.a1_m, 1e-12) << c.model;
    EXPECT_NEAR(g->a2_m, published.a2_m, 1e-12) << c.model;
    EXPECT_NEAR(g->b_m, published.b_m, 1e-12) << c.model;
    EXPECT_NEAR(g->c1_m, published.c1_m, 1e-12) << c.model;
    EXPECT_NEAR(g->c2_m, published.c2_m, 1e-12) << c.model;
    EXPECT_NEAR(g->c3_m, published.c3_m, 1e-12) << c.model;
    EXPECT_NEAR(g->c4_m, published.c4_m, 1e-12) << c.model;
    EXPECT_LT(ChainDifference(OpwChain(*g), c.chain, 1000), 1e-9) << c.model;
    // As a model: OPW structure, and IK through the detected geometry reproduces random poses.
    const RobotModel m =
        ChainRobot(c.model, c.chain, BuiltInRobot(c.model).lower_limit_rad,
                   BuiltInRobot(c.model).upper_limit_rad, BuiltInRobot(c.model).max_speed_rad_s);
    EXPECT_EQ(m.structure, RobotStructure::kOpw) << c.model;
    EXPECT_NO_THROW(m.Check());
  }
}

// The same arm mounted elsewhere: base turned and shifted, flange frame turned: still detected.
TEST(OpwDetection, ArbitraryBaseAndFlangeFrames) {
  JointChain c = test::UrdfCases()[2].chain;  // KR 6 R700 sixx
  const Eigen::Isometry3d base = Eigen::Translation3d(0.3, -0.2, 0.1) *
                                 Eigen::AngleAxisd(0.7, Eigen::Vector3d(0.2, 0.3, 1).normalized()) *
                                 Eigen::Isometry3d::Identity();
  c.joints[0].parent_from_joint = base * c.joints[0].parent_from_joint;
  c.link6_from_flange = c.link6_from_flange * Eigen::Translation3d(0.01, 0.02, 0.05) *
                        Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitX());
  const std::optional<OpwGeometry> g = DetectOpwGeometry(c);
  ASSERT_TRUE(g.has_value());
  EXPECT_LT(ChainDifference(OpwChain(*g), c, 1000), 1e-9);
}

TEST(OpwDetection, WristTurnedAboutTheForearmIsStillOpw) {
  JointChain turned = test::UrdfCases()[0].chain;
  turned.joints[4].axis = Eigen::Vector3d(0, 1, 1e-3).normalized();
  const std::optional<OpwGeometry> g = DetectOpwGeometry(turned);
  ASSERT_TRUE(g.has_value());
  EXPECT_NEAR(g->offset_rad[3], -1e-3, 1e-9);
}

TEST(OpwDetection, RefusesChainsThatAreNotOpw) {
  EXPECT_FALSE(DetectOpwGeometry(test::DhChain(BuiltInRobot("ur5"))).has_value());  // offset wrist
  JointChain offset = test::UrdfCases()[0].chain;                                   // IRB 2400
  offset.joints[4].parent_from_joint.translation().z() += 1e-3;  // joint 5 misses joint 4 by 1 mm
  EXPECT_FALSE(DetectOpwGeometry(offset).has_value());
  JointChain leaning = test::UrdfCases()[0].chain;
  leaning.joints[4].axis = Eigen::Vector3d(1e-3, 1, 0).normalized();  // joint 5 not perpendicular to 4
  EXPECT_FALSE(DetectOpwGeometry(leaning).has_value());
  JointChain skew = test::UrdfCases()[0].chain;
  skew.joints[2].axis = Eigen::Vector3d(1e-3, 1, 0).normalized();  // joint 3 not parallel to joint 2
  EXPECT_FALSE(DetectOpwGeometry(skew).has_value());
}

}  // namespace
}  // namespace surfcap
