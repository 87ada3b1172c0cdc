#include "kinematics/planning/best_tool_roll.h"

#include <cmath>
#include <stdexcept>

namespace surfcap {
namespace {

// feed_min where ok, below any feed elsewhere: the sweep prefers ok.
double Score(const PointKinematics& k) {
  return k.status == PointStatus::kOk ? k.capability.feed_min_m_s : -1;
}

// Better by more than rounding: a tool along the flange axis makes every roll tie (only joint 6 turns,
// J does not change), and then the roll stays at 0.
bool Better(const PointKinematics& a, const PointKinematics& b) {
  return Score(a) > Score(b) + 1e-9 * std::abs(Score(b));
}

}  // namespace

void BestRollOptions::Check() const {
  if (!(sweep_step_deg > 0 && sweep_step_deg <= 180))
    throw std::invalid_argument("roll sweep step must be in (0, 180] deg");
  if (refine_iterations < 0 || refine_iterations > 100)
    throw std::invalid_argument("roll refinement steps must be 0..100");
}

BestRoll AnalyzeSurfacePointAtBestRoll(const RobotModel& robot, const SurfacePointInBase& point,
                                       Branch branch, const PointKinematicsOptions& options,
                                       const BestRollOptions& roll) {
  PointKinematicsOptions at = options;
  auto evaluate = [&](double r) {
    at.tool_roll_rad = r;
    return AnalyzeSurfacePoint(robot, point, branch, at);
  };
  BestRoll best;
  best.fixed = evaluate(0);
  best.kinematics = best.fixed;
  const double step = roll.sweep_step_deg * M_PI / 180;
  const int samples = static_cast<int>(std::floor(2 * M_PI / step + 1e-9));
  for (int k = 1; k < samples;
       ++k) {  // k = 0 is roll 0, done; alternate sides so ties keep the roll nearer 0
    const double r = (k % 2 ? 1 : -1) * ((k + 1) / 2) * step;
    if (std::abs(r) > M_PI + 1e-12) continue;
    const PointKinematics kin = evaluate(r);
    if (Better(kin, best.kinematics)) {
      best.kinematics = kin;
      best.tool_roll_rad = r;
    }
  }
  if (best.kinematics.status != PointStatus::kOk) return best;
  // Golden section over [best - step, best + step].
  const double g = (std::sqrt(5.0) - 1) / 2;
  double a = best.tool_roll_rad - step, b = best.tool_roll_rad + step;
  double c = b - g * (b - a), d = a + g * (b - a);
  PointKinematics kc = evaluate(c), kd = evaluate(d);
  for (int i = 0; i < roll.refine_iterations; ++i) {
    if (Score(kc) >= Score(kd)) {
      b = d;
      d = c;
      kd = kc;
      c = b - g * (b - a);
      kc = evaluate(c);
    } else {
      a = c;
      c = d;
      kc = kd;
      d = a + g * (b - a);
      kd = evaluate(d);
    }
  }
  const bool c_wins = Score(kc) >= Score(kd);
  const PointKinematics& refined = c_wins ? kc : kd;
  if (Better(refined, best.kinematics)) {
    best.kinematics = refined;
    best.tool_roll_rad = std::remainder(c_wins ? c : d, 2 * M_PI);
  }
  return best;
}

}  // namespace surfcap
