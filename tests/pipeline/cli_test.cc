// End-to-end tests of the surfcap program: what a user runs, checked against ground truth.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <thread>

#include "geometry/surface/workpiece.h"
#include "kinematics/arms/forward_kinematics.h"
#include "kinematics/method/constrained_jacobian.h"
#include "pipeline/io/json.h"
#include "test_files.h"
#include "test_png.h"
#include "test_urdf.h"

namespace surfcap {
namespace {

const std::string kSurfcap = SURFCAP_BINARY;
const std::string kSource = SURFCAP_SOURCE_DIR;

struct Table {
  std::map<std::string, int> column;
  std::vector<std::vector<std::string>> rows;
  double Num(size_t row, const std::string& name) const {
    const std::string& cell = rows[row][column.at(name)];
    return cell.empty() ? NAN : std::stod(cell);
  }
  const std::string& Str(size_t row, const std::string& name) const { return rows[row][column.at(name)]; }
};

Table ReadCsv(const std::string& path) {
  Table t;
  std::istringstream in(test::ReadFile(path));
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ls(line);
    while (std::getline(ls, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    if (header) {
      for (size_t i = 0; i < cells.size(); ++i) t.column[cells[i]] = static_cast<int>(i);
      header = false;
    } else {
      EXPECT_EQ(cells.size(), t.column.size()) << line.substr(0, 80);
      cells.resize(t.column.size());
      t.rows.push_back(cells);
    }
  }
  return t;
}

const JsonValue& Member(const JsonValue& object, const std::string& key) {
  for (const auto& [k, v] : object.object) {
    if (k == key) return v;
  }
  throw std::runtime_error("no key " + key);
}

// `surfcap bench` on a small part: every configuration (3 fits x 1 and 2 threads) runs and reports
// stage times that add up, the ratio lines, and fits that agree with the baseline. (Times are only
// checked to be there and consistent, never against a speed.)
TEST(Cli, BenchReportsEveryConfiguration) {
#ifdef SURFCAP_SANITIZED
  const int rounds =
      1;  // the same code once (95 s of the sanitized run with two rounds; see tests/CMakeLists.txt)
#else
  const int rounds = 2;
#endif
  test::TempDir dir;
  const std::string json_path = dir.File("bench.json");
  const test::CommandResult r = test::Run(kSurfcap + " bench --sizes 3000 --repeat " +
                                          std::to_string(rounds) + " -q --json " + json_path);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  for (const char* fit : {"cgal-qr   1", "baseline  1", "native    1"})
    EXPECT_NE(r.out.find(fit), std::string::npos) << fit;
  EXPECT_NE(r.out.find("x faster than the baseline; native fit "), std::string::npos) << r.out;
  if (cores > 1) {
    EXPECT_NE(r.out.find(" threads vs 1, native fit, end to end: "), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("(median of " + std::to_string(rounds) + " rounds' ratios)"), std::string::npos)
        << r.out;
  }
  const JsonValue bench = ParseJson(test::ReadFile(json_path));
  const JsonValue& runs = Member(bench, "runs");
  int timed = 0;
  for (const JsonValue& run : runs.array) {
    if (run.object.front().first != "vertices") continue;
    if (run.object.size() > 1 && run.object[1].first == "accuracy") {
      const JsonValue& a = Member(run, "accuracy");
      EXPECT_LT(Member(a, "max_relative_k_difference").number, 1e-9);
      EXPECT_LT(Member(a, "native_max_relative_k_difference").number, 1e-9);
      EXPECT_LT(Member(a, "max_normal_difference").number, 1e-9);
      EXPECT_GT(Member(a, "points").number, 2000);
      continue;
    }
    ++timed;
    const double threads = Member(run, "threads").number;
    EXPECT_TRUE(threads == 1 || threads == cores) << threads;
    EXPECT_GT(Member(run, "vertices").number, 2900);
    const JsonValue& seconds = Member(run, "seconds");
    double stages = 0;
    for (const char* stage : {"load", "neighbourhoods", "fit", "branches", "kinematics", "write"}) {
      EXPECT_GE(Member(seconds, stage).number, 0) << stage;
      stages += Member(seconds, stage).number;
    }
    const double total = Member(seconds, "total").number;
    EXPECT_GT(total, 0);
    EXPECT_LE(stages, total * 1.001);
    EXPECT_GT(stages, 0.5 * total);  // the stages are most of the job
    EXPECT_GT(Member(run, "peak_rss_kb").number, 1000);
  }
  EXPECT_EQ(timed, 6);
}

// A timed run of the bench (a new surfcap process each) that cannot run says why on its one line
// of output, and exits with the internal-error code; the bench then names the child's reason.
TEST(Cli, BenchTimedRunReportsItsFailure) {
  test::TempDir dir;
  const test::CommandResult r = test::Run(kSurfcap + " bench --run-one " + dir.File("missing.stl") +
                                          " --run-output " + dir.File("out") + " --run-fit 0 --threads 1 -q");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.out.rfind("error ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("missing.stl"), std::string::npos) << r.out;
  const test::CommandResult bad_fit =
      test::Run(kSurfcap + " bench --run-one " + dir.File("missing.stl") + " --run-output " +
                dir.File("out") + " --run-fit 7 --threads 1 -q");
  EXPECT_EQ(bad_fit.exit_code, 1);
  EXPECT_NE(bad_fit.out.find("bad timed-run options"), std::string::npos) << bad_fit.out;
}

// The committed reference meshes are exactly what the generator writes.
TEST(Cli, CommittedWorkpiecesMatchTheGenerator) {
  test::TempDir dir;
  for (const std::string wp : {"wp1", "wp2"}) {
    const auto r = test::Run(kSurfcap + " workpiece " + wp + " -o " + dir.File(wp + ".stl"));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(test::ReadFile(dir.File(wp + ".stl")), test::ReadFile(kSource + "/meshes/" + wp + ".stl"))
        << wp;
  }
  // A mesh named .ply would be an STL body no reader takes: refused, nothing written.
  const auto ply = test::Run(kSurfcap + " workpiece wp1 -o " + dir.File("wp1.ply"));
  EXPECT_EQ(ply.exit_code, 2);
  EXPECT_NE(ply.err.find("add --cloud"), std::string::npos) << ply.err;
  EXPECT_FALSE(test::Exists(dir.File("wp1.ply")));
}

// Bad input: one line on stderr naming the file and the problem, the documented exit code, no output.
TEST(Cli, BadInputsAndOptions) {
  test::TempDir dir;
  test::WriteFile(dir.File("empty.stl"), "");
  test::WriteFile(dir.File("noend.ply"), "ply\nformat ascii 1.0\nelement vertex 3\n");
  test::WriteFile(dir.File("bad.json"), "{\"surface\": {\"neighbors\": 32}}");
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp1 --open --spacing 10 -o " + dir.File("top.stl")).exit_code,
            0);
  struct Case {
    std::string args;
    int code;
    std::string message;
  };
  const std::string out = dir.File("out");
  const std::vector<Case> cases = {
      {"curvature " + dir.File("empty.stl") + " -o " + out, 3, dir.File("empty.stl") + ": file is empty"},
      {"analyze " + dir.File("noend.ply") + " -o " + out, 3, "no end_header"},
      {"curvature " + dir.File("missing.obj") + " -o " + out, 3, "cannot open"},
      {"analyze " + kSource + "/meshes/wp1.stl --config " + dir.File("bad.json") + " -o " + out, 4,
       "unknown key 'surface.neighbors'"},
      {"analyze " + kSource + "/meshes/wp1.stl --config " + dir.File("nothere.json") + " -o " + out, 4,
       "cannot open"},
      {"curvature " + kSource + "/meshes/wp1.stl --jet-degree 7 -o " + out, 2,
       "--jet-degree must be 2, 3 or 4"},
      {"curvature " + kSource + "/meshes/wp1.stl --neighbors 8 -o " + out, 2,
       "--neighbors (neighbours) must be at least 15 for a jet of degree 4 (--jet-degree)"},
      {"curvature " + kSource + "/meshes/wp1.stl --unit furlong -o " + out, 2,
       "--unit: expected mm, m or in, got 'furlong'"},
      {"curvature " + kSource + "/meshes/wp1.stl --bogus -o " + out, 2, "bogus"},
      {"analyze " + kSource + "/meshes/wp1.stl --branch sideways -o " + out, 2, "--branch"},
      {"curvature " + dir.File("top.stl") + " --approach 0,0,-1 --cone 10 -o " + out, 3,
       "no point faces the approach direction"},
      {"robot --model ur7 --joints 0,0,0,0,0,0", 2, "unknown robot model 'ur7'"},
      {"robot --joints 0,0,0", 2, "expected 6 comma-separated numbers"},
  };
  for (const Case& c : cases) {
    const auto r = test::Run(kSurfcap + " " + c.args + (c.args.rfind("robot", 0) == 0 ? "" : " -q"));
    EXPECT_EQ(r.exit_code, c.code) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << "\n" << r.err;
    EXPECT_EQ(test::CountEntries(out), 0) << c.args << ": something was written";
    if (c.code >= 3) {  // bad input or configuration: exactly one line, surfcap's
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.args << "\n" << r.err;
      EXPECT_EQ(r.err.rfind("surfcap: ", 0), 0u) << r.err;
    }
  }
  // The input is never overwritten.
  test::WriteFile(dir.File("wp_curvature.ply"), test::ReadFile(kSource + "/meshes/wp1.stl"));
  const auto r = test::Run(kSurfcap + " curvature " + dir.File("wp_curvature.ply") + " --name wp -o " +
                           dir.path() + " -q");
  EXPECT_NE(r.exit_code, 0);
}

TEST(Cli, RobotJsonInterface) {
  const auto r = test::Run(kSurfcap + " robot --model ur5 --joints 0.1,-1.2,1.3,-0.5,1.1,0.3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* key :
       {"\"tcp\"", "\"jacobian\"", "\"singular_values\"", "\"solutions\"", "\"branch\"", "\"status\""}) {
    EXPECT_NE(r.out.find(key), std::string::npos) << key;
  }
  // The TCP of the reference pose (computed independently, 9 digits), row-major: x at index 3.
  EXPECT_NE(r.out.find("-0.8503264"), std::string::npos) << r.out;
  // A surface point: WP2 at (30, -40) mm, the paper's placement, on the branch whose q is the one of
  // a reference computed independently of this code, which gives its J_C# there to 9 digits; the
  // surface goes in as the exact frame's k1, k2, d1 (geometry/surface/workpiece.h), printed to 17
  // digits: agreement to 1e-7 relative.
  const SurfaceFrame f = WorkpieceSurfaceFrame(Workpiece::kWp2, 0.03, -0.04);
  char surface[512];
  std::snprintf(surface, sizeof surface, " --k1 %.17g --k2 %.17g --d1 %.17g,%.17g,%.17g", f.k1_per_m,
                f.k2_per_m, f.d1.x(), f.d1.y(), f.d1.z());
  const auto s = test::Run(
      kSurfcap + " robot --point 0.03,-0.565,-0.066710484 --normal -0.333038544,-0.608520449,0.720269527" +
      surface + " --branch left-up-flip --json");
  ASSERT_EQ(s.exit_code, 0) << s.err;
  const JsonValue report = ParseJson(s.out);
  const JsonValue& q = Member(report, "q");
  const double q_reference[6] = {1.316423215592,  -0.663598431189, 0.892092775746,
                                 -1.047996034452, -1.400784043508, 2.945301714679};
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(q.array.at(i).number, q_reference[i], 1e-6) << "q" << i + 1;
  const JsonValue& point = Member(report, "surface_point");
  const JsonValue& jc = Member(point, "jc");
  const double jc_reference[3] = {-5.90358898, 2.16220046, -0.902966823};  // row 1 (joint 1), base x y z
  for (int j = 0; j < 3; ++j)
    EXPECT_NEAR(jc.array.at(j).number, jc_reference[j], 1e-7 * 6) << "J_C#(0, " << j << ")";
  const JsonValue& ellipse = Member(point, "ellipse");
  EXPECT_NEAR(Member(ellipse, "major_m_s").number, 0.07350194, 1e-8);
  EXPECT_NEAR(Member(ellipse, "minor_m_s").number, 0.04064468, 1e-8);
  EXPECT_NEAR(Member(Member(point, "capability"), "capability_m_s").number, 0.05707331, 1e-8);
}

// The paper's setup end to end on coarse WP1 and WP2 (2.5 mm): every ok point's q puts the TCP on the
// point with tool z = -n; J_C# agrees with J_C# from q and the exact surface; eq. 68 vectors end on
// the ellipses; 1 and 2 threads write identical files.
class AnalyzeWorkpiece : public ::testing::TestWithParam<std::string> {};

TEST_P(AnalyzeWorkpiece, EndToEndAgainstGroundTruth) {
  const std::string wp = GetParam();
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " workpiece " + wp + " --spacing 2.5 -o " + dir.File(wp + ".stl")).exit_code,
            0);
  const auto r1 =
      test::Run(kSurfcap + " analyze " + dir.File(wp + ".stl") + " -o " + dir.File("t1") + " --threads 1 -q");
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  const auto r2 =
      test::Run(kSurfcap + " analyze " + dir.File(wp + ".stl") + " -o " + dir.File("t2") + " --threads 2 -q");
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  for (const std::string suffix :
       {"_curvature.ply", "_gauss.ply", "_surface_ellipses.ply", "_velocity.ply", "_feed.ply",
        "_velocity_ellipses.ply", "_verification.ply", "_points.csv"}) {
    const std::string a = test::ReadFile(dir.File("t1/" + wp + suffix)),
                      b = test::ReadFile(dir.File("t2/" + wp + suffix));
    EXPECT_FALSE(a.empty()) << suffix;
    EXPECT_TRUE(a == b) << suffix << " differs between 1 and 2 threads";
  }
  const Table t = ReadCsv(dir.File("t1/" + wp + "_points.csv"));
  const RobotModel ur5 = BuiltInRobot("ur5");
  const Eigen::Vector3d part_in_base(0, -0.525, -0.097);
  const Workpiece w = ParseWorkpiece(wp);
  int ok = 0;
  double worst_jc = 0;
  std::vector<double> jc_errors;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    if (t.Str(i, "status") != "ok") continue;
    ++ok;
    Joints q;
    for (int j = 0; j < 6; ++j) q[j] = t.Num(i, "q" + std::to_string(j + 1));
    const Eigen::Isometry3d T = TcpPose(ur5, q);
    const Eigen::Vector3d p(t.Num(i, "px"), t.Num(i, "py"), t.Num(i, "pz")),
        n(t.Num(i, "nx"), t.Num(i, "ny"), t.Num(i, "nz"));
    ASSERT_LT((T.translation() - p).norm(), 1e-9) << i;
    ASSERT_LT((T.linear().col(2) + n).norm(), 1e-9) << i;
    const double x = t.Num(i, "part_x_m"), y = t.Num(i, "part_y_m");
    EXPECT_NEAR((p - part_in_base).x(), x, 1e-12);
    if (std::abs(x) > 0.11 || std::abs(y) > 0.11) continue;  // J_C# check on interior points only
    const SurfaceFrame exact = WorkpieceSurfaceFrame(w, x, y);
    const Matrix63d jc_exact = AugmentedInverseJacobian(GeometricJacobian(ur5, q), exact.S_v, exact.S_w);
    Matrix63d jc;
    for (int a = 0; a < 6; ++a) {
      for (int b = 0; b < 3; ++b) jc(a, b) = t.Num(i, "jc_" + std::to_string(a) + std::to_string(b));
    }
    jc_errors.push_back((jc - jc_exact).norm() / jc_exact.norm());
    worst_jc = std::max(worst_jc, jc_errors.back());
    // The paper's capability is the mean of the semi-axes 1/sigma_i.
    EXPECT_NEAR(t.Num(i, "capability"), 0.5 * (1 / t.Num(i, "sigma1") + 1 / t.Num(i, "sigma2")), 1e-12);
    // S_C's singular values are |k1| and |k2| (the surface ellipse axes, Fig. 7).
    Eigen::Matrix3d sc;
    for (int a = 0; a < 3; ++a) {
      for (int b = 0; b < 3; ++b)
        sc(a, b) = t.Num(i, "SC" + std::to_string(a) + std::to_string(b) + "_per_m");
    }
    const Eigen::Vector3d sv = Eigen::JacobiSVD<Eigen::Matrix3d>(sc).singularValues();
    const double k1 = std::abs(t.Num(i, "k1")), k2 = std::abs(t.Num(i, "k2"));
    EXPECT_NEAR(sv[0], std::max(k1, k2), 1e-9 * (1 + sv[0]));
    EXPECT_NEAR(sv[1], std::min(k1, k2), 1e-9 * (1 + sv[0]));
  }
  // J_C# from the fit against J_C# from the exact surface at the same q: the difference is the fit's
  // error in S_C and the normal. At 2.5 mm spacing (a neighbourhood of 3 rings, 7.5 mm, on WP2 where
  // |H| reaches 67 1/m) the fit's H is good to 3e-5 (median) and 6e-4 (95th percentile) of max |H|;
  // J_C#'s relative error follows the local relative error of S_C. Bounds: about twice the measured.
  std::sort(jc_errors.begin(), jc_errors.end());
  const double median = jc_errors[jc_errors.size() / 2], p95 = jc_errors[jc_errors.size() * 95 / 100];
  EXPECT_LT(median, wp == "wp1" ? 5e-5 : 1e-3);  // WP1 sits on the float32 noise floor of STL
  EXPECT_LT(p95, wp == "wp1" ? 2e-4 : 6e-3);
  EXPECT_GT(ok, 10000);
  // The paper's observations (Fig. 10), as numbers: capability falls where the surface turns fastest.
  std::vector<double> cap, kmax;
  size_t argmin = 0, argmax = 0;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    if (t.Str(i, "status") != "ok") continue;
    cap.push_back(t.Num(i, "capability"));
    kmax.push_back(std::max(std::abs(t.Num(i, "k1")), std::abs(t.Num(i, "k2"))));
    if (cap.size() == 1 || cap.back() < t.Num(argmin, "capability")) argmin = i;
    if (cap.size() == 1 || cap.back() > t.Num(argmax, "capability")) argmax = i;
  }
  double mc = 0, mk = 0;
  for (size_t i = 0; i < cap.size(); ++i) {
    mc += cap[i] / cap.size();
    mk += kmax[i] / cap.size();
  }
  double cov = 0, vc = 0, vk = 0;
  for (size_t i = 0; i < cap.size(); ++i) {
    cov += (cap[i] - mc) * (kmax[i] - mk);
    vc += (cap[i] - mc) * (cap[i] - mc);
    vk += (kmax[i] - mk) * (kmax[i] - mk);
  }
  const double correlation = cov / std::sqrt(vc * vk);
  std::printf(
      "%s: capability min %.4g at (%.0f, %.0f) mm, max %.4g at (%.0f, %.0f) mm, corr(capability, max|k|) "
      "%.3f\n",
      wp.c_str(), t.Num(argmin, "capability"), 1e3 * t.Num(argmin, "part_x_m"),
      1e3 * t.Num(argmin, "part_y_m"), t.Num(argmax, "capability"), 1e3 * t.Num(argmax, "part_x_m"),
      1e3 * t.Num(argmax, "part_y_m"), correlation);
  EXPECT_LT(correlation, wp == "wp1" ? -0.8 : -0.6);
  if (wp == "wp1") {
    // Lowest on the crest of the bump (0, 50) mm, highest on the far flat edge.
    EXPECT_LT(std::hypot(t.Num(argmin, "part_x_m"), t.Num(argmin, "part_y_m") - 0.05), 0.02);
    EXPECT_LT(t.Num(argmax, "part_y_m"), -0.1);
  }
  const JsonValue summary = ParseJson(test::ReadFile(dir.File("t1/" + wp + "_summary.json")));
  EXPECT_LT(Member(summary, "verification_worst_relative_misfit").number, 1e-12)
      << "eq. 68 vectors must end on the ellipses";
  std::printf(
      "%s: %d ok points; relative J_C# difference to the exact surface: median %.3g, p95 %.3g, max %.3g\n",
      wp.c_str(), ok, median, p95, worst_jc);
}

INSTANTIATE_TEST_SUITE_P(Paper, AnalyzeWorkpiece, ::testing::Values("wp1", "wp2"));

// Placement changes move the results the way they must.
TEST(Cli, PlacementOutOfReachAndRotation) {
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp1 --spacing 10 -o " + dir.File("wp1.stl")).exit_code, 0);
  const auto far = test::Run(kSurfcap + " analyze " + dir.File("wp1.stl") + " --bottom-centre 0,-3000,0 -o " +
                             dir.File("far") + " -q");
  ASSERT_EQ(far.exit_code, 0) << far.err;
  const JsonValue counts =
      Member(ParseJson(test::ReadFile(dir.File("far/wp1_summary.json"))), "status_counts");
  EXPECT_EQ(Member(counts, "ok").number, 0);
  EXPECT_EQ(Member(counts, "unreachable").number, 676);
  // The user hears how far the part is from the reach and what to change (UR5 + 284.5 mm tool reaches
  // about 1.29 m; the part lies ~3 m away).
  const std::string summary = test::ReadFile(dir.File("far/wp1_summary.json"));
  EXPECT_NE(summary.find("of the points are unreachable: the part lies 2."), std::string::npos) << summary;
  EXPECT_NE(summary.find("move the part at least 1."), std::string::npos) << summary;
  const auto base = test::Run(kSurfcap + " analyze " + dir.File("wp1.stl") + " -o " + dir.File("a") + " -q");
  const auto rotated = test::Run(kSurfcap + " analyze " + dir.File("wp1.stl") + " --rotation-rpy 0,0,30 -o " +
                                 dir.File("b") + " -q");
  ASSERT_EQ(base.exit_code, 0);
  ASSERT_EQ(rotated.exit_code, 0);
  EXPECT_EQ(test::ReadFile(dir.File("a/wp1_curvature.ply")), test::ReadFile(dir.File("b/wp1_curvature.ply")));
  EXPECT_NE(test::ReadFile(dir.File("a/wp1_velocity.ply")), test::ReadFile(dir.File("b/wp1_velocity.ply")));
}

}  // namespace
}  // namespace surfcap

namespace surfcap {
namespace {

// Ctrl-C in the middle of a run: exit code 130, no output and no temporary file left behind. The job
// pauses where every output exists as a temporary (SURFCAP_PAUSE_BEFORE_COMMIT) and says so; the
// signal comes then, whatever the machine's speed.
TEST(Cli, InterruptLeavesNothingBehind) {
  test::TempDir dir;
  const std::string out = dir.File("out"), ready = dir.File("ready");
  const auto r =
      test::Run("(SURFCAP_PAUSE_BEFORE_COMMIT=" + ready + " " + kSurfcap + " analyze " + kSource +
                "/meshes/wp2.stl -o " + out + " -q & pid=$!; for i in $(seq 1200); do [ -e " + ready +
                " ] && break; sleep 0.05; done; echo temporaries=$(ls -l /proc/$pid/fd | grep -c -F " + out +
                "/#); kill -INT $pid; wait $pid; echo rc=$?)");
  // 14 outputs, none committed: unnamed temporaries (O_TMPFILE) open in the process
  EXPECT_NE(r.out.find("temporaries=14"), std::string::npos) << r.out << r.err;
  EXPECT_NE(r.out.find("rc=130"), std::string::npos) << r.out << r.err;
  EXPECT_EQ(test::CountEntries(out), 0) << test::Run("ls -la " + out).out;
}

}  // namespace
}  // namespace surfcap

namespace surfcap {
namespace {

// An industrial arm end to end: the KR 6 R700 sixx built in and the same arm from a URDF give the same
// statuses and feeds at every point (to 1e-9 relative), every ok point's q puts the TCP on the point with
// the tool along -n (FK of the built-in model, 1e-9 m), the branch is named the OPW way, and the summary
// says the structure.
TEST(Cli, IndustrialArmBuiltInAndFromUrdf) {
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp1 --spacing 10 -o " + dir.File("wp1.stl")).exit_code, 0);
  test::WriteFile(dir.File("kr6.urdf"), test::Urdf(test::Kr6Joints()));
  const std::string common = " analyze " + dir.File("wp1.stl") + " --bottom-centre 450,0,0 -q -o ";
  const auto builtin = test::Run(kSurfcap + common + dir.File("a") + " --robot kr6_r700_sixx");
  ASSERT_EQ(builtin.exit_code, 0) << builtin.err;
  const auto urdf = test::Run(kSurfcap + common + dir.File("b") + " --robot-urdf " + dir.File("kr6.urdf"));
  ASSERT_EQ(urdf.exit_code, 0) << urdf.err;
  const JsonValue summary = ParseJson(test::ReadFile(dir.File("a/wp1_summary.json")));
  EXPECT_EQ(Member(Member(summary, "robot"), "structure").string, "opw");
  EXPECT_EQ(Member(Member(summary, "robot"), "branch").string.rfind("front-", 0), 0u);
  const Table a = ReadCsv(dir.File("a/wp1_points.csv")), b = ReadCsv(dir.File("b/wp1_points.csv"));
  ASSERT_EQ(a.rows.size(), b.rows.size());
  const RobotModel kr6 = BuiltInRobot("kr6_r700_sixx");
  int ok = 0;
  for (size_t i = 0; i < a.rows.size(); ++i) {
    ASSERT_EQ(a.Str(i, "status"), b.Str(i, "status")) << i;
    EXPECT_EQ(a.Str(i, "branch"), b.Str(i, "branch")) << i;
    if (a.Str(i, "status") != "ok") continue;
    ++ok;
    EXPECT_NEAR(a.Num(i, "feed_min"), b.Num(i, "feed_min"), 1e-9 * a.Num(i, "feed_min")) << i;
    Joints q;
    for (int j = 0; j < 6; ++j) q[j] = a.Num(i, "q" + std::to_string(j + 1));
    const Eigen::Isometry3d T = TcpPose(kr6, q);
    const Eigen::Vector3d p(a.Num(i, "px"), a.Num(i, "py"), a.Num(i, "pz"));
    const Eigen::Vector3d n(a.Num(i, "nx"), a.Num(i, "ny"), a.Num(i, "nz"));
    EXPECT_LT((T.translation() - p).norm(), 1e-9) << i;
    EXPECT_LT((T.linear().col(2) + n).norm(), 1e-9) << i;
    for (int j = 0; j < 6; ++j) {
      EXPECT_GE(q[j], kr6.lower_limit_rad[j]);
      EXPECT_LE(q[j], kr6.upper_limit_rad[j]);
    }
  }
  EXPECT_GT(ok, static_cast<int>(a.rows.size()) / 2);
  // A bad URDF: one line naming it, exit 4, nothing written.
  test::WriteFile(dir.File("bad.urdf"), "<robot name=\"x\"><link name=\"base_link\"/></robot>");
  const auto bad = test::Run(kSurfcap + common + dir.File("c") + " --robot-urdf " + dir.File("bad.urdf"));
  EXPECT_EQ(bad.exit_code, 4);
  EXPECT_NE(bad.err.find("bad.urdf: no link named 'tool0'"), std::string::npos) << bad.err;
  EXPECT_FALSE(test::Exists(dir.File("c/wp1_summary.json")));
}

}  // namespace
}  // namespace surfcap

namespace surfcap {
namespace {

// surfcap place: the optimum is no worse than the starting (paper's) placement, its configuration file
// re-run through analyze gives the same min feed to 1e-9 (relative), every candidate is in the CSV, the
// objective's picture is drawn, and bad bounds are refused before any work (exit 2).
TEST(Cli, PlaceFindsABetterPlacementAndWritesItsConfig) {
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp1 --spacing 10 -o " + dir.File("wp1.stl")).exit_code, 0);
  const auto place =
      test::Run(kSurfcap + " place " + dir.File("wp1.stl") +
                " --samples 48 --local-evaluations 25 --picture-cells 7 -q -o " + dir.File("p"));
  ASSERT_EQ(place.exit_code, 0) << place.err;
  // The objective over x-y: a picture with coloured (feasible) cells.
  const test::PngContent picture = test::InspectPng(test::ReadFile(dir.File("p/wp1_placement.png")));
  EXPECT_TRUE(picture.valid);
  EXPECT_GT(picture.colourful_share, 0.01);
  const JsonValue placed = ParseJson(test::ReadFile(dir.File("p/wp1_summary.json")));
  const double best = Member(Member(Member(placed, "robot_maps"), "feed_min_m_s"), "min").number;
  const auto paper =
      test::Run(kSurfcap + " analyze " + dir.File("wp1.stl") + " --no-png -q -o " + dir.File("a"));
  ASSERT_EQ(paper.exit_code, 0);
  const JsonValue analysed = ParseJson(test::ReadFile(dir.File("a/wp1_summary.json")));
  EXPECT_GE(best, Member(Member(Member(analysed, "robot_maps"), "feed_min_m_s"), "min").number);
  const auto rerun = test::Run(kSurfcap + " analyze " + dir.File("wp1.stl") + " --config " +
                               dir.File("p/wp1_placement.json") + " --no-png -q -o " + dir.File("r"));
  ASSERT_EQ(rerun.exit_code, 0) << rerun.err;
  const JsonValue again = ParseJson(test::ReadFile(dir.File("r/wp1_summary.json")));
  EXPECT_NEAR(Member(Member(Member(again, "robot_maps"), "feed_min_m_s"), "min").number, best, 1e-9 * best);
  const Table candidates = ReadCsv(dir.File("p/wp1_placement.csv"));
  EXPECT_GE(candidates.rows.size(), 49u);  // the starting placement, 48 Halton, the local stage
  EXPECT_NE(place.out.find("best placement"), std::string::npos) << place.out;
  for (const char* bad :
       {" --x 5,1", " --yaw -200,200", " --x nan", " --objective fastest", " --min-coverage 2"}) {
    const auto r = test::Run(kSurfcap + " place " + dir.File("wp1.stl") + bad + " -q -o " + dir.File("bad"));
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_FALSE(test::Exists(dir.File("bad/wp1_summary.json"))) << bad;
  }
}

}  // namespace
}  // namespace surfcap

namespace surfcap {
namespace {

// --roll best with a TCP 60 mm off the flange axis: every point's feed_min at least the fixed roll's,
// the summary's gain above 1, the chosen roll in the table; with the tool on the axis nothing changes.
TEST(Cli, BestToolRoll) {
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp1 --spacing 10 -o " + dir.File("wp1.stl")).exit_code, 0);
  test::WriteFile(dir.File("offset.json"), "{\"robot\": {\"tool_mm\": [60, 0, 250]}}");
  const auto r = test::Run(kSurfcap + " analyze " + dir.File("wp1.stl") + " --config " +
                           dir.File("offset.json") + " --roll best --no-png -q -o " + dir.File("b"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const JsonValue roll =
      Member(Member(ParseJson(test::ReadFile(dir.File("b/wp1_summary.json"))), "robot"), "tool_roll");
  EXPECT_GT(Member(roll, "median_gain").number, 1.0);
  EXPECT_GE(Member(Member(roll, "feed_min_at_best_roll_m_s"), "min").number,
            Member(Member(roll, "feed_min_at_fixed_roll_m_s"), "min").number);
  const Table t = ReadCsv(dir.File("b/wp1_points.csv"));
  int turned = 0;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    if (t.Str(i, "status") == "ok" && std::abs(t.Num(i, "tool_roll")) > 1e-6) ++turned;
  }
  EXPECT_GT(turned, 0);
  const auto axial = test::Run(kSurfcap + " analyze " + dir.File("wp1.stl") + " --roll best --no-png -q -o " +
                               dir.File("c"));
  ASSERT_EQ(axial.exit_code, 0);
  const JsonValue axial_roll =
      Member(Member(ParseJson(test::ReadFile(dir.File("c/wp1_summary.json"))), "robot"), "tool_roll");
  EXPECT_EQ(Member(axial_roll, "median_gain").number, 1.0);
  EXPECT_EQ(Member(axial_roll, "largest_neighbour_jump_deg").number, 0.0);
  EXPECT_EQ(
      test::Run(kSurfcap + " analyze " + dir.File("wp1.stl") + " --roll sideways -q -o " + dir.File("d"))
          .exit_code,
      2);
}

}  // namespace
}  // namespace surfcap

namespace surfcap {
namespace {

// surfcap path: a raster and a file path on WP1, their table's fixed columns and first principles
// (the limiting joint at its speed limit), the raster's best angle, a part out of reach (statuses and
// events, exit 0), and bad paths (exit 3 naming the line) and bad flags (exit 2).
TEST(Cli, PathRasterFileAndBadPaths) {
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " workpiece wp1 --spacing 5 -o " + dir.File("wp1.stl")).exit_code, 0);
  const std::string common = " --no-table -q --no-report";
  auto r = test::Run(kSurfcap + " path " + dir.File("wp1.stl") + " --raster 0 --step 20" + common + " -o " +
                     dir.File("r"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f :
       {"wp1_path.csv", "wp1_path.ply", "wp1_path_feed.png", "wp1_directions.ply", "wp1_path_summary.json"})
    EXPECT_TRUE(test::Exists(dir.File(std::string("r/") + f))) << f;
  EXPECT_TRUE(test::InspectPng(test::ReadFile(dir.File("r/wp1_path_feed.png"))).valid);
  const Table t = ReadCsv(dir.File("r/wp1_path.csv"));
  for (const char* c : {"index", "s_mm", "status", "px", "py", "pz", "tx", "ty", "tz", "q1", "q6", "branch",
                        "feed_limit_m_s", "feed_2norm_m_s", "limiting_joint", "qdot1", "qdot6"})
    EXPECT_TRUE(t.column.count(c)) << c;
  ASSERT_GT(t.rows.size(), 50u);
  for (size_t i = 0; i < t.rows.size(); ++i) {
    ASSERT_EQ(t.Str(i, "status"), "ok") << i;
    const int j = static_cast<int>(t.Num(i, "limiting_joint"));
    ASSERT_GE(j, 1);
    ASSERT_LE(j, 6);
    // No commanded feed: the joint rates are at the limit feed, the limiting joint at UR5's pi rad/s.
    EXPECT_NEAR(std::abs(t.Num(i, "qdot" + std::to_string(j))), M_PI, 1e-6) << i;
    EXPECT_GE(t.Num(i, "feed_limit_m_s"), t.Num(i, "feed_2norm_m_s") * (1 - 1e-9))
        << i;  // inf-norm <= 2-norm
  }
  JsonValue summary = ParseJson(test::ReadFile(dir.File("r/wp1_path_summary.json")));
  EXPECT_TRUE(Member(summary, "feasible").boolean);
  EXPECT_GT(Member(summary, "time_profile_s").number, 0);

  // A line across the part from its exact surface (part frame, mm), with a commanded feed per point.
  std::string path = "x,y,z,feed_mm_s\n";
  for (int i = 0; i <= 100; ++i) {
    const SurfaceFrame s = WorkpieceSurfaceFrame(Workpiece::kWp1, -0.1 + 0.002 * i, 0.01);
    path += std::to_string(s.position_m.x() * 1e3) + "," + std::to_string(s.position_m.y() * 1e3) + "," +
            std::to_string(s.position_m.z() * 1e3) + ",100\n";
  }
  test::WriteFile(dir.File("line.csv"), path);
  r = test::Run(kSurfcap + " path " + dir.File("wp1.stl") + " --path " + dir.File("line.csv") + common +
                " -o " + dir.File("f"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Table line = ReadCsv(dir.File("f/wp1_path.csv"));
  ASSERT_EQ(line.rows.size(), 101u);
  EXPECT_NEAR(line.Num(50, "commanded_feed_m_s"), 0.1, 1e-12);
  summary = ParseJson(test::ReadFile(dir.File("f/wp1_path_summary.json")));
  EXPECT_NEAR(Member(summary, "min_feed_m_s").number, 0.1, 1e-12);  // 100 mm/s is held everywhere
  EXPECT_NEAR(Member(summary, "time_profile_s").number, Member(summary, "length_mm").number / 100, 1e-6);

  // The best raster angle: 12 tried, the kept one the fastest.
  r = test::Run(kSurfcap + " path " + dir.File("wp1.stl") + " --raster best --step 25" + common +
                " --no-png -o " + dir.File("b"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  summary = ParseJson(test::ReadFile(dir.File("b/wp1_path_summary.json")));
  const JsonValue& angles = Member(summary, "raster_angles");
  ASSERT_EQ(angles.array.size(), 12u);
  for (const JsonValue& a : angles.array)
    EXPECT_GE(Member(a, "time_profile_s").number, Member(summary, "time_profile_s").number * (1 - 1e-12));

  // Out of reach: statuses and events, not an error.
  r = test::Run(kSurfcap + " path " + dir.File("wp1.stl") +
                " --raster 0 --step 20 --bottom-centre 0,-1300,-97" + common + " --no-png -o " +
                dir.File("far"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  summary = ParseJson(test::ReadFile(dir.File("far/wp1_path_summary.json")));
  EXPECT_FALSE(Member(summary, "feasible").boolean);
  EXPECT_LT(Member(summary, "ok_points").number, Member(summary, "points").number);
  EXPECT_FALSE(Member(summary, "events").array.empty());

  // Bad paths: exit 3 with the file and the line; bad flags: exit 2.
  const SurfaceFrame on = WorkpieceSurfaceFrame(Workpiece::kWp1, 0.0, 0.0);
  const Eigen::Vector3d off = on.position_m * 1e3 + 3 * on.normal;  // 3 mm along the normal
  test::WriteFile(dir.File("off.csv"), "x,y,z\n0,0," + std::to_string(on.position_m.z() * 1e3) + "\n" +
                                           std::to_string(off.x()) + "," + std::to_string(off.y()) + "," +
                                           std::to_string(off.z()) + "\n");
  r = test::Run(kSurfcap + " path " + dir.File("wp1.stl") + " --path " + dir.File("off.csv") + common +
                " -o " + dir.File("x"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("off.csv: line 3: the point is 3 mm off the surface"), std::string::npos) << r.err;
  EXPECT_FALSE(test::Exists(dir.File("x")));  // nothing written: the analysis outputs wait for the path
  test::WriteFile(dir.File("empty.csv"), "");
  r = test::Run(kSurfcap + " path " + dir.File("wp1.stl") + " --path " + dir.File("empty.csv") + common +
                " -o " + dir.File("x"));
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.err.find("empty.csv: empty"), std::string::npos) << r.err;
  EXPECT_FALSE(test::Exists(dir.File("x")));  // refused before any work: no output folder
  r = test::Run(kSurfcap + " path " + dir.File("wp1.stl") + " --path " + dir.File("line.csv") +
                " --raster 0" + common + " -o " + dir.File("x"));
  EXPECT_EQ(r.exit_code, 2);
  r = test::Run(kSurfcap + " path " + dir.File("wp1.stl") + " --raster sideways" + common + " -o " +
                dir.File("x"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--raster"), std::string::npos) << r.err;
}

// WP1 at 5 mm as a binary STL in `dir`, for the path tests.
std::string Wp1At5mm(const test::TempDir& dir) {
  const std::string stl = dir.File("wp1.stl");
  EXPECT_EQ(test::Run(kSurfcap + " workpiece wp1 --spacing 5 -o " + stl).exit_code, 0);
  return stl;
}

// A refusal: its exit code and message, and no output folder.
void ExpectRefused(const test::CommandResult& r, int code, const std::string& message,
                   const std::string& output) {
  EXPECT_EQ(r.exit_code, code) << r.err;
  EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
  EXPECT_FALSE(test::Exists(output)) << output;
}

// surfcap path --path FILE.nc / FILE.cls: a CAM raster across WP1 (its exact heights), G0 and RAPID
// moves between the lines: three timed runs and two links, F as the commanded feed; a point off the
// surface exits 3 naming its line, and nothing is written.
TEST(Cli, PathFromGcodeAndAptCl) {
  test::TempDir dir;
  const std::string stl = Wp1At5mm(dir);
  std::string gcode = "(raster)\nG21 G90 G17\n", apt = "UNITS/MM\nFEDRAT/MMPM,3000\n";
  double tilt_deg = 0;  // the largest angle between a tilted axis and its normal
  char line[128];
  for (int row = 0; row < 3; ++row) {
    for (int i = 0; i <= 30; ++i) {
      const double x = row % 2 ? 60 - 4 * i : -60 + 4 * i, y = -20 + 20 * row;
      const double z = WorkpieceSurfaceFrame(Workpiece::kWp1, x * 1e-3, y * 1e-3).position_m.z() * 1e3;
      std::snprintf(line, sizeof line, "%s X%.6f Y%.6f Z%.6f%s\n", i == 0 ? "G0" : "G1", x, y, z,
                    i == 1 ? " F3000" : "");
      gcode += line;
      // The tool axis i, j, k: the exact normal, turned 3 deg about y on the last line (a lead angle).
      const Eigen::Vector3d exact = WorkpieceSurfaceFrame(Workpiece::kWp1, x * 1e-3, y * 1e-3).normal;
      const Eigen::Vector3d n =
          Eigen::AngleAxisd(row == 2 ? 3 * M_PI / 180 : 0, Eigen::Vector3d::UnitY()) * exact;
      tilt_deg = std::max(tilt_deg, std::atan2(n.cross(exact).norm(), n.dot(exact)) * 180 / M_PI);
      std::snprintf(line, sizeof line, "%sGOTO/%.6f,%.6f,%.6f,%.9f,%.9f,%.9f\n", i == 0 ? "RAPID\n" : "", x,
                    y, z, n.x(), n.y(), n.z());
      apt += line;
    }
  }
  test::WriteFile(dir.File("raster.nc"), gcode);
  test::WriteFile(dir.File("raster.cls"), apt);
  double cycle[2] = {0, 0};
  int k = 0;
  for (const char* file : {"raster.nc", "raster.cls"}) {
    const std::string out = dir.File(std::string("out_") + file);
    const auto r = test::Run(kSurfcap + " path " + stl + " --path " + dir.File(file) +
                             " --joint-accel 10 --no-table -q --no-report --no-png -o " + out);
    ASSERT_EQ(r.exit_code, 0) << file << ": " << r.err;
    const JsonValue s = ParseJson(test::ReadFile(out + "/wp1_path_summary.json"));
    EXPECT_EQ(Member(s, "points").number, 93) << file;
    EXPECT_EQ(Member(s, "links").number, 2) << file;
    EXPECT_NEAR(Member(s, "min_feed_m_s").number, 0.05, 1e-12) << file;  // F3000 mm/min, held everywhere
    const JsonValue& timing = Member(s, "timing");
    EXPECT_EQ(Member(timing, "runs").number, 3) << file;
    cycle[k++] = Member(timing, "cycle_time_s").number;
    // The CL file's tool axes against the path's normals: up to 3 deg on the tilted line, the rest within
    // the path frame's own error (0.02 deg); G-code gives none.
    const bool has_axes = std::any_of(s.object.begin(), s.object.end(),
                                      [](const auto& member) { return member.first == "file_tool_axes"; });
    EXPECT_EQ(has_axes, k == 2) << file;
    if (k == 2) {
      const JsonValue& axes = Member(s, "file_tool_axes");
      EXPECT_EQ(Member(axes, "points").number, 93);
      EXPECT_LT(Member(axes, "deviation_from_normal_median_deg").number, 0.02);
      EXPECT_NEAR(Member(axes, "deviation_from_normal_max_deg").number, tilt_deg, 0.02);
    }
  }
  EXPECT_NEAR(cycle[0], cycle[1], 1e-9);  // the same path either way
  // --tool-axis file: the tool (forward kinematics of the path's joints) on the file's axes, the tilted
  // line's included, to the file's 9 decimals.
  {
    const std::string out = dir.File("out_axes");
    const auto r =
        test::Run(kSurfcap + " path " + stl + " --path " + dir.File("raster.cls") +
                  " --tool-axis file --joint-accel 10 --no-table -q --no-report --no-png -o " + out);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const JsonValue s = ParseJson(test::ReadFile(out + "/wp1_path_summary.json"));
    EXPECT_EQ(Member(s, "tool_axis").string.rfind("file", 0), 0u);
    const Table path = ReadCsv(out + "/wp1_path.csv");
    const RobotModel ur5 = BuiltInRobot("ur5");
    std::vector<Eigen::Vector3d> axes;  // the file's, in its order
    std::istringstream lines(test::ReadFile(dir.File("raster.cls")));
    for (std::string l; std::getline(lines, l);) {
      if (l.rfind("GOTO/", 0) != 0) continue;
      double v[6];
      ASSERT_EQ(std::sscanf(l.c_str(), "GOTO/%lf,%lf,%lf,%lf,%lf,%lf", v, v + 1, v + 2, v + 3, v + 4, v + 5),
                6);
      axes.emplace_back(v[3], v[4], v[5]);
    }
    ASSERT_EQ(axes.size(), path.rows.size());
    double worst = 0;
    for (size_t i = 0; i < path.rows.size(); ++i) {
      Joints q;
      for (int j = 0; j < 6; ++j) q[j] = path.Num(i, "q" + std::to_string(j + 1));
      const Eigen::Vector3d z = TcpPose(ur5, q).linear().col(2),
                            a = axes[i].normalized();  // base = part axes
      worst = std::max(worst, std::atan2(z.cross(-a).norm(), -z.dot(a)));
    }
    EXPECT_LT(worst, 1e-8);
    ExpectRefused(test::Run(kSurfcap + " path " + stl + " --path " + dir.File("raster.nc") +
                            " --tool-axis file --no-table -q --no-report -o " + dir.File("x")),
                  2, "--tool-axis file needs a path file with tool axes", dir.File("x"));
  }
  // A point 3 mm above the surface, on line 5 of the file (row 0, i = 2).
  std::string off = gcode;
  const size_t fifth = off.find("G1 X-52.000000");
  const size_t z_at = off.find(" Z", fifth) + 2, z_end = off.find_first_of(" \n", z_at);
  off.replace(z_at, z_end - z_at, std::to_string(std::stod(off.substr(z_at, z_end - z_at)) + 3));
  test::WriteFile(dir.File("off.nc"), off);
  const std::string refuse = " --no-table -q --no-report -o " + dir.File("x");
  ExpectRefused(test::Run(kSurfcap + " path " + stl + " --path " + dir.File("off.nc") + refuse), 3,
                "off.nc: line 5: the point is", dir.File("x"));
  test::WriteFile(dir.File("comp.nc"), "G0 X0 Y0 Z60\nG41 D1\nG1 X5 F100\n");
  ExpectRefused(test::Run(kSurfcap + " path " + stl + " --path " + dir.File("comp.nc") + refuse), 3,
                "comp.nc: line 2: cutter radius compensation", dir.File("x"));
}

// surfcap path --program ur,ros: both programs read back, against NAME_trajectory.csv (the same joints
// to the printed digits, the TCP by forward kinematics to 1e-3 mm, the duration to one period), the
// URScript's joint steps within 1.005x the limits by finite differences, the YAML's joint names the
// arm's; formats the arm does not take, or a program without acceleration limits, exit 2.
TEST(Cli, RobotProgramsReadBack) {
  test::TempDir dir;
  const std::string stl = Wp1At5mm(dir);
  const std::string common = " --raster 0 --step 40 --no-table -q --no-report --no-png";
  const auto r = test::Run(kSurfcap + " path " + stl + common + " --joint-accel 10 --program ur,ros -o " +
                           dir.File("p"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Table traj = ReadCsv(dir.File("p/wp1_trajectory.csv"));
  const std::string script = test::ReadFile(dir.File("p/wp1.script"));
  EXPECT_NE(script.find("# collisions: checked at " + std::to_string(traj.rows.size()) +
                        " samples against the part and its table"),
            std::string::npos);
  EXPECT_NE(script.find("tool radius 10.0 mm): none\n"), std::string::npos);
  EXPECT_NE(script.find("set_tcp(p[0, 0, 0.2845, 0, 0, 0])"), std::string::npos);
  std::vector<Joints> servo;
  for (size_t at = script.find("servoj(["); at != std::string::npos; at = script.find("servoj([", at + 1)) {
    Joints q;
    std::istringstream in(script.substr(at + 8, script.find(']', at) - at - 8));
    char comma;
    for (int j = 0; j < 6; ++j) in >> q[j] >> comma;
    servo.push_back(q);
  }
  ASSERT_EQ(servo.size(), traj.rows.size());
  const RobotModel ur5 = BuiltInRobot("ur5");
  double worst_q = 0, worst_p = 0, worst_speed = 0, worst_accel = 0;
  for (size_t i = 0; i < servo.size(); ++i) {
    for (int j = 0; j < 6; ++j)
      worst_q = std::max(worst_q, std::abs(servo[i][j] - traj.Num(i, "q" + std::to_string(j + 1))));
    const Eigen::Vector3d p = TcpPose(ur5, servo[i]).translation();
    worst_p = std::max(worst_p,
                       (p - Eigen::Vector3d(traj.Num(i, "px"), traj.Num(i, "py"), traj.Num(i, "pz"))).norm());
    if (i > 0 && i + 2 < servo.size()) {
      worst_speed =
          std::max(worst_speed, ((servo[i + 1] - servo[i - 1]) / 0.016).cwiseAbs().maxCoeff() / M_PI);
      worst_accel = std::max(
          worst_accel,
          ((servo[i + 1] - 2 * servo[i] + servo[i - 1]) / (0.008 * 0.008)).cwiseAbs().maxCoeff() / 10);
    }
  }
  EXPECT_LT(worst_q, 1e-8);
  EXPECT_LT(worst_p, 1e-6);
  EXPECT_LE(worst_speed, 1.005);
  EXPECT_LE(worst_accel, 1.005);
  const JsonValue summary = ParseJson(test::ReadFile(dir.File("p/wp1_path_summary.json")));
  const double cycle = Member(Member(summary, "timing"), "cycle_time_s").number;
  EXPECT_NEAR((servo.size() - 1) * 0.008, cycle, 0.008);
  const YAML::Node yaml = YAML::LoadFile(dir.File("p/wp1_trajectory.yaml"));
  ASSERT_EQ(yaml["joint_names"].size(), 6u);
  EXPECT_EQ(yaml["joint_names"][0].as<std::string>(), "shoulder_pan_joint");
  EXPECT_EQ(yaml["joint_names"][5].as<std::string>(), "wrist_3_joint");
  ASSERT_EQ(yaml["points"].size(), traj.rows.size());
  for (size_t i = 0; i < traj.rows.size(); i += 97) {
    const YAML::Node point = yaml["points"][i];
    const double t = point["time_from_start"]["sec"].as<double>() +
                     1e-9 * point["time_from_start"]["nanosec"].as<double>();
    EXPECT_NEAR(t, traj.Num(i, "t_s"), 1e-6) << i;
    for (int j = 0; j < 6; ++j) {
      EXPECT_NEAR(point["positions"][j].as<double>(), servo[i][j], 1e-12) << i;
      EXPECT_NEAR(point["velocities"][j].as<double>(), traj.Num(i, "qd" + std::to_string(j + 1)), 1e-6) << i;
    }
  }
  // Formats the arm does not take, and programs without acceleration limits: exit 2, nothing written.
  ExpectRefused(
      test::Run(kSurfcap + " path " + stl + common +
                " --robot kr6_r700_sixx --bottom-centre 450,0,0 --joint-accel 10 --program rapid -o " +
                dir.File("x")),
      2, "'rapid' is not a format kr6_r700_sixx takes: krl, ros", dir.File("x"));
  ExpectRefused(
      test::Run(kSurfcap + " path " + stl + common + " --joint-accel 10 --program krl -o " + dir.File("x")),
      2, "'krl' is not a format ur5 takes: ur, ros", dir.File("x"));
  ExpectRefused(test::Run(kSurfcap + " path " + stl + common + " --program ur -o " + dir.File("x")), 2,
                "--program needs the timed path", dir.File("x"));
}

// surfcap path with joint acceleration limits: the timing block, the trajectory against the limits by
// finite differences (the CSV as written, 8 ms), no NaN or inf in any file; without limits a warning
// and an untimed summary; bad limits exit 2.
TEST(Cli, TimedPathKeepsTheLimitsAndSaysWhenItIsNotTimed) {
  test::TempDir dir;
  Wp1At5mm(dir);
  const std::string common = " --raster 0 --step 40 --no-table -q --no-report";
  auto r =
      test::Run(kSurfcap + " path " + dir.File("wp1.stl") + common + " --joint-accel 10 -o " + dir.File("t"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(test::InspectPng(test::ReadFile(dir.File("t/wp1_path_time.png"))).valid);
  const JsonValue summary = ParseJson(test::ReadFile(dir.File("t/wp1_path_summary.json")));
  const JsonValue& timing = Member(summary, "timing");
  EXPECT_TRUE(Member(timing, "timed").boolean);
  const double cycle = Member(timing, "cycle_time_s").number;
  EXPECT_NEAR(cycle, Member(timing, "machining_time_s").number + Member(timing, "link_time_s").number, 1e-9);
  EXPECT_GT(Member(timing, "machining_time_s").number, Member(timing, "velocity_only_time_s").number);
  EXPECT_GT(Member(Member(timing, "links"), "count").number, 0);
  const Table traj = ReadCsv(dir.File("t/wp1_trajectory.csv"));
  for (const char* c : {"t_s", "s_mm", "segment", "q1", "qd6", "qdd3", "px", "feed_m_s", "active"})
    ASSERT_TRUE(traj.column.count(c)) << c;
  ASSERT_GT(traj.rows.size(), 100u);
  EXPECT_NEAR(traj.Num(traj.rows.size() - 1, "t_s"), cycle, 1e-5);
  double worst_speed = 0, worst_accel = 0;
  for (size_t i = 1; i + 2 < traj.rows.size(); ++i) {
    const double dt = traj.Num(i + 1, "t_s") - traj.Num(i, "t_s");
    ASSERT_NEAR(dt, 0.008, 1e-6) << i;
    for (int j = 1; j <= 6; ++j) {
      const std::string q = "q" + std::to_string(j);
      const double v = (traj.Num(i + 1, q) - traj.Num(i - 1, q)) / (2 * dt);
      const double a = (traj.Num(i + 1, q) - 2 * traj.Num(i, q) + traj.Num(i - 1, q)) / (dt * dt);
      worst_speed = std::max(worst_speed, std::abs(v) / M_PI);
      worst_accel = std::max(worst_accel, std::abs(a) / 10);
    }
  }
  EXPECT_LE(worst_speed, 1.005);
  EXPECT_LE(worst_accel, 1.005);
  const Table path = ReadCsv(dir.File("t/wp1_path.csv"));
  ASSERT_TRUE(path.column.count("t_s") && path.column.count("feed_timed_m_s"));
  for (size_t i = 1; i < path.rows.size(); ++i) EXPECT_GE(path.Num(i, "t_s"), path.Num(i - 1, "t_s")) << i;
  for (const char* f : {"wp1_trajectory.csv", "wp1_path.csv", "wp1_path_summary.json"}) {
    const std::string text = test::ReadFile(dir.File(std::string("t/") + f));
    EXPECT_EQ(text.find("nan"), std::string::npos) << f;
    EXPECT_EQ(text.find("inf"), std::string::npos) << f;
  }

  // The same limits from a ROS joint_limits.yaml: the same cycle; a bad file exits 4, nothing written.
  std::string yaml = "joint_limits:\n";
  for (const char* j : {"shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint",
                        "wrist_2_joint", "wrist_3_joint"})
    yaml += std::string("  ") + j + ":\n    has_acceleration_limits: true\n    max_acceleration: 10\n";
  test::WriteFile(dir.File("limits.yaml"), yaml);
  r = test::Run(kSurfcap + " path " + dir.File("wp1.stl") + common + " --no-png --joint-limits " +
                dir.File("limits.yaml") + " -o " + dir.File("y"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const JsonValue from_yaml =
      Member(ParseJson(test::ReadFile(dir.File("y/wp1_path_summary.json"))), "timing");
  EXPECT_EQ(Member(from_yaml, "cycle_time_s").number, cycle);
  test::WriteFile(dir.File("bad.yaml"), "joint_limits:\n  elbow_joint: {max_acceleration: 3}\n");
  ExpectRefused(test::Run(kSurfcap + " path " + dir.File("wp1.stl") + common + " --joint-limits " +
                          dir.File("bad.yaml") + " -o " + dir.File("x")),
                4, "bad.yaml: no entry for joint 'shoulder_pan_joint'", dir.File("x"));

  // The report opens with the path's times.
  r = test::Run(kSurfcap + " path " + dir.File("wp1.stl") +
                " --raster 0 --step 40 --no-table -q --no-png --joint-accel 10 -o " + dir.File("rep"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string report = test::ReadFile(dir.File("rep/wp1_report.html"));
  const size_t first_heading = report.find("<h2>");
  EXPECT_EQ(report.compare(first_heading, 14, "<h2>The path: "), 0) << report.substr(first_heading, 80);
  EXPECT_LT(report.find("cycle time"), report.find("Input and its checks"));

  // No acceleration limits: a warning, the velocity-only time, no trajectory.
  r = test::Run(kSurfcap + " path " + dir.File("wp1.stl") +
                " --raster 0 --step 40 --no-table --no-report --no-png -o " + dir.File("u"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("no joint acceleration limits"), std::string::npos) << r.err;
  const JsonValue untimed = Member(ParseJson(test::ReadFile(dir.File("u/wp1_path_summary.json"))), "timing");
  EXPECT_FALSE(Member(untimed, "timed").boolean);
  EXPECT_NE(Member(untimed, "why").string.find("--joint-accel"), std::string::npos);
  EXPECT_FALSE(test::Exists(dir.File("u/wp1_trajectory.csv")));

  for (const char* bad : {" --joint-accel 1,2", " --joint-accel 0", " --joint-accel 10 --clearance 0",
                          " --joint-accel 10 --period -1"}) {
    r = test::Run(kSurfcap + " path " + dir.File("wp1.stl") + common + bad + " -o " + dir.File("x"));
    EXPECT_EQ(r.exit_code, 2) << bad << ": " << r.err;
    EXPECT_FALSE(test::Exists(dir.File("x"))) << bad;
  }
}

}  // namespace
}  // namespace surfcap

namespace surfcap {
namespace {

// surfcap curvature-error on surfcap's own curvature map of meshes/wp2.stl: the README's accuracy
// (median 1.1e-5 of max|H|); with the sign turned the error is of order 1; bad inputs exit 2 or 3.
TEST(Cli, CurvatureErrorMeasuresAMapAgainstTheWorkpiece) {
  test::TempDir dir;
  ASSERT_EQ(test::Run(kSurfcap + " curvature " + kSource +
                      "/meshes/wp2.stl --no-table --no-png --no-report -q -o " + dir.path())
                .exit_code,
            0);
  const std::string map = dir.File("wp2_curvature.ply");
  auto median = [](const std::string& out) {
    const size_t at = out.find("median ");
    return at == std::string::npos ? -1.0 : std::stod(out.substr(at + 7));
  };
  const auto r = test::Run(kSurfcap + " curvature-error " + map + " --reference wp2");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("(0 without a value)"), std::string::npos) << r.out;
  EXPECT_EQ(r.err, "");  // no warning: most vertices are on the top
  EXPECT_GT(median(r.out), 1e-7) << r.out;
  EXPECT_LT(median(r.out), 3e-5) << r.out;
  const auto flipped =
      test::Run(kSurfcap + " curvature-error " + map + " --reference wp2 --quality-scale -1");
  EXPECT_GT(median(flipped.out), 0.05) << flipped.out;
  const auto wrong = test::Run(kSurfcap + " curvature-error " + map + " --reference wp1");  // not WP1's top
  EXPECT_EQ(wrong.exit_code, 3) << wrong.out;
  EXPECT_NE(wrong.err.find("no vertex with a value lies on the interior of wp1's top"), std::string::npos)
      << wrong.err;
  const auto metres = test::Run(kSurfcap + " curvature-error " + map + " --reference wp2 --unit m");
  EXPECT_EQ(metres.exit_code, 3) << metres.out;
  test::WriteFile(
      dir.File("no_quality.ply"),
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty float z\n"
      "end_header\n0 0 0\n");
  for (const auto& [args, code] :
       std::vector<std::pair<std::string, int>>{{kSource + "/meshes/wp2.stl --reference wp2", 3},
                                                {dir.File("no_quality.ply") + " --reference wp2", 3},
                                                {map + " --reference wp3", 2},
                                                {map + " --reference wp2 --margin 200", 2},
                                                {map + " --reference wp2 --quality-scale 0", 2}}) {
    const auto bad = test::Run(kSurfcap + " curvature-error " + args);
    EXPECT_EQ(bad.exit_code, code) << args << ": " << bad.err;
    EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
  }
}

}  // namespace
}  // namespace surfcap

namespace surfcap {
namespace {

// A CAD system's default-resolution export of a torus (R 20, r 10 mm, 16 segments per turn both
// ways: chords of 22.5 deg), written as OpenCASCADE's ASCII STL writes it ("%e"): surfcap recognises
// the torus and every vertex takes its exact curvature (within 1e-5 of 1/r: the 7 digits); with
// --primitives off the jet and the one-ring check are several % off or flag the vertices.
TEST(Cli, CoarseTorusExportIsRecognised) {
  test::TempDir dir;
  const int n = 16;
  const double big_r = 20, r = 10;  // mm
  auto at = [&](int i, int j) {     // the seams' vertices written once (as a CAD system welds them)
    const double u = 2 * M_PI * (i % n) / n, v = 2 * M_PI * (j % n) / n;
    return Eigen::Vector3d((big_r + r * std::cos(v)) * std::cos(u), (big_r + r * std::cos(v)) * std::sin(u),
                           r * std::sin(v));
  };
  std::string stl = "solid torus\n";
  char line[200];
  auto facet = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
    const Eigen::Vector3d nf = (b - a).cross(c - a).normalized();
    std::snprintf(line, sizeof line, " facet normal %e %e %e\n  outer loop\n", nf.x(), nf.y(), nf.z());
    stl += line;
    for (const Eigen::Vector3d* p : {&a, &b, &c}) {
      std::snprintf(line, sizeof line, "   vertex %e %e %e\n", p->x(), p->y(), p->z());
      stl += line;
    }
    stl += "  endloop\n endfacet\n";
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      facet(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      facet(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  }
  test::WriteFile(dir.File("torus.stl"), stl + "endsolid torus\n");
  for (const std::string mode : {"on", "off"}) {
    const auto run = test::Run(kSurfcap + " curvature " + dir.File("torus.stl") +
                               " --select all --unit mm -o " + dir.File(mode) + " --primitives " + mode);
    ASSERT_EQ(run.exit_code, 0) << run.err;
    const JsonValue summary = ParseJson(test::ReadFile(dir.File(mode + "/torus_summary.json")));
    const JsonValue& primitives = Member(Member(summary, "surface_options"), "primitives");
    const Table t = ReadCsv(dir.File(mode + "/torus_points.csv"));
    int exact = 0;
    for (size_t row = 0; row < t.rows.size(); ++row) {
      if (t.Str(row, "surface_status") != "ok") continue;
      const Eigen::Vector3d p(t.Num(row, "part_x_m"), t.Num(row, "part_y_m"), t.Num(row, "part_z_m"));
      const double rho = std::hypot(p.x(), p.y()), cos_v = (rho - 0.02) / 0.01;  // the tube's angle
      const double h_exact = 0.5 * (-1 / 0.01 - cos_v / rho);
      exact += std::abs(t.Num(row, "H") - h_exact) <= 1e-5 * 100;
    }
    if (mode == "on") {
      EXPECT_EQ(Member(primitives, "found").number, 1);
      EXPECT_EQ(Member(primitives, "points").number, n * n);
      EXPECT_EQ(exact, n * n);
      EXPECT_NE(run.out.find("256 ok points take the exact values of 1 recognised primitives"),
                std::string::npos)
          << run.out;
    } else {
      EXPECT_FALSE(Member(primitives, "recognise").boolean);
      EXPECT_LT(exact, n * n / 2);
    }
  }
}

}  // namespace
}  // namespace surfcap
