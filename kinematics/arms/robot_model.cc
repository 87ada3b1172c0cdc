#include "kinematics/arms/robot_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "kinematics/chain/opw_detection.h"

namespace surfcap {
namespace {

struct Table {
  const char* name;
  double d1, a2, a3, d4, d5, d6;
  std::array<double, 6> speed_deg_s;
};

// Universal Robots' published standard DH parameters (m) and maximum joint speeds (deg/s).
constexpr const char* kUrSource =
    "Universal Robots, \"DH parameters for calculations of kinematics and dynamics\" and the arm's "
    "technical specifications (speeds); joint limits +-360 deg";

const Table kTables[] = {
    {"ur3", 0.1519, -0.24365, -0.21325, 0.11235, 0.08535, 0.0819, {180, 180, 180, 360, 360, 360}},
    {"ur5", 0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823, {180, 180, 180, 180, 180, 180}},
    {"ur10", 0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922, {120, 120, 180, 180, 180, 180}},
    {"ur3e", 0.15185, -0.24355, -0.2132, 0.13105, 0.08535, 0.0921, {180, 180, 180, 360, 360, 360}},
    {"ur5e", 0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996, {180, 180, 180, 180, 180, 180}},
    {"ur10e", 0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655, {120, 120, 180, 180, 180, 180}},
};

// OPW arms: geometry from the ROS-Industrial opw_kinematics parameter sets, checked here against the
// joint origins of the manufacturers' ROS-Industrial URDFs (tests/kinematics/opw_kinematics_test.cc);
// joint position and speed limits from the manufacturers' product specifications as the same URDFs
// carry them.
struct OpwTable {
  const char* name;
  double a1, a2, b, c1, c2, c3, c4;
  std::array<double, 6> offset_rad, sign, lower_deg, upper_deg, speed_deg_s;
  const char* source;
};

const OpwTable kOpwTables[] = {
    {"irb2400_10",
     0.100,
     -0.135,
     0,
     0.615,
     0.705,
     0.755,
     0.085,
     {0, 0, -M_PI / 2, 0, 0, 0},
     {1, 1, 1, 1, 1, 1},
     {-180, -100, -60, -200, -120, -400},
     {180, 110, 65, 200, 120, 400},
     {150, 150, 150, 360, 360, 450},
     "ABB IRB 2400 product specification; ROS-Industrial abb_irb2400_support"},
    {"irb6700_235_265",
     0.320,
     -0.200,
     0,
     0.780,
     1.135,
     1.1825,
     0.200,
     {0, 0, -M_PI / 2, 0, 0, 0},
     {1, 1, 1, 1, 1, 1},
     {-170, -65, -180, -300, -130, -360},
     {170, 85, 70, 300, 130, 360},
     {100, 90, 90, 170, 120, 190},
     "ABB IRB 6700 product specification (235 kg / 2.65 m variant); ROS-Industrial abb_irb6700_support"},
    {"kr6_r700_sixx",
     0.025,
     -0.035,
     0,
     0.400,
     0.315,
     0.365,
     0.080,
     {0, -M_PI / 2, 0, 0, 0, 0},
     {-1, 1, 1, -1, 1, -1},
     {-170, -190, -120, -185, -120, -350},
     {170, 45, 156, 185, 120, 350},
     {360, 300, 360, 381, 388, 615},
     "KUKA KR AGILUS sixx specification (KR 6 R700 sixx); ROS-Industrial kuka_kr6_support"},
    {"kr120_r2500_pro",
     0.350,
     0.041,
     0,
     0.675,
     1.150,
     1.000,
     0.215,
     {0, -M_PI / 2, 0, 0, 0, 0},
     {-1, 1, 1, -1, 1, -1},
     {-185, -155, -130, -350, -130, -350},
     {185, 35, 154, 350, 130, 350},
     {156, 156, 156, 330, 330, 615},
     "KUKA KR QUANTEC pro specification (KR 120 R2500 pro); ROS-Industrial kuka_kr120_support"},
};

}  // namespace

const char* RobotStructureName(RobotStructure s) {
  switch (s) {
    case RobotStructure::kUr:
      return "ur";
    case RobotStructure::kOpw:
      return "opw";
    case RobotStructure::kGeneral:
      return "general";
  }
  return "unknown";
}

RobotModel OpwRobot(const std::string& name, const OpwGeometry& geometry,
                    const std::array<double, 6>& lower_deg, const std::array<double, 6>& upper_deg,
                    const std::array<double, 6>& speed_deg_s) {
  RobotModel m;
  m.name = name;
  m.structure = RobotStructure::kOpw;
  m.opw = geometry;
  m.chain = OpwChain(geometry);
  for (int i = 0; i < 6; ++i) {
    m.lower_limit_rad[i] = lower_deg[i] * M_PI / 180.0;
    m.upper_limit_rad[i] = upper_deg[i] * M_PI / 180.0;
    m.max_speed_rad_s[i] = speed_deg_s[i] * M_PI / 180.0;
  }
  m.flange_from_tcp = Eigen::Translation3d(0, 0, kDefaultToolLength_m) * Eigen::Isometry3d::Identity();
  return m;
}

RobotModel ChainRobot(const std::string& name, const JointChain& chain,
                      const std::array<double, 6>& lower_rad, const std::array<double, 6>& upper_rad,
                      const std::array<double, 6>& speed_rad_s) {
  RobotModel m;
  m.name = name;
  m.chain = chain;
  m.lower_limit_rad = lower_rad;
  m.upper_limit_rad = upper_rad;
  m.max_speed_rad_s = speed_rad_s;
  m.flange_from_tcp = Eigen::Translation3d(0, 0, kDefaultToolLength_m) * Eigen::Isometry3d::Identity();
  if (const std::optional<OpwGeometry> g = DetectOpwGeometry(chain)) {
    m.structure = RobotStructure::kOpw;
    m.opw = *g;
  } else {
    m.structure = RobotStructure::kGeneral;
  }
  return m;
}

bool RobotModel::HasAccelLimits() const {
  return std::all_of(max_accel_rad_s2.begin(), max_accel_rad_s2.end(), [](double a) { return a > 0; });
}

void RobotModel::Check() const {
  auto fail = [this](const std::string& what) {
    throw std::invalid_argument("robot '" + name + "': " + what);
  };
  for (int i = 0; i < 6; ++i) {
    if (!std::isfinite(d_m[i]) || !std::isfinite(a_m[i]) || !std::isfinite(alpha_rad[i]))
      fail("non-finite DH value");
    if (!(max_speed_rad_s[i] > 0) || !std::isfinite(max_speed_rad_s[i]))
      fail("joint speed limits must be > 0");
    if (!(lower_limit_rad[i] < upper_limit_rad[i]))
      fail("each lower joint limit must be below the upper one");
    if (!(max_accel_rad_s2[i] >= 0) || !std::isfinite(max_accel_rad_s2[i]))
      fail("joint acceleration limits must be > 0 (or all 0: not known)");
  }
  if (!HasAccelLimits() && *std::max_element(max_accel_rad_s2.begin(), max_accel_rad_s2.end()) > 0)
    fail("give an acceleration limit for every joint, or none");
  if (!flange_from_tcp.matrix().allFinite()) fail("non-finite tool transform");
  if (structure == RobotStructure::kOpw) {
    const OpwGeometry& g = opw;
    const double lengths[] = {g.a1_m, g.a2_m, g.b_m, g.c1_m, g.c2_m, g.c3_m, g.c4_m};
    for (double v : lengths)
      if (!std::isfinite(v)) fail("non-finite OPW length");
    if (!(g.c2_m > 0)) fail("OPW c2 (joint 2 to joint 3) must be > 0");
    if (!(std::hypot(g.a2_m, g.c3_m) > 0)) fail("OPW a2 and c3 must not both be 0");
    for (int i = 0; i < 6; ++i) {
      if (g.sign[i] != 1 && g.sign[i] != -1) fail("OPW sign corrections must be 1 or -1");
      if (!std::isfinite(g.offset_rad[i])) fail("non-finite OPW joint offset");
    }
    if (!g.base_from_opw_base.matrix().allFinite() || !g.opw_flange_from_flange.matrix().allFinite())
      fail("non-finite OPW base or flange transform");
    if (!(ChainDifference(chain, OpwChain(g), 16) <= 1e-9))
      fail("the joint chain does not follow the OPW geometry (build it with OpwRobot)");
    return;
  }
  if (structure == RobotStructure::kGeneral) {
    for (const RevoluteJoint& j : chain.joints) {
      if (!j.parent_from_joint.matrix().allFinite() || !j.axis.allFinite())
        fail("non-finite joint origin or axis");
      if (std::abs(j.axis.norm() - 1) > 1e-9) fail("joint axes must be unit vectors");
    }
    if (!chain.link6_from_flange.matrix().allFinite()) fail("non-finite flange transform");
    return;
  }
  const double expected_alpha[6] = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
  for (int i = 0; i < 6; ++i) {
    if (std::abs(alpha_rad[i] - expected_alpha[i]) > 1e-12)
      fail("alpha must be [pi/2, 0, 0, pi/2, -pi/2, 0]");
  }
  if (a_m[0] != 0 || d_m[1] != 0 || d_m[2] != 0 || a_m[3] != 0 || a_m[4] != 0 || a_m[5] != 0) {
    fail("a1, d2, d3, a4, a5 and a6 must be 0 (UR structure)");
  }
  if (a_m[1] == 0 || a_m[2] == 0 || d_m[5] == 0) fail("a2, a3 and d6 must be non-zero");
}

std::vector<std::string> BuiltInRobotNames() {
  std::vector<std::string> names;
  for (const Table& t : kTables) names.emplace_back(t.name);
  for (const OpwTable& t : kOpwTables) names.emplace_back(t.name);
  return names;
}

RobotModel BuiltInRobot(const std::string& name) {
  for (const Table& t : kTables) {
    if (name != t.name) continue;
    RobotModel m;
    m.name = t.name;
    m.d_m = {t.d1, 0, 0, t.d4, t.d5, t.d6};
    m.a_m = {0, t.a2, t.a3, 0, 0, 0};
    m.alpha_rad = {M_PI / 2, 0, 0, M_PI / 2, -M_PI / 2, 0};
    for (int i = 0; i < 6; ++i) {
      m.max_speed_rad_s[i] = t.speed_deg_s[i] * M_PI / 180.0;
      m.lower_limit_rad[i] = -2 * M_PI;
      m.upper_limit_rad[i] = 2 * M_PI;
    }
    m.flange_from_tcp = Eigen::Translation3d(0, 0, kDefaultToolLength_m) * Eigen::Isometry3d::Identity();
    m.joint_names = {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                     "wrist_1_joint",      "wrist_2_joint",       "wrist_3_joint"};
    return m;
  }
  for (const OpwTable& t : kOpwTables) {
    if (name != t.name) continue;
    OpwGeometry g;
    g.a1_m = t.a1;
    g.a2_m = t.a2;
    g.b_m = t.b;
    g.c1_m = t.c1;
    g.c2_m = t.c2;
    g.c3_m = t.c3;
    g.c4_m = t.c4;
    g.offset_rad = t.offset_rad;
    g.sign = t.sign;
    RobotModel m = OpwRobot(t.name, g, t.lower_deg, t.upper_deg, t.speed_deg_s);
    if (std::string(t.name).rfind("kr", 0) == 0)  // kuka_*_support names its joints joint_a1 ... joint_a6
      m.joint_names = {"joint_a1", "joint_a2", "joint_a3", "joint_a4", "joint_a5", "joint_a6"};
    return m;
  }
  std::string known;
  for (const std::string& n : BuiltInRobotNames()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown robot model '" + name + "' (built in: " + known + ")");
}

std::string BuiltInRobotSource(const std::string& name) {
  for (const Table& t : kTables)
    if (name == t.name) return kUrSource;
  for (const OpwTable& t : kOpwTables)
    if (name == t.name) return t.source;
  throw std::invalid_argument("unknown robot model '" + name + "'");
}

}  // namespace surfcap
