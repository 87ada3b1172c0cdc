#include "kinematics/planning/time_optimal_path.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

namespace surfcap {
namespace {

MotionLimits Limits(double w, double a) {
  MotionLimits l;
  l.max_speed_rad_s = Joints::Constant(w);
  l.max_accel_rad_s2 = Joints::Constant(a);
  return l;
}

struct Path {
  std::vector<double> s;
  std::vector<Joints> q;
};

Path Sampled(const std::function<Joints(double)>& q_of_s, double length_m, int points) {
  Path p;
  for (int i = 0; i < points; ++i) {
    const double s = length_m * i / (points - 1);
    p.s.push_back(s);
    p.q.push_back(q_of_s(s));
  }
  return p;
}

// A curved joint path: each joint a sine of its own frequency plus a drift, rad (s in m).
Joints Wavy(double s) {
  Joints q;
  for (int j = 0; j < 6; ++j) q[j] = (0.4 + 0.1 * j) * std::sin((3 + 2 * j) * s + j) + 0.5 * (j % 3) * s;
  return q;
}
Joints WavyD(double s) {
  Joints d;
  for (int j = 0; j < 6; ++j) d[j] = (0.4 + 0.1 * j) * (3 + 2 * j) * std::cos((3 + 2 * j) * s + j) + 0.5 * (j % 3);
  return d;
}
Joints WavyDD(double s) {
  Joints d;
  for (int j = 0; j < 6; ++j) d[j] = -(0.4 + 0.1 * j) * (3 + 2 * j) * (3 + 2 * j) * std::sin((3 + 2 * j) * s + j);
  return d;
}

// An independent reference: forward-backward integration of the phase plane on a dense grid, with the
// exact derivatives dq(s) and d2q(s), the largest admissible x at each point found by bisection (not
// the closed form).
double ReferenceTimeOf(const std::function<Joints(double)>& WavyD,
                       const std::function<Joints(double)>& WavyDD, double length_m, const MotionLimits& l,
                       double cap_m_s, int points) {
  const double d = length_m / (points - 1);
  auto u_range = [&](double s, double x, double& lo, double& hi) {
    const Joints dq = WavyD(s), d2q = WavyDD(s);
    lo = -1e300, hi = 1e300;
    for (int j = 0; j < 6; ++j) {
      const double a = l.max_accel_rad_s2[j];
      const double b1 = (a - d2q[j] * x) / dq[j], b2 = (-a - d2q[j] * x) / dq[j];
      lo = std::max(lo, std::min(b1, b2));
      hi = std::min(hi, std::max(b1, b2));
    }
  };
  std::vector<double> mvc(points);
  for (int i = 0; i < points; ++i) {
    const double s = i * d;
    double x_hi = cap_m_s > 0 ? cap_m_s * cap_m_s : 1e6;
    for (int j = 0; j < 6; ++j) x_hi = std::min(x_hi, std::pow(l.max_speed_rad_s[j] / WavyD(s)[j], 2));
    double lo, hi;
    u_range(s, x_hi, lo, hi);
    if (lo > hi) {  // bisect for the largest x with an admissible u
      double a = 0, b = x_hi;
      for (int it = 0; it < 100; ++it) {
        const double m = 0.5 * (a + b);
        u_range(s, m, lo, hi);
        (lo <= hi ? a : b) = m;
      }
      x_hi = a;
    }
    mvc[i] = x_hi;
  }
  std::vector<double> x(points, 0.0);
  for (int i = 0; i + 1 < points; ++i) {
    double lo, hi;
    u_range(i * d, x[i], lo, hi);
    x[i + 1] = std::min(mvc[i + 1], x[i] + 2 * d * hi);
  }
  x[points - 1] = 0;
  for (int i = points - 1; i-- > 0;) {
    double lo, hi;
    u_range((i + 1) * d, x[i + 1], lo, hi);
    x[i] = std::min(x[i], x[i + 1] - 2 * d * lo);
  }
  double t = 0;
  for (int i = 0; i + 1 < points; ++i) t += 2 * d / (std::sqrt(x[i]) + std::sqrt(x[i + 1]));
  return t;
}

double ReferenceTime(double length_m, const MotionLimits& l, double cap_m_s, int points) {
  return ReferenceTimeOf(WavyD, WavyDD, length_m, l, cap_m_s, points);
}

// The natural cubic spline through (s, q), by a dense solve for its second derivatives M (independent
// of the timing's tridiagonal sweep): q'(s) and q''(s) anywhere on it.
struct NaturalSpline {
  std::vector<double> s;
  std::vector<Joints> q, m;
  NaturalSpline(const Path& p) : s(p.s), q(p.q), m(p.s.size(), Joints::Zero()) {
    const int n = static_cast<int>(s.size());
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n), rhs = Eigen::MatrixXd::Zero(n, 6);
    a(0, 0) = a(n - 1, n - 1) = 1;
    for (int i = 1; i + 1 < n; ++i) {
      const double h0 = s[i] - s[i - 1], h1 = s[i + 1] - s[i];
      a(i, i - 1) = h0 / 6, a(i, i) = (h0 + h1) / 3, a(i, i + 1) = h1 / 6;
      rhs.row(i) = ((q[i + 1] - q[i]) / h1 - (q[i] - q[i - 1]) / h0).transpose();
    }
    const Eigen::MatrixXd solved = a.fullPivLu().solve(rhs);
    for (int i = 0; i < n; ++i) m[i] = solved.row(i).transpose();
  }
  size_t Segment(double at) const {
    return std::clamp<size_t>(std::upper_bound(s.begin(), s.end(), at) - s.begin(), 1, s.size() - 1) - 1;
  }
  Joints First(double at) const {
    const size_t i = Segment(at);
    const double h = s[i + 1] - s[i], a = (s[i + 1] - at) / h, b = 1 - a;
    return (q[i + 1] - q[i]) / h - (3 * a * a - 1) / 6 * h * m[i] + (3 * b * b - 1) / 6 * h * m[i + 1];
  }
  Joints Second(double at) const {
    const size_t i = Segment(at);
    const double a = (s[i + 1] - at) / (s[i + 1] - s[i]);
    return a * m[i] + (1 - a) * m[i + 1];
  }
};

TEST(TimeOptimalPath, StraightJointLineIsTheTrapezoid) {
  // One joint at 1 rad per m of path, w = 1 rad/s, a = 2 rad/s^2: the feed rises at 2 m/s^2 to
  // 1 m/s, holds, and stops: T = L / v + v / a over L = 2 m.
  const Path p = Sampled([](double s) { return Joints(Joints::Unit(0) * s); }, 2.0, 2001);
  const TimedRun run = TimeOptimalRun(p.s, p.q, std::vector<double>(p.s.size(), 0), Limits(1, 2));
  EXPECT_TRUE(run.feasible);
  EXPECT_NEAR(run.time_s, 2.0 / 1 + 1.0 / 2, 2.5e-3);
  EXPECT_NEAR(run.speed_m_s[1000], 1.0, 1e-12);
  EXPECT_EQ(run.active[1000], ActiveLimit::kJointSpeed);
  EXPECT_EQ(run.active_joint[1000], 0);
  EXPECT_EQ(run.active[100], ActiveLimit::kJointAccel);
  EXPECT_EQ(run.active[1950], ActiveLimit::kJointDecel);
  EXPECT_EQ(run.speed_m_s.front(), 0);
  EXPECT_EQ(run.speed_m_s.back(), 0);
  // Too short to reach the speed limit: a triangle, T = 2 sqrt(L / a).
  const Path short_path = Sampled([](double s) { return Joints(Joints::Unit(0) * s); }, 0.2, 401);
  const TimedRun tri = TimeOptimalRun(short_path.s, short_path.q, std::vector<double>(401, 0), Limits(1, 2));
  EXPECT_NEAR(tri.time_s, 2 * std::sqrt(0.2 / 2), 1e-3);
}

TEST(TimeOptimalPath, FeedCapAndTcpAccelerationCap) {
  const Path p = Sampled([](double s) { return Joints(Joints::Unit(2) * 0.1 * s); }, 1.0, 1001);
  MotionLimits l = Limits(1, 2);  // joint 3: 10 m/s, 20 m/s^2 of feed; the caps bind first
  l.max_tcp_accel_m_s2 = 0.5;
  const TimedRun run = TimeOptimalRun(p.s, p.q, std::vector<double>(1001, 0.2), l);
  EXPECT_NEAR(run.speed_m_s[500], 0.2, 1e-12);
  EXPECT_EQ(run.active[500], ActiveLimit::kFeed);
  EXPECT_EQ(run.active[10], ActiveLimit::kTcpAccel);
  EXPECT_NEAR(run.time_s, 1.0 / 0.2 + 0.2 / 0.5, 1e-3);
}

TEST(TimeOptimalPath, WithinOnePercentOfAnIndependentReference) {
  for (const double a : {2.0, 8.0, 40.0}) {
    MotionLimits l = Limits(2.0, a);
    l.max_speed_rad_s[1] = 1.0;
    const Path p = Sampled(Wavy, 0.8, 801);
    const TimedRun run = TimeOptimalRun(p.s, p.q, std::vector<double>(801, 0.6), l);
    const double reference = ReferenceTime(0.8, l, 0.6, 80001);
    EXPECT_TRUE(run.feasible);
    std::printf("a = %g rad/s^2: %.5f s (801 points) against the reference's %.5f s (80,001)\n", a, run.time_s,
                reference);
    EXPECT_NEAR(run.time_s / reference, 1.0, 0.01) << "a = " << a << ": " << run.time_s << " s against " << reference;
  }
}

TEST(TimeOptimalPath, SampledTrajectoryKeepsTheLimitsAndSomeLimitBindsBelowTheCap) {
  MotionLimits l = Limits(2.0, 8.0);
  l.max_speed_rad_s[4] = 1.2;
  const Path p = Sampled(Wavy, 0.8, 1601);
  const double cap = 0.5;
  const TimedRun run = TimeOptimalRun(p.s, p.q, std::vector<double>(p.s.size(), cap), l);
  // Finite differences of the joints sampled every 2 ms.
  const double dt = 0.002;
  std::vector<Joints> q;
  for (double t = 0; t <= run.time_s; t += dt) q.push_back(SampleRun(run, t).q);
  double worst_speed = 0, worst_accel = 0;
  for (size_t i = 1; i < q.size(); ++i) {
    for (int j = 0; j < 6; ++j) {
      worst_speed = std::max(worst_speed, std::abs(q[i][j] - q[i - 1][j]) / dt / l.max_speed_rad_s[j]);
      if (i + 1 < q.size()) {
        const double acc = (q[i + 1][j] - 2 * q[i][j] + q[i - 1][j]) / (dt * dt);
        worst_accel = std::max(worst_accel, std::abs(acc) / l.max_accel_rad_s2[j]);
      }
    }
  }
  std::printf("sampled every 2 ms: joint speeds up to %.4f, accelerations up to %.4f of their limits\n",
              worst_speed, worst_accel);
  EXPECT_LE(worst_speed, 1.005);
  EXPECT_LE(worst_accel, 1.005);
  EXPECT_GT(worst_accel, 0.95);  // the accelerations are used, not just allowed
  // Below the cap some joint is at its speed or acceleration limit within 1 %.
  int below = 0;
  for (size_t i = 1; i + 1 < p.s.size(); ++i) {
    const double v = run.speed_m_s[i];
    if (v >= 0.99 * cap) continue;
    ++below;
    double most = 0;
    for (int j = 0; j < 6; ++j) {
      most = std::max(most, std::abs(run.dq_ds[i][j] * v) / l.max_speed_rad_s[j]);
      for (size_t seg : {i - 1, i}) {
        const double acc = run.dq_ds[i][j] * run.accel_m_s2[seg] + run.d2q_ds2[i][j] * v * v;
        most = std::max(most, std::abs(acc) / l.max_accel_rad_s2[j]);
      }
    }
    EXPECT_GE(most, 0.99) << "point " << i << " at " << v << " m/s";
  }
  EXPECT_GT(below, 100);
}

// Rest to rest over one segment: the grid is refined (with two points the speed could not rise
// from rest at both ends: the run was infeasible, timed 0 s), the triangle T = 2 sqrt(L / a).
TEST(TimeOptimalPath, TwoPointsAreTimedRestToRest) {
  const TimedRun run =
      TimeOptimalRun({0.0, 0.2}, {Joints::Zero(), Joints(Joints::Unit(0) * 0.2)}, {0.0, 0.0}, Limits(1, 2));
  EXPECT_TRUE(run.feasible);
  EXPECT_GT(run.s_m.size(), 2u);
  EXPECT_EQ(run.point_at, (std::vector<int>{0, static_cast<int>(run.s_m.size()) - 1}));
  EXPECT_NEAR(run.time_s, 2 * std::sqrt(0.2 / 2), 0.01 * 2 * std::sqrt(0.2 / 2));
  std::printf("two points 0.2 m apart: %zu grid points, %.5f s against %.5f s\n", run.s_m.size(), run.time_s,
              2 * std::sqrt(0.2 / 2));
}

// A run whose joints turn sharply between its last two points (5 mm apart; joint 4 reverses at 10
// rad/m there, as on the UR5 over WP2, where the run took 1.1e7 s): the speed at the next-to-last point
// is held near rest, and a segment with one constant sddot cannot rise from it and stop again. The
// grid is halved there until it can: the time is that of an independent dense integration of the
// same spline within 1 %, and the sampled trajectory keeps the limits.
TEST(TimeOptimalPath, SharpJointTurnDoesNotCrawl) {
  const auto turning = [](double s) {
    Joints q = 0.3 * Wavy(s);
    q[3] += 10 * std::abs(s - 0.0985);
    q[1] -= 6 * std::abs(s - 0.0985);
    return q;
  };
  const Path p = Sampled(turning, 0.1, 21);
  const MotionLimits l = Limits(M_PI, 10);
  const TimedRun run = TimeOptimalRun(p.s, p.q, std::vector<double>(p.s.size(), 0), l);
  const NaturalSpline spline(p);
  const double reference = ReferenceTimeOf([&](double s) { return spline.First(s); },
                                           [&](double s) { return spline.Second(s); }, 0.1, l, 0, 200001);
  std::printf("sharp turn: %zu grid points for 21, %.5f s against the reference's %.5f s\n", run.s_m.size(),
              run.time_s, reference);
  EXPECT_TRUE(run.feasible);
  EXPECT_GT(run.s_m.size(), 21u);
  EXPECT_NEAR(run.time_s / reference, 1.0, 0.01);
  for (size_t k = 0; k < p.s.size(); ++k) EXPECT_EQ(run.s_m[run.point_at[k]], p.s[k]);
  const double dt = 0.0005;
  std::vector<Joints> q;
  for (double t = 0; t <= run.time_s; t += dt) q.push_back(SampleRun(run, t).q);
  double worst_speed = 0, worst_accel = 0;
  for (size_t i = 1; i + 1 < q.size(); ++i) {
    for (int j = 0; j < 6; ++j) {
      worst_speed = std::max(worst_speed, std::abs(q[i][j] - q[i - 1][j]) / dt / l.max_speed_rad_s[j]);
      worst_accel = std::max(
          worst_accel, std::abs(q[i + 1][j] - 2 * q[i][j] + q[i - 1][j]) / (dt * dt) / l.max_accel_rad_s2[j]);
    }
  }
  EXPECT_LE(worst_speed, 1.005);
  EXPECT_LE(worst_accel, 1.005);
}

TEST(TimeOptimalPath, BadInputIsRefused) {
  const std::vector<Joints> q(2, Joints::Zero());
  EXPECT_THROW(TimeOptimalRun({0.0}, {Joints::Zero()}, {0.0}, Limits(1, 1)), std::invalid_argument);
  EXPECT_THROW(TimeOptimalRun({0.0, 0.0}, q, {0.0, 0.0}, Limits(1, 1)), std::invalid_argument);
  EXPECT_THROW(TimeOptimalRun({0.0, 1.0}, q, {0.0, 0.0}, Limits(1, 0)), std::invalid_argument);
  EXPECT_THROW(TimeOptimalRun({0.0, 1.0}, q, {0.0}, Limits(1, 1)), std::invalid_argument);
}

}  // namespace
}  // namespace surfcap
