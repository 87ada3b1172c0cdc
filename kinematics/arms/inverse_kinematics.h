// Inverse kinematics: all up to 8 solutions of a TCP pose. UR-type arms in closed form below; OPW arms
// (robot.structure == kOpw) in closed form through opw_kinematics.h; other chains (kGeneral)
// numerically (numerical_inverse_kinematics.h, one solution per sign label). The same statuses, limits
// and verification for all.
//
// The derivation follows Hawkins, "Analytic inverse kinematics for the Universal Robots UR-5/UR-10
// arms" (2013): q1 from the wrist centre p05 = p06 - d6 z6, q5 from z1 . z6, q6 from z1 . x6 and
// z1 . y6, then a planar two-link problem for q2, q3 and q4 = q234 - q2 - q3.
//
// Branches (3 bits, named in outputs as e.g. "left-up-noflip"):
//   shoulder: left  = q1 = atan2(p05y, p05x) + pi/2 + acos(d4 / r), right = the other root;
//   elbow:    up    = the elbow lies above the shoulder-wrist line (base +z side), down otherwise;
//   wrist:    noflip = sin q5 > 0, flip = sin q5 < 0.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "kinematics/arms/forward_kinematics.h"

namespace surfcap {

enum class IkStatus {
  kOk = 0,
  kUnreachable,         ///< No solution: the pose is out of reach for this branch.
  kOutsideJointLimits,  ///< A solution exists but some joint has no value within its limits.
  kShoulderSingular,    ///< Wrist centre (nearly) on the shoulder's cylinder r = |d4|: the two shoulder roots
                        ///< meet.
  kElbowSingular,       ///< Arm (nearly) stretched or folded: the elbow roots meet.
  kWristSingular,       ///< sin q5 ~ 0: only q4 + q6 is defined (q6 is set to 0's representative).
};
const char* IkStatusName(IkStatus s);

/// A branch index 0..7: bit 0 shoulder (0 left / front, 1 right / back), bit 1 elbow (0 up, 1 down), bit 2
/// wrist (0 noflip, 1 flip).
using Branch = int;
constexpr int kBranchCount = 8;
/// "left-up-noflip" etc. for UR arms, "front-up-noflip" etc. for OPW arms, "s+e+w+" etc. (the sign labels of
/// numerical_inverse_kinematics.h) for general chains.
std::string BranchName(Branch b, RobotStructure structure = RobotStructure::kUr);
/// Parses any of the vocabularies ("left" and "front" both mean bit 0 = 0); returns -1 if not a branch name.
Branch ParseBranch(const std::string& name);

struct IkSolution {
  Branch branch = 0;
  Joints q = Joints::Zero();  ///< Within the model's joint limits when status is not kUnreachable.
  IkStatus status = IkStatus::kUnreachable;
  double position_error_m = 0;    ///< |FK(q) - target| of the verification.
  double rotation_error_rad = 0;  ///< |R_FK(q) - R_target|_F / sqrt(2): the rotation angle to first order.
};

struct IkOptions {
  double singular_tolerance =
      1e-9;                        ///< Degenerate cases (|sin q5|, elbow, shoulder) below this get a status.
  double verify_tolerance = 1e-7;  ///< A candidate whose FK misses the pose by more (m or rad) is dropped.
  bool verify = true;              ///< false: skip the FK verification (for counting branches only).
};

/// All solutions of base_from_tcp, one per branch that exists (ordered by branch index). Each
/// returned solution has passed forward kinematics within verify_tolerance; singular ones come
/// with their status and finite joint values.
std::vector<IkSolution> InverseKinematics(const RobotModel& robot, const Eigen::Isometry3d& base_from_tcp,
                                          const IkOptions& options = {});

/// The solution on one branch only (what the pipeline needs per point), or none if it does not exist.
std::optional<IkSolution> InverseKinematicsOnBranch(const RobotModel& robot,
                                                    const Eigen::Isometry3d& base_from_tcp, Branch branch,
                                                    const IkOptions& options = {});

/// The status InverseKinematics without verification gives every branch (kUnreachable where it has no
/// solution), without computing joint values where they cannot matter: when every joint's range spans
/// a full turn (the UR default, +-360 deg), no representative can fall outside the limits and both
/// elbow roots of a (shoulder, wrist) pair share its status. Half the cost of InverseKinematics.
std::array<IkStatus, kBranchCount> BranchIkStatuses(const RobotModel& robot,
                                                    const Eigen::Isometry3d& base_from_tcp,
                                                    const IkOptions& options = {});

/// True when `actual` is `target` within `tolerance`: position error in m, rotation error
/// |R_actual - R_target|_F / sqrt(2) in rad (the rotation angle to first order). The verification
/// InverseKinematics applies to every candidate.
bool PoseMatches(const Eigen::Isometry3d& actual, const Eigen::Isometry3d& target, double tolerance,
                 double* position_error_m = nullptr, double* rotation_error_rad = nullptr);

/// Brings every joint into [lower, upper] by multiples of 2 pi, preferring the value nearest to 0.
/// Returns false (q unchanged for that joint) when no representative fits.
bool WrapIntoLimits(const RobotModel& robot, Joints& q);

}  // namespace surfcap
