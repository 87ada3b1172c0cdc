// Inverse kinematics of any chain of six revolute joints by damped least squares (Levenberg-Marquardt
// on the flange pose error) from a fixed set of starting joint vectors: every distinct converged
// solution is kept. For arms without a closed form (RobotStructure::kGeneral, e.g. from a URDF).
//
// Solutions are labelled with 3 sign bits, named "s+e+w+" and so on, that play the role of the closed
// forms' shoulder, elbow and wrist branches (W is a point on joint 5's axis, A_i and P_i joint i's axis
// and point, at the solution):
//   bit 0 (shoulder): (A1 x A2) . (W - P1) > 0;
//   bit 1 (elbow):    ((P3 - P2) x (W - P3)) . A2 < 0;
//   bit 2 (wrist):    (A4 x A6) . A5 < 0.
// Each changes sign only where the arm passes through (or near) the corresponding singularity of an
// arm with a spherical wrist; two solutions of a general 6R chain can share a label, and the one found
// from the earlier seed is kept.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <vector>

#include "kinematics/chain/joint_chain.h"

namespace surfcap {

struct NumericalIkOptions {
  int seeds = 32;           ///< Starting joint vectors: a Halton sequence over the limits (at most one turn).
  int max_iterations = 60;  ///< Per seed.
  int stall_iterations =
      20;  ///< A seed still farther than stall_error_m (or rad) after this many is dropped.
  double stall_error_m = 1e-3;
  double tolerance = 1e-12;    ///< Converged: position error (m) and rotation error (rad) both below.
  double distinct_rad = 1e-6;  ///< Solutions whose joints all agree to this (mod 2 pi) are one.
};

struct NumericalIkSolution {
  Eigen::Matrix<double, 6, 1> q;  ///< Joint angles, rad, each within (-pi, pi] (not yet in any limits).
  int label = 0;                  ///< The 3 sign bits above.
};

/// Every distinct solution for `base_from_flange` found from the seeds, in seed order; `done`, when
/// given, stops the search once it returns true for the solutions so far.
std::vector<NumericalIkSolution> NumericalInverseKinematics(
    const JointChain& chain, const Eigen::Isometry3d& base_from_flange,
    const std::array<double, 6>& lower_rad, const std::array<double, 6>& upper_rad,
    const NumericalIkOptions& options = {},
    const std::function<bool(const std::vector<NumericalIkSolution>&)>& done = nullptr);

/// The label (3 sign bits) of the configuration with these frames.
int NumericalIkLabel(const ChainFrames& frames);

}  // namespace surfcap
