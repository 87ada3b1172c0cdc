#include "kinematics/planning/time_optimal_path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace surfcap {

void MotionLimits::Check() const {
  for (int j = 0; j < 6; ++j) {
    if (!(max_speed_rad_s[j] > 0) || !std::isfinite(max_speed_rad_s[j]))
      throw std::invalid_argument("joint " + std::to_string(j + 1) + "'s speed limit must be > 0");
    if (!(max_accel_rad_s2[j] > 0) || !std::isfinite(max_accel_rad_s2[j]))
      throw std::invalid_argument("joint " + std::to_string(j + 1) + "'s acceleration limit must be > 0");
  }
  if (!(max_tcp_accel_m_s2 >= 0) || !std::isfinite(max_tcp_accel_m_s2))
    throw std::invalid_argument("the TCP acceleration cap must be >= 0 (0: none)");
}

const char* ActiveLimitName(ActiveLimit limit) {
  switch (limit) {
    case ActiveLimit::kJointSpeed:
      return "joint_speed";
    case ActiveLimit::kJointAccel:
      return "joint_accel";
    case ActiveLimit::kJointDecel:
      return "joint_decel";
    case ActiveLimit::kFeed:
      return "feed";
    case ActiveLimit::kTcpAccel:
      return "tcp_accel";
    case ActiveLimit::kRest:
      return "rest";
  }
  return "?";
}

namespace {

// Speeds above this are not physical (m/s): the bound where nothing else bounds x (a point where no
// joint moves and no feed is commanded).
constexpr double kMaxSpeed_m_s = 1e3;
// |q'| below this (rad/m) counts as a joint at rest along the path there.
constexpr double kStillJoint = 1e-9;

// u >= slope x + offset (a lower bound) or u <= slope x + offset (an upper bound), and what it is.
struct Bound {
  double slope, offset;
  ActiveLimit limit;
  int joint;
};

// The bounds on u at a grid point, from the joint and TCP acceleration limits; joints at rest along
// the path bound x alone (into x_max).
struct PointBounds {
  std::vector<Bound> lower, upper;
  double x_max = kMaxSpeed_m_s * kMaxSpeed_m_s;
  ActiveLimit x_limit = ActiveLimit::kJointSpeed;
  int x_joint = -1;
};

// -a <= cu u + cx x <= a for every joint, as bounds on u (or on x alone where cu vanishes).
void AddAccelBounds(const Joints& cu, const Joints& cx, const MotionLimits& limits, PointBounds& b) {
  for (int j = 0; j < 6; ++j) {
    const double a = limits.max_accel_rad_s2[j];
    if (std::abs(cu[j]) > kStillJoint) {
      // Divided by cu (its sign decides which side is the upper bound).
      const double slope = -cx[j] / cu[j], reach = a / std::abs(cu[j]);
      b.upper.push_back({slope, reach, ActiveLimit::kJointAccel, j});
      b.lower.push_back({slope, -reach, ActiveLimit::kJointDecel, j});
    } else if (std::abs(cx[j]) > 0) {
      const double x_accel = a / std::abs(cx[j]);
      if (x_accel < b.x_max) b.x_max = x_accel, b.x_limit = ActiveLimit::kJointAccel, b.x_joint = j;
    }
  }
}

// Where along a segment its bounds are imposed besides its start (fractions of its length): the
// spline's q' is quadratic and q'' linear on a segment, so the accelerations and speeds between the
// grid points can exceed their values there. On WP2's 15 deg raster at 5 rad/s^2, sampled every 8 ms,
// the accelerations reached 1.11x the limits with the middle and the end alone, and joint 5's speed
// 1.027x its limit with the start alone.
constexpr double kCheckFractions[] = {0.25, 0.5, 0.75, 1.0};

// The bounds on (x, u) of segment i: at its start the speed limits, the feed cap and the acceleration
// limits; at the check fractions f the speed and acceleration limits again, with the same u and the x
// the segment reaches there, x + 2 u f d (still linear in (x, u)).
PointBounds SegmentBounds(const TimedRun& run, size_t i, double d, double speed_cap, const MotionLimits& limits) {
  PointBounds b;
  if (speed_cap > 0) {
    b.x_max = speed_cap * speed_cap;
    b.x_limit = ActiveLimit::kFeed;
  }
  const Joints& dq = run.dq_ds[i];
  for (int j = 0; j < 6; ++j) {
    if (std::abs(dq[j]) <= kStillJoint) continue;
    const double x_speed = (limits.max_speed_rad_s[j] / dq[j]) * (limits.max_speed_rad_s[j] / dq[j]);
    if (x_speed < b.x_max) b.x_max = x_speed, b.x_limit = ActiveLimit::kJointSpeed, b.x_joint = j;
  }
  AddAccelBounds(dq, run.d2q_ds2[i], limits, b);
  const Joints& m0 = run.d2q_ds2[i];
  const Joints dm = run.d2q_ds2[i + 1] - m0;
  for (const double f : kCheckFractions) {
    const double t = f * d;  // q'(s_i + t) = q'_i + m0 t + dm t^2 / (2 d): q'' is linear on the segment
    const Joints dq_f = dq + m0 * t + dm * (t * t / (2 * d));
    const Joints d2q_f = m0 + dm * f;
    AddAccelBounds(dq_f + 2 * t * d2q_f, d2q_f, limits, b);
    for (int j = 0; j < 6; ++j) {  // x + 2 u t <= (w / q'_f)^2
      if (std::abs(dq_f[j]) <= kStillJoint) continue;
      const double x_speed = (limits.max_speed_rad_s[j] / dq_f[j]) * (limits.max_speed_rad_s[j] / dq_f[j]);
      b.upper.push_back({-1 / (2 * t), x_speed / (2 * t), ActiveLimit::kJointSpeed, j});
    }
  }
  if (limits.max_tcp_accel_m_s2 > 0) {
    b.upper.push_back({0, limits.max_tcp_accel_m_s2, ActiveLimit::kTcpAccel, -1});
    b.lower.push_back({0, -limits.max_tcp_accel_m_s2, ActiveLimit::kTcpAccel, -1});
  }
  return b;
}

// The largest x in [0, b.x_max] from which some admissible u reaches [0, x_next_max] over d:
// every lower bound below every upper bound, the step's own bounds among them.
double ControllableMax(PointBounds b, double d, double x_next_max) {
  b.upper.push_back({-1 / (2 * d), x_next_max / (2 * d), ActiveLimit::kRest, -1});
  b.lower.push_back({-1 / (2 * d), 0, ActiveLimit::kRest, -1});
  double x = b.x_max;
  for (const Bound& lo : b.lower) {
    for (const Bound& hi : b.upper) {
      // lo.slope x + lo.offset <= hi.slope x + hi.offset; at x = 0 it holds (offsets: lo <= 0 <= hi).
      const double gain = lo.slope - hi.slope;
      if (gain > 0) x = std::min(x, (hi.offset - lo.offset) / gain);
    }
  }
  return std::max(0.0, x);
}

// The natural cubic spline through the grid's joints (C2: q'' continuous, linear on each segment,
// 0 at both ends): its first and second derivatives at the grid points. The timing's constraints and
// the trajectory's samples use the same curve, so the accelerations the constraints bound are the
// ones a controller following the samples sees (3-point finite differences with Hermite samples
// between them let the samples' accelerations reach 1.26x the limits on a 5 mm raster of WP1).
void SplineDerivatives(const std::vector<double>& s, const std::vector<Joints>& q, std::vector<Joints>& dq,
                       std::vector<Joints>& d2q) {
  const size_t n = s.size();
  d2q.assign(n, Joints::Zero());
  if (n > 2) {  // the tridiagonal system for the inner second derivatives (Thomas algorithm)
    std::vector<double> diag(n, 1), upper(n, 0);
    std::vector<Joints> rhs(n, Joints::Zero());
    for (size_t i = 1; i + 1 < n; ++i) {
      const double h0 = s[i] - s[i - 1], h1 = s[i + 1] - s[i];
      const double lower = h0 / 6;
      diag[i] = (h0 + h1) / 3 - lower * upper[i - 1];
      upper[i] = h1 / 6 / diag[i];
      rhs[i] = ((q[i + 1] - q[i]) / h1 - (q[i] - q[i - 1]) / h0 - lower * rhs[i - 1]) / diag[i];
    }
    for (size_t i = n - 1; i-- > 1;) d2q[i] = rhs[i] - upper[i] * d2q[i + 1];
  }
  dq.assign(n, Joints::Zero());
  for (size_t i = 0; i + 1 < n; ++i) {
    const double h = s[i + 1] - s[i];
    dq[i] = (q[i + 1] - q[i]) / h - h * (2 * d2q[i] + d2q[i + 1]) / 6;
  }
  const double h = s[n - 1] - s[n - 2];
  dq[n - 1] = (q[n - 1] - q[n - 2]) / h + h * (d2q[n - 2] + 2 * d2q[n - 1]) / 6;
}

// The spline on segment i at s: joints and their first and second derivatives in s.
void SplineAt(const std::vector<double>& s_m, const std::vector<Joints>& q, const std::vector<Joints>& d2q, size_t i,
              double s, Joints& value, Joints& first, Joints& second) {
  const double h = s_m[i + 1] - s_m[i], a = (s_m[i + 1] - s) / h, b = (s - s_m[i]) / h;
  value = a * q[i] + b * q[i + 1] + ((a * a * a - a) * d2q[i] + (b * b * b - b) * d2q[i + 1]) * (h * h / 6);
  first = (q[i + 1] - q[i]) / h + ((1 - 3 * a * a) * d2q[i] + (3 * b * b - 1) * d2q[i + 1]) * (h / 6);
  second = a * d2q[i] + b * d2q[i + 1];
}

// What binds at point i of the forward pass: the speed bound where x is at it, else the acceleration
// bound u sits on.
void Classify(const PointBounds& b, double x, double u, double cap_x, TimedRun& run, size_t i) {
  constexpr double kTight = 1e-6;
  if (x >= b.x_max * (1 - kTight) && x > 0) {
    run.active[i] = b.x_max >= cap_x * (1 - kTight) && cap_x > 0 ? ActiveLimit::kFeed : b.x_limit;
    run.active_joint[i] = run.active[i] == ActiveLimit::kFeed ? -1 : b.x_joint;
    return;
  }
  double best = std::numeric_limits<double>::infinity();
  for (const auto* side : {&b.upper, &b.lower}) {
    for (const Bound& c : *side) {
      const double slack = std::abs(c.slope * x + c.offset - u);
      if (slack < best) best = slack, run.active[i] = c.limit, run.active_joint[i] = c.joint;
    }
  }
}

// A timing grid: the points given and any inserted between them on their spline, each with the
// spline's derivatives there and the speed cap of the segment it starts.
struct Grid {
  std::vector<double> s_m, cap_m_s;
  std::vector<Joints> q, dq, d2q;
  std::vector<int> point_at;  ///< Each given point's index in the grid.
};

// The run timed on grid g.
TimedRun TimeOnGrid(const Grid& g, const MotionLimits& limits) {
  const size_t n = g.s_m.size();
  const std::vector<double>& s_m = g.s_m;
  const std::vector<double>& speed_cap_m_s = g.cap_m_s;
  TimedRun run;
  run.s_m = g.s_m;
  run.q = g.q;
  run.point_at = g.point_at;
  run.dq_ds = g.dq;
  run.d2q_ds2 = g.d2q;
  std::vector<PointBounds> bounds(n - 1);
  for (size_t i = 0; i + 1 < n; ++i)
    bounds[i] = SegmentBounds(run, i, s_m[i + 1] - s_m[i], speed_cap_m_s[i], limits);
  // Backward: the controllable intervals [0, k[i]], from rest at the end.
  std::vector<double> k(n, 0.0);
  for (size_t i = n - 1; i-- > 0;) k[i] = ControllableMax(bounds[i], s_m[i + 1] - s_m[i], k[i + 1]);
  k[0] = 0;  // from rest
  // Forward: the largest admissible u that stays controllable.
  run.speed_m_s.assign(n, 0.0);
  run.accel_m_s2.assign(n - 1, 0.0);
  run.t_s.assign(n, 0.0);
  run.active.assign(n, ActiveLimit::kRest);
  run.active_joint.assign(n, -1);
  double x = 0;
  for (size_t i = 0; i + 1 < n; ++i) {
    const double d = s_m[i + 1] - s_m[i];
    double u = (k[i + 1] - x) / (2 * d), u_lo = -x / (2 * d);
    for (const Bound& b : bounds[i].upper) u = std::min(u, b.slope * x + b.offset);
    for (const Bound& b : bounds[i].lower) u_lo = std::max(u_lo, b.slope * x + b.offset);
    u = std::max(u, u_lo);  // rounding only: x is controllable
    const double x_next = std::clamp(x + 2 * u * d, 0.0, k[i + 1]);
    run.accel_m_s2[i] = (x_next - x) / (2 * d);
    Classify(bounds[i], x, run.accel_m_s2[i], speed_cap_m_s[i] * speed_cap_m_s[i], run, i);
    const double v = std::sqrt(x), v_next = std::sqrt(x_next);
    if (v + v_next > 0) {
      run.t_s[i + 1] = run.t_s[i] + 2 * d / (v + v_next);
    } else {
      run.feasible = false;  // a point inside with no controllable speed: the run cannot pass it
      run.t_s[i + 1] = run.t_s[i];
    }
    run.speed_m_s[i] = v;
    x = x_next;
  }
  run.time_s = run.t_s[n - 1];
  return run;
}

// Grid g with each segment i where halve[i] (every one where halve is empty) halved on the spline
// through the given points (s_m, q, d2q: a natural cubic spline through points of a natural cubic
// spline is that spline; the inserted knots change nothing but where sddot may change).
Grid Halved(const Grid& g, const std::vector<char>& halve, const std::vector<double>& s_m,
            const std::vector<Joints>& q, const std::vector<Joints>& d2q) {
  Grid out;
  const size_t m = g.s_m.size();
  std::vector<int> old_to_new(m);
  for (size_t i = 0; i < m; ++i) {
    old_to_new[i] = static_cast<int>(out.s_m.size());
    out.s_m.push_back(g.s_m[i]), out.cap_m_s.push_back(g.cap_m_s[i]);
    out.q.push_back(g.q[i]), out.dq.push_back(g.dq[i]), out.d2q.push_back(g.d2q[i]);
    if (i + 1 == m || (!halve.empty() && !halve[i])) continue;
    const double mid = 0.5 * (g.s_m[i] + g.s_m[i + 1]);
    const size_t k =
        std::clamp<size_t>(std::upper_bound(s_m.begin(), s_m.end(), mid) - s_m.begin(), 1, s_m.size() - 1) -
        1;
    Joints value, first, second;
    SplineAt(s_m, q, d2q, k, mid, value, first, second);
    out.s_m.push_back(mid), out.cap_m_s.push_back(g.cap_m_s[i]);
    out.q.push_back(value), out.dq.push_back(first), out.d2q.push_back(second);
  }
  for (int p : g.point_at) out.point_at.push_back(old_to_new[p]);
  return out;
}

// A segment is halved where that changes its time by more than this share: one constant sddot per
// segment cannot follow a speed that must fall and rise again within it (a sharp turn of the joints
// in s between two points: the UR5 over WP2, 22 points 5 mm apart, took 1.1e7 s; two points alone
// could not start at all).
constexpr double kRefineTolerance = 0.002;
// Segments halved at most this many times (5 mm to 5 um), the grid grown to at most this many times
// the points given (plus kMaxInsertedPoints).
constexpr int kMaxHalvings = 10;
constexpr size_t kMaxGridGrowth = 4, kMaxInsertedPoints = 4096;

}  // namespace

TimedRun TimeOptimalRun(const std::vector<double>& s_m, const std::vector<Joints>& q,
                        const std::vector<double>& speed_cap_m_s, const MotionLimits& limits) {
  limits.Check();
  const size_t n = s_m.size();
  if (n < 2 || q.size() != n || speed_cap_m_s.size() != n)
    throw std::invalid_argument("a timed run needs >= 2 points, each with joints and a speed cap");
  for (size_t i = 1; i < n; ++i) {
    if (!(s_m[i] > s_m[i - 1])) throw std::invalid_argument("a timed run's arc length must increase");
  }
  Grid g;
  g.s_m = s_m, g.q = q, g.cap_m_s = speed_cap_m_s;
  SplineDerivatives(s_m, q, g.dq, g.d2q);
  for (size_t i = 0; i < n; ++i) g.point_at.push_back(static_cast<int>(i));
  const std::vector<Joints> d2q = g.d2q;
  TimedRun run = TimeOnGrid(g, limits);
  for (int pass = 0; pass < kMaxHalvings && g.s_m.size() < kMaxGridGrowth * n + kMaxInsertedPoints; ++pass) {
    const Grid all = Halved(g, {}, s_m, q, d2q);
    TimedRun fine = TimeOnGrid(all, limits);
    const size_t m = g.s_m.size();
    std::vector<char> halve(m - 1, 0);
    size_t halved = 0;
    for (size_t i = 0; i + 1 < m; ++i) {
      const double coarse = run.t_s[i + 1] - run.t_s[i], halves = fine.t_s[2 * i + 2] - fine.t_s[2 * i];
      halve[i] = std::abs(halves - coarse) > kRefineTolerance * coarse || (coarse == 0 && halves > 0);
      halved += halve[i];
    }
    if (halved == 0) break;
    if (halved == m - 1) {
      g = all, run = std::move(fine);
    } else {
      g = Halved(g, halve, s_m, q, d2q);
      run = TimeOnGrid(g, limits);
    }
  }
  return run;
}

RunSample SampleRun(const TimedRun& run, double t_s) {
  const std::vector<double>& s_m = run.s_m;
  const std::vector<Joints>& q = run.q;
  const size_t n = s_m.size();
  if (n < 2) {  // a run of one point: the robot stands there
    RunSample r;
    if (n == 1) r.s_m = s_m[0], r.q = q[0];
    return r;
  }
  const double t = std::clamp(t_s, 0.0, run.time_s);
  size_t i = std::upper_bound(run.t_s.begin(), run.t_s.end(), t) - run.t_s.begin();
  i = std::clamp<size_t>(i, 1, n - 1) - 1;  // the segment [i, i + 1] holding t
  const double tau = t - run.t_s[i], u = run.accel_m_s2[i];
  RunSample r;
  r.segment = static_cast<int>(i);
  r.active = run.active[i];
  r.active_joint = run.active_joint[i];
  r.accel_m_s2 = u;
  r.speed_m_s = std::max(0.0, run.speed_m_s[i] + u * tau);
  r.s_m = std::clamp(s_m[i] + run.speed_m_s[i] * tau + 0.5 * u * tau * tau, s_m[i], s_m[i + 1]);
  Joints dq, d2q;
  SplineAt(s_m, q, run.d2q_ds2, i, r.s_m, r.q, dq, d2q);
  r.qd = dq * r.speed_m_s;
  r.qdd = d2q * r.speed_m_s * r.speed_m_s + dq * u;
  return r;
}

}  // namespace surfcap
