#include "kinematics/chain/opw_kinematics.h"

#include <algorithm>
#include <cmath>

namespace surfcap {
namespace {

Eigen::Isometry3d Translation(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

Eigen::Matrix3d RotY(double a) { return AxisRotation(Eigen::Vector3d::UnitY(), a); }
Eigen::Matrix3d RotZ(double a) { return AxisRotation(Eigen::Vector3d::UnitZ(), a); }

// The arm's own angle g of one candidate to the robot's joint angle: g = sign q - offset.
double JointAngle(const OpwGeometry& g, int i, double arm_angle) {
  return g.sign[i] * (arm_angle + g.offset_rad[i]);
}

// The wrist's three angles for one forearm rotation R36 = Rz(g4) Ry(g5) Rz(g6); flip takes the other
// sign of g5. Where sin g5 vanishes only g4 + g6 is determined: g4 is set to 0 (pi when flipped).
void SolveWrist(const Eigen::Matrix3d& R36, bool flip, double tolerance, double out[3], bool* singular) {
  const double s5 = std::hypot(R36(0, 2), R36(1, 2));
  *singular = s5 < tolerance;
  double g4 = *singular ? 0 : std::atan2(R36(1, 2), R36(0, 2));
  double g5 = std::atan2(s5, R36(2, 2));
  if (flip) {
    g4 += M_PI;
    g5 = -g5;
  }
  const Eigen::Matrix3d M = RotY(-g5) * RotZ(-g4) * R36;  // = Rz(g6)
  out[0] = g4;
  out[1] = g5;
  out[2] = std::atan2(M(1, 0), M(0, 0));
}

}  // namespace

JointChain OpwChain(const OpwGeometry& g) {
  const Eigen::Vector3d y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  const Eigen::Isometry3d fixed[6] = {g.base_from_opw_base,      Translation(g.a1_m, g.b_m, g.c1_m),
                                      Translation(0, 0, g.c2_m), Translation(g.a2_m, 0, 0),
                                      Translation(0, 0, g.c3_m), Eigen::Isometry3d::Identity()};
  const Eigen::Vector3d axes[6] = {z, y, y, z, y, z};
  JointChain chain;
  for (int i = 0; i < 6; ++i) {
    // Rotation about a by g = sign q - offset: Rot(a, -offset) Rot(sign a, q).
    chain.joints[i].parent_from_joint = fixed[i];
    chain.joints[i].parent_from_joint.linear() = fixed[i].linear() * AxisRotation(axes[i], -g.offset_rad[i]);
    chain.joints[i].axis = g.sign[i] * axes[i];
  }
  chain.link6_from_flange = Translation(0, 0, g.c4_m) * g.opw_flange_from_flange;
  return chain;
}

std::vector<OpwCandidate> OpwInverse(const OpwGeometry& g, const Eigen::Isometry3d& base_from_flange,
                                     double singular_tolerance) {
  std::vector<OpwCandidate> out;
  const Eigen::Isometry3d T =
      g.base_from_opw_base.inverse() * base_from_flange * g.opw_flange_from_flange.inverse();
  const Eigen::Matrix3d R = T.linear();
  const Eigen::Vector3d w = T.translation() - g.c4_m * R.col(2);  // wrist centre, OPW base frame
  const double rho2 = w.x() * w.x() + w.y() * w.y() - g.b_m * g.b_m;
  if (rho2 < -singular_tolerance * singular_tolerance) return out;  // inside the lateral offset's cylinder
  const double u_abs = std::sqrt(std::max(0.0, rho2));
  const double k = std::hypot(g.a2_m, g.c3_m), psi = std::atan2(g.a2_m, g.c3_m);
  for (int back = 0; back < 2; ++back) {
    const double u = back ? -u_abs : u_abs;  // the wrist centre's reach in the arm plane
    const double g1 = std::atan2(w.y(), w.x()) - std::atan2(g.b_m, u);
    const double X = u - g.a1_m, Z = w.z() - g.c1_m;  // wrist centre from joint 2, arm plane
    const double cos_phi = (X * X + Z * Z - g.c2_m * g.c2_m - k * k) / (2 * g.c2_m * k);
    if (std::abs(cos_phi) > 1 + 1e-12) continue;  // out of reach on this shoulder side
    const double phi_abs = std::acos(std::clamp(cos_phi, -1.0, 1.0));
    // Each sign of phi goes to the elbow side it produces (+phi is "up" where both land on one side).
    double g2s[2], g3s[2];
    bool up[2];
    for (int j = 0; j < 2; ++j) {
      const double phi = j == 0 ? phi_abs : -phi_abs;
      g2s[j] = std::atan2(X, Z) - std::atan2(k * std::sin(phi), g.c2_m + k * std::cos(phi));
      g3s[j] = phi - psi;
      const double ex = g.c2_m * std::sin(g2s[j]), ez = g.c2_m * std::cos(g2s[j]);  // the elbow
      up[j] = (X * ez - Z * ex) * (X >= 0 ? 1.0 : -1.0) > 0;
    }
    const int up_index = up[0] != up[1] ? (up[0] ? 0 : 1) : 0;
    for (int elbow = 0; elbow < 2; ++elbow) {  // 0 up, 1 down
      const int j = elbow == 0 ? up_index : 1 - up_index;
      const Eigen::Matrix3d R36 = (RotZ(g1) * RotY(g2s[j] + g3s[j])).transpose() * R;
      for (int flip = 0; flip < 2; ++flip) {
        OpwCandidate c;
        c.branch = back | (elbow << 1) | (flip << 2);
        c.shoulder_singular = u_abs < singular_tolerance;
        c.elbow_singular = std::abs(cos_phi) > 1 - singular_tolerance;
        double wrist[3];
        SolveWrist(R36, flip, singular_tolerance, wrist, &c.wrist_singular);
        const double arm[6] = {g1, g2s[j], g3s[j], wrist[0], wrist[1], wrist[2]};
        for (int i = 0; i < 6; ++i) c.q[i] = JointAngle(g, i, arm[i]);
        out.push_back(c);
      }
    }
  }
  return out;
}

}  // namespace surfcap
