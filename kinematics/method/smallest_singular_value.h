// The smallest singular value of a 6x6 matrix: the distance of a manipulator Jacobian to singularity.
//
// sigma_min(J)^2 is the smallest eigenvalue of the symmetric positive semi-definite A = J^T J. A is
// reduced to tridiagonal form T by Householder reflections, and the smallest root of det(T - x I) is
// found by Newton's method started below it (at the Gershgorin bound): for a polynomial whose roots
// are all real, those iterates increase monotonically to the smallest root. About 3x cheaper than
// Eigen's SelfAdjointEigenSolver on 6x6 (the largest single cost of Phase B per point before).
#pragma once

#include "kinematics/arms/forward_kinematics.h"

namespace surfcap {

/// sigma_min(J) >= 0. Absolute error of order 1e-16 sigma_max(J)^2 / sigma_min(J) (the cost of forming
/// J^T J), e.g. 1e-12 at sigma_min = 1e-4 sigma_max; NaN if J is not finite.
double SmallestSingularValue(const Matrix6d& J);

/// Whether sigma_min(J) >= threshold, without computing it: J^T J - threshold^2 I is positive definite
/// (its Cholesky factorisation exists), about 5x cheaper than SmallestSingularValue. Agrees with
/// SmallestSingularValue(J) >= threshold except where sigma_min is within rounding of the threshold;
/// true for threshold <= 0 or a J that is not finite (as SmallestSingularValue's NaN compares).
bool SmallestSingularValueAtLeast(const Matrix6d& J, double threshold);

}  // namespace surfcap
