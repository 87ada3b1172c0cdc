#include "kinematics/collision/path_collisions.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace surfcap {
namespace {

struct PoseContact {
  Contact contact;
  double fraction = 1;  ///< Of the way from sample i - 1 to sample i.
  Joints q;
};

// The contacts at sample i and between it and sample i - 1, the deepest per capsule and object;
// `placed` every sample's capsules, `poses` the poses checked.
std::vector<PoseContact> ContactsUpTo(const RobotModel& robot, const ArmCapsules& arm,
                                      const ToolCapsuleOptions& tool, const CollisionScene& scene,
                                      const std::vector<Joints>& q,
                                      const std::vector<std::vector<PlacedCapsule>>& placed, size_t i,
                                      const PathCollisionOptions& options, int& poses) {
  const std::vector<PlacedCapsule>& at = placed[i];
  int steps = 1;
  if (i > 0) {
    const std::vector<PlacedCapsule>& before = placed[i - 1];
    double moved = 0;
    for (size_t c = 0; c < at.size() && c < before.size(); ++c)
      moved = std::max({moved, (at[c].a_m - before[c].a_m).norm(), (at[c].b_m - before[c].b_m).norm()});
    steps = std::max(1, static_cast<int>(std::ceil(moved / options.max_step_m)));
  }
  std::vector<PoseContact> deepest;
  for (const Contact& c : scene.Collisions(at)) deepest.push_back({c, 1.0, q[i]});
  for (int s = 1; s < steps; ++s) {
    const double f = static_cast<double>(s) / steps;
    const Joints between = q[i - 1] + (q[i] - q[i - 1]) * f;
    for (const Contact& c : scene.Collisions(PlaceCapsules(arm, ForwardKinematics(robot, between), tool))) {
      const auto same = std::find_if(deepest.begin(), deepest.end(), [&](const PoseContact& d) {
        return d.contact.capsule == c.capsule && d.contact.object == c.object;
      });
      if (same == deepest.end()) {
        deepest.push_back({c, f, between});
      } else if (c.depth_m > same->contact.depth_m) {
        *same = {c, f, between};
      }
    }
  }
  poses = steps;
  return deepest;
}

}  // namespace

PathCollisions CheckPathCollisions(const RobotModel& robot, const ArmCapsules& arm,
                                   const ToolCapsuleOptions& tool, const CollisionScene& scene,
                                   const std::vector<Joints>& q, const PathCollisionOptions& options) {
  std::vector<std::vector<PoseContact>> contacts(q.size());
  std::vector<int> poses(q.size(), 1);
  std::vector<std::vector<PlacedCapsule>> placed(q.size());
  tbb::parallel_for(size_t(0), q.size(),
                    [&](size_t i) { placed[i] = PlaceCapsules(arm, ForwardKinematics(robot, q[i]), tool); });
  tbb::parallel_for(size_t(0), q.size(), [&](size_t i) {
    contacts[i] = ContactsUpTo(robot, arm, tool, scene, q, placed, i, options, poses[i]);
  });
  PathCollisions out;
  out.samples = static_cast<int>(q.size());
  for (int p : poses) out.poses += p;
  // The event each (capsule, object) pair has open: the one it touched in the sample before.
  std::map<std::pair<int, CollisionObject>, size_t> open;
  for (size_t i = 0; i < contacts.size(); ++i) {
    std::map<std::pair<int, CollisionObject>, size_t> still;
    for (const PoseContact& pc : contacts[i]) {
      const Contact& c = pc.contact;
      const std::pair<int, CollisionObject> key{c.capsule, c.object};
      const auto it = open.find(key);
      if (it == open.end()) {
        CollisionEvent e;
        const int link = c.capsule < static_cast<int>(arm.links.size()) ? c.capsule : -1;
        e.link = link >= 0 ? arm.links[link].link : "tool";
        e.object = c.object;
        e.first_sample = e.deepest_sample = static_cast<int>(i);
        e.depth_m = -1;
        out.events.push_back(e);
        still[key] = out.events.size() - 1;
      } else {
        still[key] = it->second;
      }
      CollisionEvent& e = out.events[still[key]];
      e.last_sample = static_cast<int>(i);
      if (c.depth_m > e.depth_m) {
        e.depth_m = c.depth_m;
        e.deepest_sample = static_cast<int>(i);
        e.deepest_fraction = pc.fraction;
        e.deepest_q = pc.q;
        e.point_in_base_m = c.point_in_base_m;
      }
    }
    open = std::move(still);
  }
  return out;
}

}  // namespace surfcap
