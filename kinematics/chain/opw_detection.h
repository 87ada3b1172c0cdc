// Whether a chain of six revolute joints (from a URDF, say) is an OPW arm, and its OPW geometry if so:
// joint 1's axis, joints 2 and 3 parallel and perpendicular to it, joints 4, 5, 6 meeting in one point
// (a spherical wrist) with 5 perpendicular to 4 and 6. The geometry is read off the chain at q = 0
// (opw_kinematics.h for the parameters) and accepted only if the two agree at random joint vectors.
#pragma once

#include <optional>

#include "kinematics/chain/joint_chain.h"
#include "kinematics/chain/opw_kinematics.h"

namespace surfcap {

struct OpwDetectionOptions {
  double geometry_tolerance = 1e-6;  ///< Parallel, perpendicular (rad) and intersecting (m) at q = 0.
  double check_tolerance_m = 1e-9;  ///< FK of chain and geometry must agree to this (m, and rad as m at 1 m).
  int check_samples = 1000;         ///< Random joint vectors in [-pi, pi]^6 for that check (fixed seed).
};

/// The OPW geometry whose chain (OpwChain) reproduces `chain`, or none if the chain is not of that
/// class. The OPW base frame is put on joint 1's axis, z along it pointing to the side of the chain's
/// base z (so that an arm standing on the floor gets c1 > 0), its origin nearest the chain's base origin.
std::optional<OpwGeometry> DetectOpwGeometry(const JointChain& chain,
                                             const OpwDetectionOptions& options = {});

/// The largest difference between the flange poses of two chains over `samples` random joint vectors
/// in [-pi, pi]^6 (fixed seed): max |T_a - T_b| over the 4x4 entries (m for the translation).
double ChainDifference(const JointChain& a, const JointChain& b, int samples);

}  // namespace surfcap
