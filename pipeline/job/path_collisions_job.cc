#include "pipeline/job/path_collisions_job.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>
#include <stdexcept>

namespace surfcap {

ArmCapsules ArmCapsulesFor(const RobotJobOptions& robot) {
  const std::string& name = robot.robot.name;
  ArmCapsules arm = robot.urdf.path.empty() ? BuiltInArmCapsules(name) : ChainArmCapsules("");
  std::vector<double> radii = robot.collision_radii_m;
  if (!robot.urdf.path.empty()) {
    arm.why = "URDF arm '" + name + "': " + robot.urdf.collision_note;
    arm.source = "skeleton along the URDF's joint origins, radii bounding its <collision> primitives";
    if (radii.empty()) radii = robot.urdf.collision_radii_m;
  }
  if (radii.empty()) return arm;
  try {
    const std::string source = robot.collision_radii_m.empty() ? arm.source : "robot.collision_radii_m";
    arm = WithRadii(arm, radii);
    arm.source = source;
    return arm;
  } catch (const std::invalid_argument& e) {
    arm.why = std::string("robot.collision_radii_m does not fit arm '") + name + "': " + e.what();
    return arm;
  }
}

PathCollisionReport CheckTrajectory(const RobotJobOptions& robot, const SurfaceSamples& part,
                                    const Eigen::Isometry3d& base_from_part,
                                    const std::vector<TrajectorySample>& samples,
                                    const CollisionCheckOptions& options) {
  PathCollisionReport r;
  if (!options.enabled) {
    r.note = "NOT checked (--no-collision-check): try the program slowly first";
    return r;
  }
  const ArmCapsules arm = ArmCapsulesFor(robot);
  if (!arm.Usable()) {
    r.note = "NOT checked: " + arm.why;
    return r;
  }
  const CollisionScene scene(part.positions_m, part.faces, base_from_part, options.scene);
  std::vector<Joints> q;
  for (const TrajectorySample& s : samples) q.push_back(s.q);
  r.found = CheckPathCollisions(robot.robot, arm, options.tool, scene, q);
  r.checked = true;
  r.note = arm.source;
  for (const CollisionEvent& e : r.found.events) {
    // (between samples: where it was deepest, by the fraction of the way there)
    const TrajectorySample& s = samples[e.deepest_sample];
    const TrajectorySample& before = samples[std::max(0, e.deepest_sample - 1)];
    r.t_s.push_back(before.t_s + e.deepest_fraction * (s.t_s - before.t_s));
    r.s_m.push_back(before.s_m + e.deepest_fraction * (s.s_m - before.s_m));
    r.on_link.push_back(s.link);
  }
  return r;
}

namespace {

std::vector<PlacedCapsule> InPartFrame(std::vector<PlacedCapsule> capsules,
                                       const Eigen::Isometry3d& base_from_part) {
  const Eigen::Isometry3d part_from_base = base_from_part.inverse();
  for (PlacedCapsule& c : capsules) {
    c.a_m = part_from_base * c.a_m;
    c.b_m = part_from_base * c.b_m;
  }
  return capsules;
}

}  // namespace

PlacementCollisionHooks PlacementHooks(const SurfaceSamples& part, const std::vector<RobotJobOptions>& arms,
                                       const CollisionCheckOptions& options, bool collision_free) {
  PlacementCollisionHooks hooks;
  auto capsules = std::make_shared<std::map<std::string, ArmCapsules>>();
  // Each arm's base capsule in its base frame (on joint 1's axis: wherever the arm turns).
  auto bases = std::make_shared<std::map<std::string, std::vector<PlacedCapsule>>>();
  for (const RobotJobOptions& arm : arms) {
    const ArmCapsules a = ArmCapsulesFor(arm);
    if (a.Usable()) {
      (*capsules)[arm.robot.name] = a;
      ArmCapsules base = a;
      base.links.resize(1);
      (*bases)[arm.robot.name] = PlaceCapsules(base, ForwardKinematics(arm.robot, Joints::Zero()), {0, 0});
    } else {
      hooks.unchecked.push_back(a.why);
    }
  }
  if (capsules->empty()) return hooks;
  const auto scene = std::make_shared<const CollisionScene>(part.positions_m, part.faces,
                                                            Eigen::Isometry3d::Identity(), options.scene);
  hooks.blocks_base = [scene, bases](const RobotModel& robot, const Eigen::Isometry3d& base_from_part) {
    const auto it = bases->find(robot.name);
    if (it == bases->end()) return false;
    return !scene->Collisions(InPartFrame(it->second, base_from_part)).empty();
  };
  if (!collision_free) return hooks;
  const ToolCapsuleOptions tool = options.tool;
  hooks.collides = [scene, capsules, tool](const RobotModel& robot, const Joints& q,
                                           const Eigen::Isometry3d& base_from_part) {
    const auto it = capsules->find(robot.name);
    if (it == capsules->end()) return false;
    return !scene
                ->Collisions(
                    InPartFrame(PlaceCapsules(it->second, ForwardKinematics(robot, q), tool), base_from_part))
                .empty();
  };
  return hooks;
}

nlohmann::ordered_json CollisionsJson(const PathCollisionReport& r, const CollisionCheckOptions& options,
                                      const Eigen::Isometry3d& base_from_part) {
  nlohmann::ordered_json j;
  j["checked"] = r.checked;
  j["note"] = r.note;
  if (!r.checked) return j;
  j["samples"] = r.found.samples;
  j["poses"] = r.found.poses;
  j["tool_radius_mm"] = options.tool.radius_m * 1e3;
  j["tool_free_tip_mm"] = options.tool.free_tip_m * 1e3;
  j["table"] = options.scene.table;
  j["events"] = nlohmann::ordered_json::array();
  for (size_t i = 0; i < r.found.events.size(); ++i) {
    const CollisionEvent& e = r.found.events[i];
    const Eigen::Vector3d p = base_from_part.inverse() * e.point_in_base_m * 1e3;
    j["events"].push_back({{"link", e.link},
                           {"object", CollisionObjectName(e.object)},
                           {"first_sample", e.first_sample},
                           {"deepest_sample", e.deepest_sample},
                           {"last_sample", e.last_sample},
                           {"t_s", r.t_s[i]},
                           {"s_mm", r.s_m[i] * 1e3},
                           {"segment", r.on_link[i] ? "link" : "machining"},
                           {"depth_mm", e.depth_m * 1e3},
                           {"q_rad", std::vector<double>(e.deepest_q.data(), e.deepest_q.data() + 6)},
                           {"point_in_part_mm", {p.x(), p.y(), p.z()}}});
  }
  return j;
}

std::string CollisionHeaderLine(const PathCollisionReport& r, const CollisionCheckOptions& options) {
  if (!r.checked) return r.note;
  char text[200];
  std::snprintf(text, sizeof text,
                "checked at %d samples against the part%s (capsules, tool radius %.1f mm): %s",
                r.found.samples, options.scene.table ? " and its table" : "", options.tool.radius_m * 1e3,
                r.found.events.empty() ? "none" : "");
  std::string line = text;
  if (!r.found.events.empty())
    line += std::to_string(r.found.events.size()) + " COLLISIONS, written anyway (--allow-collisions)";
  return line;
}

PlyMesh CollisionsPly(const PathCollisionReport& r, const Eigen::Isometry3d& base_from_part,
                      double metres_per_unit) {
  PlyMesh m;
  m.comments = {
      "surfcap: where the arm or the tool touches the part (red) or its table (orange), each collision's "
      "deepest point; quality: its depth, mm"};
  for (const CollisionEvent& e : r.found.events) {
    const Eigen::Vector3d p = base_from_part.inverse() * e.point_in_base_m / metres_per_unit;
    m.positions.push_back(p.cast<float>());
    m.normals.push_back(Eigen::Vector3f::UnitZ());
    m.colours.push_back(e.object == CollisionObject::kPart ? Rgba{230, 20, 20, 255} : Rgba{255, 140, 0, 255});
    m.quality.push_back(static_cast<float>(e.depth_m * 1e3));
  }
  return m;
}

}  // namespace surfcap
