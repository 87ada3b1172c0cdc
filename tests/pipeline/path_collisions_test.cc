// surfcap path's collision check end to end: a part placed where the arm passes through it gives the
// events (each one where forward kinematics puts the link), NAME_collisions.ply, exit 6 and no program;
// --allow-collisions writes the program saying so, --no-collision-check says it did not check; an arm
// without a collision model is refused before any work, and takes radii from the config.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "kinematics/collision/arm_capsules.h"
#include "pipeline/io/json.h"
#include "test_files.h"
#include "test_urdf.h"

namespace surfcap {
namespace {

const std::string kSurfcap = SURFCAP_BINARY;
// WP2 on a 4 mm grid (written by each test: quicker than meshes/wp2.stl's 2 mm under the sanitizers).
std::string Wp2At4mm(const test::TempDir& dir) {
  const std::string stl = dir.File("wp2.stl");
  EXPECT_EQ(test::Run(kSurfcap + " workpiece wp2 --spacing 4 -o " + stl).exit_code, 0);
  return stl;
}

const JsonValue& Member(const JsonValue& object, const std::string& key) {
  for (const auto& [k, v] : object.object) {
    if (k == key) return v;
  }
  throw std::runtime_error("no key " + key);
}

// Row `row` of NAME_trajectory.csv: q1..q6.
Joints TrajectoryJoints(const std::string& csv, int row) {
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  {
    std::istringstream header(line);
    for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  }
  for (int i = 0; i <= row; ++i) std::getline(in, line);
  std::istringstream cells(line);
  Joints q;
  int k = 0;
  for (std::string cell; std::getline(cells, cell, ',') && k < static_cast<int>(names.size()); ++k) {
    if (names[k].size() == 2 && names[k][0] == 'q') q[names[k][1] - '1'] = std::stod(cell);
  }
  return q;
}

double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = b - a;
  const double t = std::clamp((p - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * d)).norm();
}

// WP2 lifted to 350 mm above the UR5's base and 350 mm in front of it: reaching its far side the
// forearm (and the upper arm) pass through it.
TEST(PathCollisions, ArmThroughThePartGivesEventsAndNoProgram) {
  test::TempDir dir;
  const std::string common =
      " path " + Wp2At4mm(dir) +
      " --raster 0 --step 20 --joint-accel 15 --bottom-centre 0,-350,350 --no-table -q "
      "--no-report --no-png --program ur,ros -o ";
  const auto r = test::Run(kSurfcap + common + dir.File("a"));
  ASSERT_EQ(r.exit_code, 6) << r.err;
  EXPECT_NE(r.err.find("collision(s) on the trajectory"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--allow-collisions"), std::string::npos) << r.err;
  EXPECT_FALSE(test::Exists(dir.File("a/wp2.script")));
  EXPECT_FALSE(test::Exists(dir.File("a/wp2_trajectory.yaml")));
  ASSERT_TRUE(test::Exists(dir.File("a/wp2_trajectory.csv")));
  const JsonValue summary = ParseJson(test::ReadFile(dir.File("a/wp2_path_summary.json")));
  const JsonValue& c = Member(summary, "collisions");
  EXPECT_TRUE(Member(c, "checked").boolean);
  const JsonValue& events = Member(c, "events");
  ASSERT_GT(events.array.size(), 0u);
  // Each event where the link is: its point lies radius - depth from the link's axis, the capsule
  // placed by forward kinematics of the event's joints (at its deepest pose, between the trajectory's
  // samples deepest - 1 and deepest: its joints within theirs, its time within theirs).
  const std::string trajectory = test::ReadFile(dir.File("a/wp2_trajectory.csv"));
  const RobotModel ur5 = BuiltInRobot("ur5");
  const ArmCapsules arm = BuiltInArmCapsules("ur5");
  const Eigen::Isometry3d base_from_part(Eigen::Translation3d(0, -0.35, 0.35));
  bool forearm_in_part = false;
  for (const JsonValue& e : events.array) {
    const std::string link = Member(e, "link").string;
    const bool part = Member(e, "object").string == "part";
    forearm_in_part |= link == "forearm" && part;
    EXPECT_LE(Member(e, "first_sample").number, Member(e, "last_sample").number);
    const int sample = static_cast<int>(Member(e, "deepest_sample").number);
    EXPECT_GE(Member(e, "t_s").number, 0.008 * (sample - 1) - 1e-9);
    EXPECT_LE(Member(e, "t_s").number, 0.008 * sample + 1e-9);
    Joints q;
    for (int j = 0; j < 6; ++j) q[j] = Member(e, "q_rad").array[j].number;
    const Joints q0 = TrajectoryJoints(trajectory, std::max(0, sample - 1)),
                 q1 = TrajectoryJoints(trajectory, sample);
    for (int j = 0; j < 6; ++j) {
      EXPECT_GE(q[j], std::min(q0[j], q1[j]) - 1e-6) << link;
      EXPECT_LE(q[j], std::max(q0[j], q1[j]) + 1e-6) << link;
    }
    const std::vector<PlacedCapsule> capsules =
        PlaceCapsules(arm, ForwardKinematics(ur5, q), ToolCapsuleOptions{});
    const PlacedCapsule* capsule = &capsules.back();
    for (size_t i = 0; i < arm.links.size(); ++i) {
      if (arm.links[i].link == link) capsule = &capsules[i];
    }
    const JsonValue& p = Member(e, "point_in_part_mm");
    const Eigen::Vector3d point =
        base_from_part * (Eigen::Vector3d(p.array[0].number, p.array[1].number, p.array[2].number) * 1e-3);
    const double depth = Member(e, "depth_mm").number * 1e-3;
    EXPECT_GT(depth, 0) << link;
    // (where the axis crosses the part the point is the axis's middle)
    if (depth < capsule->radius_m - 1e-9) {
      EXPECT_NEAR(DistanceToSegment(point, capsule->a_m, capsule->b_m), capsule->radius_m - depth, 1e-9)
          << link;
    }
  }
  EXPECT_TRUE(forearm_in_part);
  const std::string ply = test::ReadFile(dir.File("a/wp2_collisions.ply"));
  EXPECT_NE(ply.find("element vertex " + std::to_string(events.array.size()) + "\n"), std::string::npos);

  const auto allowed = test::Run(kSurfcap + common + dir.File("b") + " --allow-collisions");
  ASSERT_EQ(allowed.exit_code, 0) << allowed.err;
  const std::string script = test::ReadFile(dir.File("b/wp2.script"));
  EXPECT_NE(
      script.find(std::to_string(events.array.size()) + " COLLISIONS, written anyway (--allow-collisions)"),
      std::string::npos);
  const auto unchecked = test::Run(kSurfcap + common + dir.File("c") + " --no-collision-check");
  ASSERT_EQ(unchecked.exit_code, 0) << unchecked.err;
  EXPECT_NE(test::ReadFile(dir.File("c/wp2_trajectory.yaml"))
                .find("# collisions: NOT checked (--no-collision-check)"),
            std::string::npos);
  EXPECT_FALSE(test::Exists(dir.File("c/wp2_collisions.ply")));
}

// A link between raster lines whose 10 mm retract lets the joint move dip the tool into one of WP2's
// peaks (5 mm grid, the UR5 at a placement `surfcap place` once found): the run names the link and
// --clearance; 20 mm lifts it clear and the program is written.
TEST(PathCollisions, ALinkIntoThePartNamesTheClearance) {
  test::TempDir dir;
  const std::string stl = dir.File("wp2.stl");
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp2 --spacing 5 -o " + stl).exit_code, 0);
  const std::string args = " path " + stl +
                           " --raster 0 --step 40 --no-table -q --no-report --no-png --robot ur5"
                           " --bottom-centre=-315.67,342.03,-68.35 --rotation-rpy 0,0,-64.23"
                           " --branch right-up-noflip --joint-accel 10 --program ur -o ";
  const auto low = test::Run(kSurfcap + args + dir.File("low"));
  EXPECT_EQ(low.exit_code, 6) << low.err;
  EXPECT_NE(low.err.find("on links between runs, which retract by --clearance 10 mm"), std::string::npos)
      << low.err;
  EXPECT_FALSE(test::Exists(dir.File("low/wp2.script")));
  const auto high = test::Run(kSurfcap + args + dir.File("high") + " --clearance 20");
  EXPECT_EQ(high.exit_code, 0) << high.err;
  EXPECT_TRUE(test::Exists(dir.File("high/wp2.script")));
}

// A URDF arm has no collision model: --program is refused before any work (exit 2, naming the config
// key and the flag); with robot.collision_radii_m it is checked; the wrong count is a config error.
TEST(PathCollisions, UrdfArmNeedsRadii) {
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp1 --spacing 10 -o " + dir.File("wp1.stl")).exit_code, 0);
  test::WriteFile(dir.File("kr6.urdf"), test::Urdf(test::Kr6Joints()));
  const std::string common =
      " path " + dir.File("wp1.stl") + " --robot-urdf " + dir.File("kr6.urdf") +
      " --bottom-centre 450,0,0 --raster 0 --step 40 --joint-accel 20 --program ros -q "
      "--no-table --no-report --no-png";
  const auto refused = test::Run(kSurfcap + common + " -o " + dir.File("a"));
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("robot.collision_radii_m"), std::string::npos) << refused.err;
  EXPECT_NE(refused.err.find("--no-collision-check"), std::string::npos) << refused.err;
  EXPECT_FALSE(test::Exists(dir.File("a")));
  test::WriteFile(dir.File("radii.json"),
                  R"({"robot": {"collision_radii_m": [0.12, 0.1, 0.075, 0.075, 0.055, 0.05, 0.045]}})");
  const auto given =
      test::Run(kSurfcap + common + " --config " + dir.File("radii.json") + " -o " + dir.File("b"));
  ASSERT_EQ(given.exit_code, 0) << given.err;
  EXPECT_NE(test::ReadFile(dir.File("b/wp1_trajectory.yaml")).find("# collisions: checked at "),
            std::string::npos);
  // With <collision> primitives on every link the URDF's own radii serve (the spheres' radii here).
  std::vector<test::JointSpec> joints = test::Kr6Joints();
  for (test::JointSpec& j : joints) {
    if (j.type != "fixed")
      j.child_body = "<collision><geometry><sphere radius=\"0.06\"/></geometry></collision>";
  }
  std::string xml = test::Urdf(joints);
  xml.replace(
      xml.find("<link name=\"base_link\"/>"), 24,
      "<link name=\"base_link\"><collision><geometry><sphere radius=\"0.1\"/></geometry></collision></link>");
  test::WriteFile(dir.File("kr6c.urdf"), xml);
  const std::string with_primitives =
      " path " + dir.File("wp1.stl") + " --robot-urdf " + dir.File("kr6c.urdf") +
      " --bottom-centre 450,0,0 --raster 0 --step 40 --joint-accel 20 --program ros -q "
      "--no-table --no-report --no-png -o " +
      dir.File("d");
  const auto own = test::Run(kSurfcap + with_primitives);
  ASSERT_EQ(own.exit_code, 0) << own.err;
  const JsonValue summary = ParseJson(test::ReadFile(dir.File("d/wp1_path_summary.json")));
  EXPECT_NE(Member(Member(summary, "collisions"), "note").string.find("<collision> primitives"),
            std::string::npos);
  test::WriteFile(dir.File("few.json"), R"({"robot": {"collision_radii_m": [0.12, 0.1]}})");
  EXPECT_EQ(
      test::Run(kSurfcap + common + " --config " + dir.File("few.json") + " -o " + dir.File("c")).exit_code,
      4);
}

// Coverage (percent) from surfcap place's "every point:" line.
double PlacedCoverage(const std::string& out) {
  const size_t at = out.find("coverage ", out.find("every point:"));
  return at == std::string::npos ? -1 : std::stod(out.substr(at + 9));
}

// surfcap place --collision-free at the placement of the test above (one candidate): the points
// reached only with a collision are counted out, and the coverage falls by exactly their share; the
// robot's base is a keep-out in any case: bounds around the base reach nothing, and say why.
TEST(PlaceCollisions, CollisionFreeCountsOutCollidingPoints) {
  test::TempDir dir;
  const std::string wp2 = Wp2At4mm(dir);
  const std::string common = " place " + wp2 +
                             " --x 0,0 --y -350,-350 --z 350,350 --yaw 0,0 --min-coverage 0 --sample-points "
                             "300 --picture-cells 0 -q "
                             "--no-report --no-png --no-table -o ";
  const auto plain = test::Run(kSurfcap + common + dir.File("a"));
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const auto free = test::Run(kSurfcap + common + dir.File("b") + " --collision-free");
  ASSERT_EQ(free.exit_code, 0) << free.err;
  const size_t at = free.out.find("collision-free: ");
  ASSERT_NE(at, std::string::npos) << free.out;
  const int colliding = std::stoi(free.out.substr(at + 16));
  EXPECT_GT(colliding, 100);
  const JsonValue summary = ParseJson(test::ReadFile(dir.File("a/wp2_summary.json")));
  const double ok_points = Member(Member(summary, "surface_status_counts"), "ok").number;
  EXPECT_NEAR(PlacedCoverage(plain.out) - PlacedCoverage(free.out), 100.0 * colliding / ok_points, 0.1);

  const auto base = test::Run(kSurfcap + " place " + wp2 +
                              " --x -50,50 --y -50,50 --z -100,-50 --samples 64 --local-evaluations 20 "
                              "--picture-cells 0 -q --no-report --no-png "
                              "--no-table -o " +
                              dir.File("c"));
  ASSERT_EQ(base.exit_code, 0) << base.err;
  EXPECT_EQ(PlacedCoverage(base.out), 0) << base.out;
  EXPECT_NE(base.out.find("stands in the robot's base"), std::string::npos) << base.out;
}

}  // namespace
}  // namespace surfcap
