// KUKA KRL and ABB RAPID programs read back as their controllers would: every Cartesian target through
// the work object / $BASE, its configuration (S and T, confdata) choosing the IK solution, held to
// the path the program was written from (NAME_path.csv: the TCP in the robot's base, the joints).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <regex>
#include <sstream>

#include "kinematics/arms/controller_configuration.h"
#include "pipeline/io/json.h"
#include "test_files.h"

namespace surfcap {
namespace {

const std::string kSurfcap = SURFCAP_BINARY;
constexpr double kDeg = M_PI / 180;

struct PathRow {
  Eigen::Vector3d p_m;
  Joints q;
};

// The ok rows of NAME_path.csv: TCP (base frame, m) and joints.
std::vector<PathRow> ReadPath(const std::string& path) {
  std::istringstream in(test::ReadFile(path));
  std::string line;
  std::getline(in, line);
  std::map<std::string, int> column;
  {
    std::istringstream header(line);
    std::string name;
    for (int i = 0; std::getline(header, name, ','); ++i) column[name] = i;
  }
  std::vector<PathRow> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (cells[column.at("status")] != "ok") continue;
    PathRow r;
    for (int i = 0; i < 3; ++i) r.p_m[i] = std::stod(cells[column.at(std::string("p") + "xyz"[i])]);
    for (int j = 0; j < 6; ++j) r.q[j] = std::stod(cells[column.at("q" + std::to_string(j + 1))]);
    rows.push_back(r);
  }
  return rows;
}

Eigen::Isometry3d KukaFrame(const std::vector<double>& v) {  // X Y Z (mm) A B C (deg)
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(v[0], v[1], v[2]) * 1e-3;
  t.linear() = (Eigen::AngleAxisd(v[3] * kDeg, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(v[4] * kDeg, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(v[5] * kDeg, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  return t;
}

Eigen::Isometry3d AbbFrame(const std::vector<double>& v) {  // x y z (mm) q1..q4 (w first)
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(v[0], v[1], v[2]) * 1e-3;
  t.linear() = Eigen::Quaterniond(v[3], v[4], v[5], v[6]).normalized().toRotationMatrix();
  return t;
}

std::vector<double> Numbers(const std::string& text) {
  std::vector<double> out;
  static const std::regex number(R"([-+]?[0-9]*\.?[0-9]+(?:[eE][-+]?[0-9]+)?)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), number); it != std::sregex_iterator(); ++it)
    out.push_back(std::stod(it->str()));
  return out;
}

// What both readers compare: each Cartesian target (base frame) against the nearest path row, the
// joints its configuration selects against that row's, and the segment times' sum.
struct Verdict {
  int targets = 0;
  double worst_mm = 0, worst_deg = 0, worst_joint_rad = 0, time_s = 0;
};

void Judge(const RobotModel& robot, const std::vector<PathRow>& path, const Eigen::Isometry3d& base_from_tcp,
           const std::optional<Joints>& q, Verdict& v) {
  ++v.targets;
  size_t nearest = 0;
  for (size_t i = 1; i < path.size(); ++i) {
    if ((path[i].p_m - base_from_tcp.translation()).norm() <
        (path[nearest].p_m - base_from_tcp.translation()).norm())
      nearest = i;
  }
  const Eigen::Isometry3d fk = TcpPose(robot, path[nearest].q);
  v.worst_mm = std::max(v.worst_mm, (fk.translation() - base_from_tcp.translation()).norm() * 1e3);
  v.worst_deg = std::max(v.worst_deg,
                         Eigen::AngleAxisd(fk.linear().transpose() * base_from_tcp.linear()).angle() / kDeg);
  ASSERT_TRUE(q.has_value()) << "no IK solution has the target's configuration";
  v.worst_joint_rad = std::max(v.worst_joint_rad, (*q - path[nearest].q).cwiseAbs().maxCoeff());
}

double CycleAndMachining(const std::string& summary_path, double* machining_s) {
  const JsonValue summary = ParseJson(test::ReadFile(summary_path));
  for (const auto& [k, v] : summary.object) {
    if (k != "timing") continue;
    for (const auto& [kk, vv] : v.object) {
      if (kk == "machining_time_s") *machining_s = vv.number;
    }
  }
  return *machining_s;
}

// WP1 at 5 mm, its raster at 0 deg every 40 mm, machined by `robot` placed at `bottom_centre` (mm),
// joint accelerations 10 rad/s^2, the program `format` written to `out`.
bool WriteWp1Program(const test::TempDir& dir, const std::string& robot, const std::string& bottom_centre,
                     const std::string& format, const std::string& out, const std::string& extra = "",
                     const std::string& wp = "wp1") {
  const std::string stl = dir.File(wp + ".stl");
  if (test::Run(kSurfcap + " workpiece " + wp + " --spacing 5 -o " + stl).exit_code != 0) return false;
  std::string placement = " --bottom-centre " + bottom_centre;
  if (bottom_centre == "place") {  // where surfcap place puts the part for this arm
    const auto p =
        test::Run(kSurfcap + " place " + stl + " --robot " + robot + " --samples 128 --local-evaluations 40" +
                  " --picture-cells 0 --no-table -q --no-report --no-png -o " + dir.File("placed"));
    EXPECT_EQ(p.exit_code, 0) << p.err;
    placement = " --config " + dir.File("placed/" + wp + "_placement.json");
  }
  // Links retract by 20 mm: WP2 stands 70 mm high at 5 mm facets, and at some placements `surfcap place`
  // finds a 10 mm retract lets a link's joint move dip the tool into a peak (the run then writes no
  // program and says so: PathCollisions.*).
  const auto r =
      test::Run(kSurfcap + " path " + stl +
                " --raster 0 --step 40 --clearance 20 --no-table -q --no-report --no-png --robot " + robot +
                placement + " --joint-accel 10 --program " + format + extra + " -o " + out);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0;
}

// The program as one text: every line of `main` that calls a part (`call` matches it, its group 1
// the part's name) replaced by that part's file (`folder`/NAME + `extension`), in call order.
std::string Expanded(const std::string& main, const std::regex& call, const std::string& folder,
                     const std::string& extension, int* parts) {
  std::string out;
  std::istringstream lines(main);
  std::smatch m;
  for (std::string line; std::getline(lines, line);) {
    if (std::regex_match(line, m, call)) {
      out += test::ReadFile(folder + "/" + m[1].str() + extension);
      ++*parts;
    } else {
      out += line + "\n";
    }
  }
  return out;
}

// A KR 6 R700 sixx machining WP1's (or WP2's) raster: the .dat's E6POS targets in $BASE within 0.01 mm and
// 0.05 deg of the path's TCP, S and T selecting the path's own joints (to 1e-4 rad: the targets carry
// 1e-4 mm and 1e-5 deg), the LIN segments' length / $VEL.CP summing to the machining time (0.5 %).
void CheckKrl(const test::TempDir& dir, const std::string& src, const std::string& dat,
              const std::string& wp) {
  const RobotModel robot = BuiltInRobot("kr6_r700_sixx");
  const std::vector<PathRow> path = ReadPath(dir.File("k/" + wp + "_path.csv"));
  EXPECT_EQ(src.rfind("&ACCESS RVP\n&REL 1\nDEF " + wp + "( )\n", 0), 0u);
  EXPECT_NE(src.find("; collisions: checked at "), std::string::npos);
  EXPECT_NE(src.find("mm): none\n"), std::string::npos);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(src, m, std::regex(R"(\$BASE = \{([^}]*)\})")));
  const Eigen::Isometry3d base_from_part = KukaFrame(Numbers(m[1]));
  std::map<std::string, std::string> declared;
  const std::regex decl(R"(DECL E6(?:POS|AXIS) (X[PJ][0-9]+)=\{([^}]*)\})");
  for (auto it = std::sregex_iterator(dat.begin(), dat.end(), decl); it != std::sregex_iterator(); ++it)
    declared[(*it)[1]] = (*it)[2];
  Verdict v;
  double speed = 0, length_mm = 0, time_s = 0;
  Eigen::Vector3d previous = Eigen::Vector3d::Constant(NAN);
  std::istringstream lines(src);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("$VEL.CP = ", 0) == 0) speed = std::stod(line.substr(10));
    if (line.rfind("PTP ", 0) == 0) {
      const std::vector<double> a = Numbers(declared.at(line.substr(4)));
      Joints q;
      for (int j = 0; j < 6; ++j) q[j] = a[2 * j + 1] * kDeg;  // "A1 v,A2 v,...": every second number
      previous = (base_from_part.inverse() * TcpPose(robot, q)).translation() * 1e3;
    }
    if (line.rfind("LIN ", 0) != 0) continue;
    const std::string name = line.substr(4, line.find(' ', 4) - 4);
    const std::vector<double> x = Numbers(declared.at(name));
    const KukaConfiguration c{static_cast<int>(x[6]), static_cast<int>(x[7])};
    const Eigen::Isometry3d base_from_tcp = base_from_part * KukaFrame(x);
    Judge(robot, path, base_from_tcp, SolveWithConfiguration(robot, base_from_tcp, c), v);
    const Eigen::Vector3d here(x[0], x[1], x[2]);
    length_mm += (here - previous).norm();
    time_s += (here - previous).norm() * 1e-3 / speed;
    previous = here;
  }
  double machining_s = 0;
  CycleAndMachining(dir.File("k/" + wp + "_path_summary.json"), &machining_s);
  std::printf(
      "KRL: %d LIN targets, worst %.2g mm %.2g deg, joints %.2g rad; %.1f mm in %.3f s (timed %.3f s)\n",
      v.targets, v.worst_mm, v.worst_deg, v.worst_joint_rad, length_mm, time_s, machining_s);
  EXPECT_GT(v.targets, 300);
  EXPECT_LT(v.worst_mm, 0.01);
  EXPECT_LT(v.worst_deg, 0.05);
  EXPECT_LT(v.worst_joint_rad, 1e-4);
  EXPECT_NEAR(time_s / machining_s, 1, 0.005);
}

// WP1 and WP2 at the placements `surfcap place` finds for the arm; WP1 with --max-moves 100, at 450, 0, 0 mm,
// the same program comes as NAME.src calling NAME_1 ... NAME_4: read as one.
TEST(ControllerPrograms, KrlReadBack) {
  struct Case {
    std::string wp, placement, extra;
  };
  for (const Case& t :
       {Case{"wp1", "place", ""}, Case{"wp2", "place", ""}, Case{"wp1", "450,0,0", " --max-moves 100"}}) {
    SCOPED_TRACE(t.wp + " " + t.placement + t.extra);
    test::TempDir dir;
    ASSERT_TRUE(WriteWp1Program(dir, "kr6_r700_sixx", t.placement, "krl", dir.File("k"), t.extra, t.wp));
    int parts = 0;
    const std::string src =
        Expanded(test::ReadFile(dir.File("k/" + t.wp + ".src")), std::regex("(" + t.wp + R"(_[0-9]+)\( \))"),
                 dir.File("k"), ".src", &parts);
    std::string dat = test::ReadFile(dir.File("k/" + t.wp + ".dat"));
    for (int k = 1; k <= parts; ++k)
      dat += test::ReadFile(dir.File("k/" + t.wp + "_" + std::to_string(k) + ".dat"));
    if (t.extra.empty())
      EXPECT_EQ(parts, 0);
    else
      EXPECT_GE(parts, 2);  // (100 moves a file: as many as the chord tolerance gives points)
    CheckKrl(dir, src, dat, t.wp);
  }
}

// An IRB 2400 on the same raster, RAPID: every MoveL robtarget through the work object within 0.01
// mm and 0.05 deg of the path, its confdata selecting the path's joints, MoveL times summing to the
// machining time; the MoveAbsJ targets are the links' joints.
void CheckRapid(const test::TempDir& dir, const std::string& mod) {
  const RobotModel robot = BuiltInRobot("irb2400_10");
  const std::vector<PathRow> path = ReadPath(dir.File("a/wp1_path.csv"));
  EXPECT_EQ(mod.rfind("MODULE wp1\n", 0), 0u);
  EXPECT_NE(mod.find("ENDPROC\nENDMODULE\n"), std::string::npos);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(
      mod, m, std::regex(R"(wobjdata surfcap_part := \[FALSE,TRUE,"",(\[\[[^\]]*\],\[[^\]]*\]\]))")));
  const Eigen::Isometry3d base_from_part = AbbFrame(Numbers(m[1]));
  Verdict v;
  double length_mm = 0, time_s = 0;
  int joint_moves = 0;
  Eigen::Vector3d previous = Eigen::Vector3d::Constant(NAN);
  std::istringstream lines(mod);
  for (std::string line; std::getline(lines, line);) {
    const std::vector<double> x = Numbers(line);
    if (line.find("MoveAbsJ [[") != std::string::npos) {
      Joints q;
      for (int j = 0; j < 6; ++j) q[j] = x[j] * kDeg;
      previous = (base_from_part.inverse() * TcpPose(robot, q)).translation() * 1e3;
      ++joint_moves;
    }
    if (line.find("MoveL [[") == std::string::npos) continue;
    // [[x,y,z],[q1..q4],[cf1,cf4,cf6,cfx],[9E9 x 6]], [v_tcp, ...]
    const AbbConfiguration c{static_cast<int>(x[7]), static_cast<int>(x[8]), static_cast<int>(x[9]),
                             static_cast<int>(x[10])};
    const Eigen::Isometry3d base_from_tcp = base_from_part * AbbFrame(x);
    Judge(robot, path, base_from_tcp, SolveWithConfiguration(robot, base_from_tcp, c), v);
    const Eigen::Vector3d here(x[0], x[1], x[2]);
    length_mm += (here - previous).norm();
    time_s += (here - previous).norm() / x[17];
    previous = here;
  }
  double machining_s = 0;
  CycleAndMachining(dir.File("a/wp1_path_summary.json"), &machining_s);
  std::printf(
      "RAPID: %d MoveL, %d MoveAbsJ, worst %.2g mm %.2g deg, joints %.2g rad; %.1f mm in %.3f s (timed %.3f "
      "s)\n",
      v.targets, joint_moves, v.worst_mm, v.worst_deg, v.worst_joint_rad, length_mm, time_s, machining_s);
  EXPECT_GT(v.targets, 300);
  EXPECT_GT(joint_moves, 1);
  EXPECT_LT(v.worst_mm, 0.01);
  EXPECT_LT(v.worst_deg, 0.05);
  EXPECT_LT(v.worst_joint_rad, 1e-4);
  EXPECT_NEAR(time_s / machining_s, 1, 0.005);
}

// Once at the placement `surfcap place` finds for the arm; with --max-moves 100, at 900, 0, 0 mm, the
// same program comes as NAME.mod calling NAME_1_run ... NAME_4_run, each in its own module: read as one.
TEST(ControllerPrograms, RapidReadBack) {
  for (const std::string& extra : {std::string(), std::string(" --max-moves 100")}) {
    SCOPED_TRACE(extra);
    test::TempDir dir;
    ASSERT_TRUE(WriteWp1Program(dir, "irb2400_10", extra.empty() ? "place" : "900,0,0", "rapid",
                                dir.File("a"), extra));
    int parts = 0;
    const std::string mod = Expanded(test::ReadFile(dir.File("a/wp1.mod")),
                                     std::regex(R"(    (wp1_[0-9]+)_run;)"), dir.File("a"), ".mod", &parts);
    if (extra.empty())
      EXPECT_EQ(parts, 0);
    else
      EXPECT_GE(parts, 2);
    CheckRapid(dir, mod);
  }
}

// --ur-motion movel: a UR5 machining WP1's and WP2's rasters, at the placement surfcap place finds, as movel
// targets p[x, y, z, rx, ry, rz] (base, m, rotation vector) within 0.01 mm and 0.05 deg of the path's TCP,
// the segments' lengths over their v summing to the machining time (0.5 %), every machined point's blend r
// either the blend or 0 at a run's end, the links and the first move movej.
void CheckUrMovel(const std::string& wp) {
  SCOPED_TRACE(wp);
  test::TempDir dir;
  ASSERT_TRUE(WriteWp1Program(dir, "ur5", "place", "ur", dir.File("u"), " --ur-motion movel", wp));
  const std::string script = test::ReadFile(dir.File("u/" + wp + ".script"));
  const RobotModel robot = BuiltInRobot("ur5");
  const std::vector<PathRow> path = ReadPath(dir.File("u/" + wp + "_path.csv"));
  Verdict v;
  int joint_moves = 0, stops = 0;
  double length_m = 0, time_s = 0;
  Eigen::Vector3d previous = Eigen::Vector3d::Constant(NAN);
  std::istringstream lines(script);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("  movej(", 0) == 0) {
      ++joint_moves;
      const std::vector<double> a = Numbers(line);
      Joints q;
      for (int j = 0; j < 6; ++j) q[j] = a[j];
      previous = TcpPose(robot, q).translation();
    }
    if (line.rfind("  movel(p[", 0) != 0) continue;
    const std::vector<double> x = Numbers(line);
    ASSERT_EQ(x.size(), 9u) << line;  // pose, a, v, r
    Eigen::Isometry3d base_from_tcp = Eigen::Isometry3d::Identity();
    const Eigen::Vector3d rv(x[3], x[4], x[5]);
    base_from_tcp.linear() = Eigen::AngleAxisd(rv.norm(), rv.normalized()).toRotationMatrix();
    base_from_tcp.translation() = Eigen::Vector3d(x[0], x[1], x[2]);
    size_t nearest = 0;
    for (size_t i = 1; i < path.size(); ++i) {
      if ((path[i].p_m - base_from_tcp.translation()).norm() <
          (path[nearest].p_m - base_from_tcp.translation()).norm())
        nearest = i;
    }
    Judge(robot, path, base_from_tcp, path[nearest].q, v);
    EXPECT_GT(x[6], 0) << line;
    stops += x[8] == 0;
    length_m += (base_from_tcp.translation() - previous).norm();
    time_s += (base_from_tcp.translation() - previous).norm() / x[7];
    previous = base_from_tcp.translation();
  }
  double machining_s = 0;
  CycleAndMachining(dir.File("u/" + wp + "_path_summary.json"), &machining_s);
  std::printf(
      "URScript movel: %d targets, %d stops, %d movej, worst %.2g mm %.2g deg; %.1f mm in %.3f s (timed %.3f "
      "s)\n",
      v.targets, stops, joint_moves, v.worst_mm, v.worst_deg, length_m * 1e3, time_s, machining_s);
  EXPECT_GT(v.targets, 150);
  EXPECT_LT(v.worst_mm, 0.01);
  EXPECT_LT(v.worst_deg, 0.05);
  EXPECT_NEAR(time_s / machining_s, 1, 0.005);
  EXPECT_GE(stops, 2);  // every run ends at rest
  EXPECT_GT(joint_moves, stops);
  EXPECT_EQ(script.find("servoj"), std::string::npos);
}

TEST(ControllerPrograms, UrMovelReadBack) {
  CheckUrMovel("wp1");
  CheckUrMovel("wp2");
}

}  // namespace
}  // namespace surfcap
