#include "kinematics/arms/inverse_kinematics.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "kinematics/chain/numerical_inverse_kinematics.h"

namespace surfcap {

const char* IkStatusName(IkStatus s) {
  switch (s) {
    case IkStatus::kOk:
      return "ok";
    case IkStatus::kUnreachable:
      return "unreachable";
    case IkStatus::kOutsideJointLimits:
      return "outside_joint_limits";
    case IkStatus::kShoulderSingular:
      return "shoulder_singular";
    case IkStatus::kElbowSingular:
      return "elbow_singular";
    case IkStatus::kWristSingular:
      return "wrist_singular";
  }
  return "unknown";
}

std::string BranchName(Branch b, RobotStructure structure) {
  if (structure == RobotStructure::kGeneral) {
    return std::string((b & 1) ? "s-" : "s+") + ((b & 2) ? "e-" : "e+") + ((b & 4) ? "w-" : "w+");
  }
  const bool opw = structure == RobotStructure::kOpw;
  const char* shoulder = (b & 1) ? (opw ? "back" : "right") : (opw ? "front" : "left");
  return std::string(shoulder) + ((b & 2) ? "-down" : "-up") + ((b & 4) ? "-flip" : "-noflip");
}

Branch ParseBranch(const std::string& name) {
  for (Branch b = 0; b < kBranchCount; ++b) {
    for (RobotStructure s : {RobotStructure::kUr, RobotStructure::kOpw, RobotStructure::kGeneral})
      if (BranchName(b, s) == name) return b;
  }
  return -1;
}

namespace {

// x - 2 pi round(x / 2 pi): in [-pi, pi], as std::remainder(x, 2 pi) but several times cheaper (glibc's
// remainder is exact for any x; joint angles here are within a few turns, where this is within 1 ulp).
double WrapToPi(double x) {
  constexpr double kTwoPi = 2 * M_PI;
  return x - kTwoPi * std::nearbyint(x * (1 / kTwoPi));
}

}  // namespace

bool PoseMatches(const Eigen::Isometry3d& actual, const Eigen::Isometry3d& target, double tolerance,
                 double* position_error_m, double* rotation_error_rad) {
  const double p = (actual.translation() - target.translation()).norm();
  const double r = (actual.linear() - target.linear()).norm() / std::sqrt(2.0);
  if (position_error_m) *position_error_m = p;
  if (rotation_error_rad) *rotation_error_rad = r;
  return p <= tolerance && r <= tolerance;
}

bool WrapIntoLimits(const RobotModel& robot, Joints& q) {
  bool all = true;
  for (int i = 0; i < 6; ++i) {
    const double lo = robot.lower_limit_rad[i], hi = robot.upper_limit_rad[i];
    // Nearest representative to 0 first, then walk outwards.
    const double base = WrapToPi(q[i]);
    bool found = false;
    for (int k = 0; k <= 4 && !found; ++k) {
      for (double candidate : {base + 2 * M_PI * k, base - 2 * M_PI * k}) {
        if (candidate >= lo && candidate <= hi) {
          q[i] = candidate;
          found = true;
          break;
        }
      }
    }
    all = all && found;
  }
  return all;
}

namespace {

double Clamp1(double x) { return std::max(-1.0, std::min(1.0, x)); }

}  // namespace

namespace {

// What all branches share: the flange pose and the wrist centre.
struct IkSetup {
  bool valid = false;
  Eigen::Isometry3d T06;
  Eigen::Vector3d x6, y6, z6, p06;
  double psi = 0, shoulder_c = 0;
  bool shoulder_singular = false;
};

IkSetup Prepare(const RobotModel& robot, const Eigen::Isometry3d& base_from_tcp, const IkOptions& options) {
  IkSetup s;
  if (!base_from_tcp.matrix().allFinite()) return s;
  s.T06 = base_from_tcp * robot.flange_from_tcp.inverse();
  s.x6 = s.T06.linear().col(0);
  s.y6 = s.T06.linear().col(1);
  s.z6 = s.T06.linear().col(2);
  s.p06 = s.T06.translation();
  const Eigen::Vector3d p05 = s.p06 - robot.d_m[5] * s.z6;
  const double r = std::hypot(p05.x(), p05.y());
  const double d4 = robot.d_m[3];
  if (r < std::abs(d4) - options.singular_tolerance || r == 0) return s;  // inside the shoulder's cylinder
  s.psi = std::atan2(p05.y(), p05.x());
  s.shoulder_c = Clamp1(d4 / r);
  s.shoulder_singular = std::sqrt(std::max(0.0, r * r - d4 * d4)) < options.singular_tolerance;
  s.valid = true;
  return s;
}

// Rotation by `angle` about the unit axis x or z, written out (no Eigen::AngleAxis in the hot path).
Eigen::Matrix3d RotZ(double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

// What one (shoulder, wrist) pair determines before the elbow: q1, q5, q6, q234 and the planar
// two-link problem (x, y) of the elbow, with the pair's status. Not reachable: no elbow solution.
struct ArmPlane {
  bool reachable = false;
  IkStatus status = IkStatus::kOk;
  double q1 = 0, q5 = 0, q6 = 0, q234 = 0, x = 0, y = 0, q3_abs = 0;
};

ArmPlane SolveArmPlane(const RobotModel& robot, const IkSetup& k, bool right, bool flip,
                       const IkOptions& options) {
  const ArmPlane unreachable;
  const double d1 = robot.d_m[0], a2 = robot.a_m[1], a3 = robot.a_m[2], d4 = robot.d_m[3], d5 = robot.d_m[4],
               d6 = robot.d_m[5];
  const double eps = options.singular_tolerance;
  IkStatus status = k.shoulder_singular ? IkStatus::kShoulderSingular : IkStatus::kOk;
  const double q1 = k.psi + M_PI / 2 + (right ? -1 : 1) * std::acos(k.shoulder_c);
  const double s1 = std::sin(q1), c1 = std::cos(q1);
  const Eigen::Vector3d z1(s1, -c1, 0);  // axis of joints 2, 3, 4 in base
  const double c5_raw = (z1.dot(k.p06) - d4) / d6;
  if (std::abs(c5_raw) > 1 + 1e-12) return unreachable;  // this shoulder root cannot orient the flange
  const double q5 = (flip ? -1 : 1) * std::acos(Clamp1(c5_raw));
  const double s5 = std::sin(q5), c5 = std::cos(q5);
  double q6;
  if (std::abs(s5) < eps) {
    status = IkStatus::kWristSingular;  // q4 + q6 only: choose q6 = 0
    q6 = 0;
  } else {
    q6 = std::atan2(-z1.dot(k.y6) / s5, z1.dot(k.x6) / s5);
  }
  // Frame 1 seen from the base, then R16 = Rz(q234) Rx(pi/2) Rz(q5) Rx(-pi/2) Rz(q6).
  Eigen::Matrix3d R01;
  R01 << c1, 0, s1, s1, 0, -c1, 0, 1, 0;
  const Eigen::Matrix3d R16 = R01.transpose() * k.T06.linear();
  // M = Rx(pi/2) Rz(q5) Rx(-pi/2), written out.
  Eigen::Matrix3d M;
  M << c5, 0, -s5, 0, 1, 0, s5, 0, c5;
  const Eigen::Matrix3d Rz234 = R16 * RotZ(-q6) * M.transpose();
  const double q234 = std::atan2(Rz234(1, 0), Rz234(0, 0));
  // Planar problem in frame 1: the origin of frame 3 (the wrist's first joint).
  const Eigen::Vector3d p16 = R01.transpose() * (k.p06 - Eigen::Vector3d(0, 0, d1));
  const Eigen::Vector3d z6_1 = R16.col(2);
  const double x = p16.x() - d6 * z6_1.x() - d5 * std::sin(q234);
  const double y = p16.y() - d6 * z6_1.y() + d5 * std::cos(q234);
  const double c3_raw = (x * x + y * y - a2 * a2 - a3 * a3) / (2 * a2 * a3);
  if (std::abs(c3_raw) > 1 + 1e-12) return unreachable;
  if (std::abs(c3_raw) > 1 - eps && status == IkStatus::kOk) status = IkStatus::kElbowSingular;
  return {true, status, q1, q5, q6, q234, x, y, std::acos(Clamp1(c3_raw))};
}

// Both elbow solutions of one (shoulder, wrist) pair: everything but q2 and q3 is shared.
// out[0] is elbow up, out[1] elbow down (empty when that branch does not exist or fails verification).
void SolveShoulderWrist(const RobotModel& robot, const Eigen::Isometry3d& base_from_tcp, const IkSetup& k,
                        bool right, bool flip, const IkOptions& options, std::optional<IkSolution> out[2],
                        int only_elbow = -1) {
  out[0].reset();
  out[1].reset();
  const ArmPlane plane = SolveArmPlane(robot, k, right, flip, options);
  if (!plane.reachable) return;
  const double a2 = robot.a_m[1], a3 = robot.a_m[2];
  const double q1 = plane.q1, q5 = plane.q5, q6 = plane.q6, q234 = plane.q234, x = plane.x, y = plane.y,
               q3_abs = plane.q3_abs;
  const IkStatus status = plane.status;
  // The two signs of q3; each goes to the elbow side (up: above the shoulder-wrist line, base +z being
  // frame 1's y) that it produces. When both land on one side (only at the singularity), the +q3 root
  // is up and the -q3 root down.
  double q2s[2], q3s[2];
  bool up[2];
  for (int j = 0; j < 2; ++j) {
    const double q3c = (j == 0 ? 1 : -1) * q3_abs;
    q3s[j] = q3c;
    q2s[j] = std::atan2(y, x) - std::atan2(a3 * std::sin(q3c), a2 + a3 * std::cos(q3c));
    const double ex = a2 * std::cos(q2s[j]), ey = a2 * std::sin(q2s[j]);
    up[j] = (x * ey - y * ex) * (x >= 0 ? 1.0 : -1.0) > 0;
  }
  const int up_index = up[0] != up[1] ? (up[0] ? 0 : 1) : 0;
  for (int elbow = 0; elbow < 2; ++elbow) {  // 0 up, 1 down
    if (only_elbow >= 0 && elbow != only_elbow) continue;
    const int j = elbow == 0 ? up_index : 1 - up_index;
    IkSolution s;
    s.branch = (right ? 1 : 0) | (elbow ? 2 : 0) | (flip ? 4 : 0);
    s.q << q1, q2s[j], q3s[j], q234 - q2s[j] - q3s[j], q5, q6;
    for (int i = 0; i < 6; ++i) s.q[i] = WrapToPi(s.q[i]);
    IkStatus st = status;
    if (!WrapIntoLimits(robot, s.q) && st == IkStatus::kOk) st = IkStatus::kOutsideJointLimits;
    s.status = st;
    if (!s.q.allFinite()) continue;
    if (options.verify) {
      if (!PoseMatches(TcpPose(robot, s.q), base_from_tcp, options.verify_tolerance, &s.position_error_m,
                       &s.rotation_error_rad))
        continue;
    }
    out[elbow] = s;
  }
}

// The OPW closed form's candidate finished as the UR branches are: a status, angles in (-pi, pi] and
// then into the limits, and (options.verify) the FK check. False where the check fails.
bool FinishOpwCandidate(const RobotModel& robot, const Eigen::Isometry3d& base_from_tcp,
                        const OpwCandidate& c, const IkOptions& options, IkSolution& s) {
  s.branch = c.branch;
  s.status = c.wrist_singular      ? IkStatus::kWristSingular
             : c.shoulder_singular ? IkStatus::kShoulderSingular
             : c.elbow_singular    ? IkStatus::kElbowSingular
                                   : IkStatus::kOk;
  s.q = c.q;
  for (int i = 0; i < 6; ++i) s.q[i] = WrapToPi(s.q[i]);
  if (!WrapIntoLimits(robot, s.q) && s.status == IkStatus::kOk) s.status = IkStatus::kOutsideJointLimits;
  if (!s.q.allFinite()) return false;
  if (!options.verify) return true;
  return PoseMatches(TcpPose(robot, s.q), base_from_tcp, options.verify_tolerance, &s.position_error_m,
                     &s.rotation_error_rad);
}

std::vector<OpwCandidate> OpwCandidates(const RobotModel& robot, const Eigen::Isometry3d& base_from_tcp,
                                        const IkOptions& options) {
  if (!base_from_tcp.matrix().allFinite()) return {};
  return OpwInverse(robot.opw, base_from_tcp * robot.flange_from_tcp.inverse(), options.singular_tolerance);
}

std::vector<IkSolution> OpwInverseKinematics(const RobotModel& robot, const Eigen::Isometry3d& base_from_tcp,
                                             const IkOptions& options) {
  std::vector<IkSolution> solutions;
  for (const OpwCandidate& c : OpwCandidates(robot, base_from_tcp, options)) {
    IkSolution s;
    if (FinishOpwCandidate(robot, base_from_tcp, c, options, s)) solutions.push_back(s);
  }
  std::sort(solutions.begin(), solutions.end(),
            [](const IkSolution& a, const IkSolution& b) { return a.branch < b.branch; });
  return solutions;
}

// A numerical solution as an IkSolution on the branch its label names (the first one found per label).
std::vector<IkSolution> GeneralInverseKinematics(const RobotModel& robot,
                                                 const Eigen::Isometry3d& base_from_tcp,
                                                 const IkOptions& options, Branch only_branch = -1) {
  std::vector<IkSolution> solutions;
  if (!base_from_tcp.matrix().allFinite()) return solutions;
  const auto done = [only_branch](const std::vector<NumericalIkSolution>& found) {
    return only_branch >= 0 && found.back().label == only_branch;
  };
  bool seen[kBranchCount] = {};
  for (const NumericalIkSolution& n :
       NumericalInverseKinematics(robot.chain, base_from_tcp * robot.flange_from_tcp.inverse(),
                                  robot.lower_limit_rad, robot.upper_limit_rad, {}, done)) {
    if (seen[n.label] || (only_branch >= 0 && n.label != only_branch)) continue;
    seen[n.label] = true;
    IkSolution s;
    s.branch = n.label;
    s.q = n.q;
    s.status = WrapIntoLimits(robot, s.q) ? IkStatus::kOk : IkStatus::kOutsideJointLimits;
    if (options.verify && !PoseMatches(TcpPose(robot, s.q), base_from_tcp, options.verify_tolerance,
                                       &s.position_error_m, &s.rotation_error_rad))
      continue;
    solutions.push_back(s);
  }
  std::sort(solutions.begin(), solutions.end(),
            [](const IkSolution& a, const IkSolution& b) { return a.branch < b.branch; });
  return solutions;
}

}  // namespace

std::vector<IkSolution> InverseKinematics(const RobotModel& robot, const Eigen::Isometry3d& base_from_tcp,
                                          const IkOptions& options) {
  if (robot.structure == RobotStructure::kOpw) return OpwInverseKinematics(robot, base_from_tcp, options);
  if (robot.structure == RobotStructure::kGeneral)
    return GeneralInverseKinematics(robot, base_from_tcp, options);
  std::vector<IkSolution> solutions;
  const IkSetup setup = Prepare(robot, base_from_tcp, options);
  if (!setup.valid) return solutions;
  std::optional<IkSolution> pair[kBranchCount / 2][2];
  for (int p = 0; p < kBranchCount / 2; ++p)
    SolveShoulderWrist(robot, base_from_tcp, setup, p & 1, p & 2, options, pair[p]);
  for (Branch b = 0; b < kBranchCount; ++b) {  // ordered by branch index: bit 0 shoulder, 1 elbow, 2 wrist
    const auto& s = pair[(b & 1) | ((b & 4) >> 1)][(b & 2) >> 1];
    if (s) solutions.push_back(*s);
  }
  return solutions;
}

std::array<IkStatus, kBranchCount> BranchIkStatuses(const RobotModel& robot,
                                                    const Eigen::Isometry3d& base_from_tcp,
                                                    const IkOptions& options) {
  std::array<IkStatus, kBranchCount> out;
  out.fill(IkStatus::kUnreachable);
  bool full_turns = robot.structure == RobotStructure::kUr;
  for (int i = 0; i < 6; ++i)
    full_turns = full_turns && robot.upper_limit_rad[i] - robot.lower_limit_rad[i] >= 2 * M_PI;
  if (!full_turns) {  // limits can exclude one elbow root and not the other (or not UR): solve everything
    IkOptions unverified = options;
    unverified.verify = false;
    for (const IkSolution& s : InverseKinematics(robot, base_from_tcp, unverified)) out[s.branch] = s.status;
    return out;
  }
  const IkSetup setup = Prepare(robot, base_from_tcp, options);
  if (!setup.valid) return out;
  for (int p = 0; p < kBranchCount / 2; ++p) {
    const bool right = p & 1, flip = p & 2;
    const ArmPlane plane = SolveArmPlane(robot, setup, right, flip, options);
    if (!plane.reachable) continue;
    for (int elbow = 0; elbow < 2; ++elbow)
      out[(right ? 1 : 0) | (elbow ? 2 : 0) | (flip ? 4 : 0)] = plane.status;
  }
  return out;
}

std::optional<IkSolution> InverseKinematicsOnBranch(const RobotModel& robot,
                                                    const Eigen::Isometry3d& base_from_tcp, Branch branch,
                                                    const IkOptions& options) {
  if (branch < 0 || branch >= kBranchCount) return std::nullopt;
  if (robot.structure == RobotStructure::kOpw) {
    for (const OpwCandidate& c : OpwCandidates(robot, base_from_tcp, options)) {
      IkSolution s;
      if (c.branch == branch && FinishOpwCandidate(robot, base_from_tcp, c, options, s)) return s;
    }
    return std::nullopt;
  }
  if (robot.structure == RobotStructure::kGeneral) {
    const std::vector<IkSolution> s = GeneralInverseKinematics(robot, base_from_tcp, options, branch);
    if (s.empty()) return std::nullopt;
    return s.front();
  }
  const IkSetup setup = Prepare(robot, base_from_tcp, options);
  if (!setup.valid) return std::nullopt;
  std::optional<IkSolution> pair[2];
  SolveShoulderWrist(robot, base_from_tcp, setup, branch & 1, branch & 4, options, pair, (branch & 2) >> 1);
  return pair[(branch & 2) >> 1];
}

}  // namespace surfcap
