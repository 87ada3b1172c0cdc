#include "kinematics/robot_model.h"

#include <cmath>
#include <stdexcept>

namespace surfcap {
namespace {

struct Table {
  const char* name;
  double d1, a2, a3, d4, d5, d6;
  std::array<double, 6> speed_deg_s;
};

// Universal Robots' published standard DH parameters (m) and maximum joint speeds (deg/s).
const Table kTables[] = {
    {"ur3", 0.1519, -0.24365, -0.21325, 0.11235, 0.08535, 0.0819, {180, 180, 180, 360, 360, 360}},
    {"ur5", 0.089159, -0.425, -0.39225, 0.10915, 0.09465, 0.0823, {180, 180, 180, 180, 180, 180}},
    {"ur10", 0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922, {120, 120, 180, 180, 180, 180}},
    {"ur3e", 0.15185, -0.24355, -0.2132, 0.13105, 0.08535, 0.0921, {180, 180, 180, 360, 360, 360}},
    {"ur5e", 0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996, {180, 180, 180, 180, 180, 180}},
    {"ur10e", 0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655, {120, 120, 180, 180, 180, 180}},
};

}  // namespace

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
  if (!flange_from_tcp.matrix().allFinite()) fail("non-finite tool transform");
}

std::vector<std::string> BuiltInRobotNames() {
  std::vector<std::string> names;
  for (const Table& t : kTables) names.emplace_back(t.name);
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
    return m;
  }
  std::string known;
  for (const Table& t : kTables) known += std::string(known.empty() ? "" : ", ") + t.name;
  throw std::invalid_argument("unknown robot model '" + name + "' (built in: " + known + ")");
}

}  // namespace surfcap
