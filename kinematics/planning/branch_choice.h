// Which IK branch Phase B uses: one branch for the whole surface (the one that reaches most points,
// or one the user names), or the best branch at each point.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "kinematics/arms/inverse_kinematics.h"
#include "kinematics/method/surface_point_kinematics.h"

namespace surfcap {

enum class BranchPolicy {
  kMostReached,   ///< The branch that reaches most analysable points, for every point.
  kNamed,         ///< The branch the user names, for every point.
  kBestPerPoint,  ///< At each point the best branch there (ok first, then the largest sigma_min(J)).
};
/// "most_reached", "named", "best_per_point" (the summary's branch_policy).
const char* BranchPolicyName(BranchPolicy policy);

/// A policy and, for kNamed, its branch.
struct BranchSetting {
  BranchPolicy policy = BranchPolicy::kMostReached;
  Branch named = 0;  ///< Used when policy == kNamed.
};
/// "most_reached", "best_per_point" or a branch name such as "left-up-noflip" or "front-up-noflip"; throws
/// std::invalid_argument saying what is expected.
BranchSetting ParseBranchSetting(const std::string& text);
/// The text ParseBranchSetting reads back: the branch's name for kNamed, as `structure` names it.
std::string BranchSettingName(const BranchSetting& setting, RobotStructure structure = RobotStructure::kUr);

/// The points whose branch reach is counted: `candidates` itself, or (sample_points > 0 and fewer
/// than the candidates) a uniform random sample of that many, in candidate order, drawn with a
/// fixed seed: the same sample, and so the same branch, every run.
std::vector<int> BranchCountSample(std::vector<int> candidates, int sample_points);

struct BranchReach {
  std::array<int, kBranchCount> points_reached{};  ///< Per branch: points where BranchStatuses is kOk.
  int points_counted = 0;
  Branch most_reached = 0;  ///< The largest count; ties go to the lower branch index.
};

/// Counts, over `count` points whose tool poses `pose(i)` gives (base frame; only position and
/// normal are used), the points each branch reaches. In parallel; the result does not depend on the
/// thread count. ReachedBranches and TallyBranchReach are its two steps, for a caller that splits the
/// points between processes.
BranchReach CountBranchReach(const RobotModel& robot, const PointKinematicsOptions& options, int count,
                             const std::function<SurfacePointInBase(int)>& pose);

/// The branches that reach the tool pose of `point`: bit b set where BranchStatuses gives kOk on branch b.
std::uint8_t ReachedBranches(const RobotModel& robot, const SurfacePointInBase& point,
                             const PointKinematicsOptions& options);

/// The counts of points each branch reaches, from every point's ReachedBranches.
BranchReach TallyBranchReach(const std::vector<std::uint8_t>& reached);

}  // namespace surfcap
