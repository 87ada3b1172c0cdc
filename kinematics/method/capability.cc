#include "kinematics/method/capability.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace surfcap {

namespace {

// Row i of W^-1 J_C# in the tangent basis (t1, t2), 1/m.
Eigen::Vector2d TangentRow(const Matrix63d& JC, const std::array<double, 6>& max_speed_rad_s, int i,
                           const Eigen::Vector3d& t1, const Eigen::Vector3d& t2) {
  const Eigen::Vector3d row = JC.row(i).transpose() / max_speed_rad_s[i];
  return Eigen::Vector2d(row.dot(t1), row.dot(t2));
}

}  // namespace

double FeedMin(const Matrix63d& JC, const VelocityEllipse& ellipse, const std::array<double, 6>& max_speed_rad_s) {
  double max_row = 0;
  for (int i = 0; i < 6; ++i)
    max_row = std::max(max_row, TangentRow(JC, max_speed_rad_s, i, ellipse.minor_axis, ellipse.major_axis).norm());
  return 1 / max_row;
}

double SpeedAlongDirection(const Matrix63d& JC, const Eigen::Vector3d& u) { return 1 / (JC * u).norm(); }

double FeedAlongDirection(const Matrix63d& JC, const std::array<double, 6>& max_speed_rad_s,
                          const Eigen::Vector3d& u) {
  const Eigen::Matrix<double, 6, 1> rates = JC * u;
  double worst = 0;
  for (int i = 0; i < 6; ++i) worst = std::max(worst, std::abs(rates[i]) / max_speed_rad_s[i]);
  return 1 / worst;
}

Capability ComputeCapability(const Matrix63d& JC, const VelocityEllipse& ellipse,
                             const std::array<double, 6>& max_speed_rad_s) {
  Capability c;
  c.minor_m_s = ellipse.minor_m_s();
  c.major_m_s = ellipse.major_m_s();
  c.capability_m_s = 0.5 * (c.minor_m_s + c.major_m_s);

  // b_i: row i of W^-1 J_C# in the tangent basis (t1, t2), 1/m.
  const Eigen::Vector3d t1 = ellipse.minor_axis, t2 = ellipse.major_axis;
  std::array<Eigen::Vector2d, 6> b;
  for (int i = 0; i < 6; ++i) b[i] = TangentRow(JC, max_speed_rad_s, i, t1, t2);
  c.feed_min_m_s = FeedMin(JC, ellipse, max_speed_rad_s);

  auto worst_rate = [&](const Eigen::Vector2d& u) {
    double w = 0;
    for (const Eigen::Vector2d& bi : b) w = std::max(w, std::abs(bi.dot(u)));
    return w;
  };
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d best_u(1, 0);
  auto consider = [&](const Eigen::Vector2d& normal_to) {
    const double n = normal_to.norm();
    if (!(n > 0)) return;
    const Eigen::Vector2d u(-normal_to.y() / n, normal_to.x() / n);
    const double w = worst_rate(u);
    if (w < best) {
      best = w;
      best_u = u;
    }
  };
  for (int i = 0; i < 6; ++i) {
    consider(b[i]);
    for (int j = i + 1; j < 6; ++j) {
      consider(b[i] - b[j]);
      consider(b[i] + b[j]);
    }
  }
  c.feed_max_m_s = 1 / best;
  if (best_u.x() < 0 || (best_u.x() == 0 && best_u.y() < 0)) best_u = -best_u;
  c.feed_max_direction = (best_u.x() * t1 + best_u.y() * t2).normalized();
  return c;
}

}  // namespace surfcap
