// Industrial arms with an ortho-parallel base and a spherical wrist (the "OPW" class: most KUKA,
// ABB, Fanuc, Yaskawa and Staubli arms): their geometry in seven lengths and the closed-form inverse
// kinematics with all 8 solutions.
//
// Geometry (Brandstotter, Angerer, Hofbaur, "An analytical solution of the inverse kinematics problem
// of industrial serial manipulators with an ortho-parallel basis and a spherical wrist", Austrian
// Robotics Workshop 2014): in the arm's own angles g (all 0: upper arm and forearm straight up along
// base z), joint 1 turns about base z; joint 2 sits at (a1, b, c1) and turns about y; joint 3 sits c2
// above joint 2, about y; the wrist centre is (a2, 0, c3) further along the forearm; joints 4 and 6
// turn about the forearm axis, joint 5 about y through the wrist centre; the flange is c4 beyond it,
// z out of the flange face. As a chain:
//   Rz(g1) T(a1, b, c1) Ry(g2) T(0, 0, c2) Ry(g3) T(a2, 0, 0) Rz(g4) T(0, 0, c3) Ry(g5) Rz(g6) T(0, 0, c4).
// A robot's joint angle q relates to the arm's by g_i = sign_i q_i - offset_i (the convention of the
// ROS-Industrial opw_kinematics parameter sets, so that their published tables apply as they are).
//
// The inverse kinematics here is derived afresh from that chain: q1 from the wrist centre's azimuth
// and the lateral offset b, the elbow by the law of cosines in the arm plane, the wrist as Z-Y-Z
// Euler angles of the forearm-to-flange rotation.
//
// Branches (bit 0 shoulder, bit 1 elbow, bit 2 wrist; named e.g. "front-up-noflip"):
//   shoulder: front = the wrist centre lies on the side of joint 1's axis that the arm's a1 points
//             to (the arm reaches forward), back = it reaches over backwards;
//   elbow:    up = the elbow lies above the line from joint 2 to the wrist centre, down below;
//   wrist:    noflip = sin g5 > 0, flip = sin g5 < 0.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "kinematics/chain/joint_chain.h"

namespace surfcap {

struct OpwGeometry {
  double a1_m = 0, a2_m = 0, b_m = 0, c1_m = 0, c2_m = 0, c3_m = 0, c4_m = 0;
  std::array<double, 6> offset_rad{};            ///< g_i = sign_i q_i - offset_i.
  std::array<double, 6> sign{1, 1, 1, 1, 1, 1};  ///< +1 or -1.
  /// The OPW base frame (joint 1 along its z, the arm at g1 = 0 along its x) in the robot's base frame.
  Eigen::Isometry3d base_from_opw_base = Eigen::Isometry3d::Identity();
  /// The robot's flange in the OPW flange frame (identity when they agree, as for the built-in arms).
  Eigen::Isometry3d opw_flange_from_flange = Eigen::Isometry3d::Identity();
};

/// The chain the geometry describes, in the robot's joint angles q (offsets and signs folded into the
/// joint origins and axes), from the robot's base to its flange.
JointChain OpwChain(const OpwGeometry& g);

/// One candidate of the closed form: joint angles q (the robot's, not wrapped into any limits) and what
/// the geometry says about it.
struct OpwCandidate {
  int branch = 0;  ///< Bits as above.
  Eigen::Matrix<double, 6, 1> q;
  bool shoulder_singular = false;  ///< Wrist centre within `singular_tolerance` of joint 1's axis.
  bool elbow_singular = false;     ///< Arm stretched or folded: the two elbow roots meet.
  bool wrist_singular =
      false;  ///< |sin g5| below the tolerance: only g4 + g6 is determined (g4 set to 0 or pi).
};

/// Every candidate for the flange pose `base_from_flange` (robot base frame, m): up to 8, none where the
/// wrist centre is out of the arm's reach. Not verified by forward kinematics (the caller does that).
std::vector<OpwCandidate> OpwInverse(const OpwGeometry& g, const Eigen::Isometry3d& base_from_flange,
                                     double singular_tolerance);

}  // namespace surfcap
