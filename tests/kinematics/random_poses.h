// Random non-singular arm poses and random surface frames for the kinematics tests: J_C# over a wide
// range of shapes (ellipse aspect ratios up to ~1e2).
#pragma once

#include <Eigen/SVD>
#include <random>

#include "geometry/surface/surface_frame.h"
#include "kinematics/method/constrained_jacobian.h"
#include "kinematics/arms/forward_kinematics.h"

namespace surfcap::test {

struct RandomCase {
  Matrix6d J;
  SurfaceFrame surface;
  Matrix63d JC;
  VelocityEllipse ellipse;
};

/// `count` cases of `robot` at random joint angles with sigma_min(J) >= 0.05, each with a random
/// surface frame (first derivatives ~1, second ~30 1/m), from a fixed seed.
inline std::vector<RandomCase> RandomCases(const RobotModel& robot, int count, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::normal_distribution<double> gauss(0, 1);
  auto vec = [&](double s) { return Eigen::Vector3d(s * gauss(rng), s * gauss(rng), s * gauss(rng)); };
  std::vector<RandomCase> cases;
  while (static_cast<int>(cases.size()) < count) {
    Joints q;
    for (int i = 0; i < 6; ++i) q[i] = angle(rng);
    RandomCase c;
    c.J = GeometricJacobian(robot, q);
    if (Eigen::JacobiSVD<Matrix6d>(c.J).singularValues()[5] < 0.05) continue;
    c.surface = SurfaceFrameFromDerivatives(vec(0.3), vec(1), vec(1), vec(30), vec(30), vec(30));
    c.JC = AugmentedInverseJacobian(c.J, c.surface.S_v, c.surface.S_w);
    c.ellipse = ComputeVelocityEllipse(c.JC, c.surface.normal);
    cases.push_back(c);
  }
  return cases;
}

}  // namespace surfcap::test
