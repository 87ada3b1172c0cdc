#include "kinematics/planning/branch_choice.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <random>
#include <stdexcept>

namespace surfcap {

const char* BranchPolicyName(BranchPolicy policy) {
  switch (policy) {
    case BranchPolicy::kMostReached:
      return "most_reached";
    case BranchPolicy::kNamed:
      return "named";
    case BranchPolicy::kBestPerPoint:
      return "best_per_point";
  }
  return "?";
}

BranchSetting ParseBranchSetting(const std::string& text) {
  if (text == "most_reached") return {BranchPolicy::kMostReached, 0};
  if (text == "best_per_point") return {BranchPolicy::kBestPerPoint, 0};
  const Branch b = ParseBranch(text);
  if (b < 0) {
    throw std::invalid_argument(
        "expected most_reached, best_per_point or a branch like left-up-noflip (UR) or front-up-noflip (OPW "
        "arms), got '" +
        text + "'");
  }
  return {BranchPolicy::kNamed, b};
}

std::string BranchSettingName(const BranchSetting& setting, RobotStructure structure) {
  return setting.policy == BranchPolicy::kNamed ? BranchName(setting.named, structure)
                                                : BranchPolicyName(setting.policy);
}

std::vector<int> BranchCountSample(std::vector<int> candidates, int sample_points) {
  const size_t limit = sample_points > 0 ? static_cast<size_t>(sample_points) : 0;
  if (limit == 0 || candidates.size() <= limit) return candidates;
  std::vector<int> sample;
  sample.reserve(limit);
  std::mt19937 rng(20240110);  // fixed: the same sample, and so the same branch, every run
  std::sample(candidates.begin(), candidates.end(), std::back_inserter(sample), limit, rng);
  return sample;
}

std::uint8_t ReachedBranches(const RobotModel& robot, const SurfacePointInBase& point,
                             const PointKinematicsOptions& options) {
  const auto statuses = BranchStatuses(robot, point, options);
  std::uint8_t bits = 0;
  for (int b = 0; b < kBranchCount; ++b) bits |= (statuses[b] == PointStatus::kOk) << b;
  return bits;
}

BranchReach TallyBranchReach(const std::vector<std::uint8_t>& reached) {
  BranchReach out;
  out.points_counted = static_cast<int>(reached.size());
  for (std::uint8_t bits : reached) {
    for (int b = 0; b < kBranchCount; ++b) out.points_reached[b] += (bits >> b) & 1;
  }
  out.most_reached = static_cast<Branch>(
      std::max_element(out.points_reached.begin(), out.points_reached.end()) - out.points_reached.begin());
  return out;
}

BranchReach CountBranchReach(const RobotModel& robot, const PointKinematicsOptions& options, int count,
                             const std::function<SurfacePointInBase(int)>& pose) {
  std::vector<std::uint8_t> reached(static_cast<size_t>(std::max(count, 0)), 0);  // bit b: branch b
  tbb::parallel_for(tbb::blocked_range<int>(0, count, 256), [&](const tbb::blocked_range<int>& r) {
    for (int i = r.begin(); i != r.end(); ++i) reached[i] = ReachedBranches(robot, pose(i), options);
  });
  return TallyBranchReach(reached);
}

}  // namespace surfcap
