#include "kinematics/method/ellipse_verification.h"

#include <cmath>

#include "kinematics/method/capability.h"

namespace surfcap {

std::array<VerificationVector, kVerificationDirections> VerifyEllipse(const Matrix63d& JC,
                                                                      const VelocityEllipse& ellipse) {
  std::array<VerificationVector, kVerificationDirections> out;
  for (int j = 0; j < kVerificationDirections; ++j) {
    const double phi = j * M_PI / 4;
    VerificationVector& v = out[j];
    v.direction_in_base = std::cos(phi) * ellipse.major_axis + std::sin(phi) * ellipse.minor_axis;
    v.speed_m_s = SpeedAlongDirection(JC, v.direction_in_base);  // eq. 68
    const double x = v.speed_m_s * std::cos(phi) / ellipse.major_m_s(),
                 y = v.speed_m_s * std::sin(phi) / ellipse.minor_m_s();
    v.relative_misfit = std::abs(x * x + y * y - 1);
  }
  return out;
}

}  // namespace surfcap
