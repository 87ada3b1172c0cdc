// surfcap: how fast can a robot move its tool along a workpiece surface, keeping it normal?
//
// One program with subcommands; each Run* function parses its options, calls the libraries and
// reports. No algorithm lives here.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <sstream>

#include "geometry/workpiece.h"
#include "kinematics/inverse_kinematics.h"
#include "pipeline/analysis_job.h"
#include "pipeline/benchmark.h"
#include "pipeline/config.h"
#include "pipeline/errors.h"
#include "pipeline/file_io.h"
#include "pipeline/huge_pages.h"
#include "pipeline/robot_report.h"
#include "pipeline/stl_writer.h"

namespace surfcap {
namespace {

std::vector<double> ParseList(const std::string& text, size_t count, const std::string& what) {
  std::vector<double> v;
  std::string s = text;
  for (char& c : s) {
    if (c == ',') c = ' ';
  }
  std::istringstream in(s);
  double x;
  while (in >> x) v.push_back(x);
  if (!in.eof() || v.size() != count) {
    throw SurfcapError(kExitUsage, what + ": expected " + std::to_string(count) +
                                       " comma-separated numbers, got '" + text + "'");
  }
  for (double d : v) {
    if (!std::isfinite(d)) throw SurfcapError(kExitUsage, what + ": values must be finite");
  }
  return v;
}

Eigen::Vector3d ParseVector(const std::string& text, const std::string& what) {
  const std::vector<double> v = ParseList(text, 3, what);
  return {v[0], v[1], v[2]};
}

// Options shared by `curvature` and `analyze`. Numeric options write into the job directly (CLI11
// assigns only what is given, so a configuration file applied before parsing is overridden by flags);
// the preset is applied by a callback that runs before the options declared after it.
struct SurfaceFlags {
  std::string unit, select, approach, viewpoint;
  double radius = 0, glyph_spacing = 0;
  bool no_table = false, no_png = false;
};

void AddSurfaceFlags(CLI::App* app, JobOptions& job, SurfaceFlags& f) {
  app->add_option("INPUT", job.input,
                  "Workpiece: mesh (.stl .ply .obj .off) or point cloud (.pcd .ply .xyz)");
  app->add_option("-o,--output", job.output_dir, "Output folder (created if needed)")->capture_default_str();
  app->add_option("--name", job.name, "Prefix of the output files (default: the input's name)");
  app->add_option("--unit", f.unit, "Length unit of the input: mm (default), m or in");
  app->add_option_function<std::string>(
      "--preset",
      [&job](const std::string& p) {
        try {
          ApplyPreset(p, job.surface);
        } catch (const std::invalid_argument& e) {
          throw CLI::ValidationError("--preset", e.what());
        }
      },
      "cad (default): jet degree 4 on mesh rings of >= 32 points, for exact CAD tessellations; "
      "scan: jet degree 2 on every point within 20 median spacings (up to 128), for noisy scans");
  app->add_option("--jet-degree", job.surface.jet_degree, "Degree d of the fitted jet, 2..4 (default 4)");
  app->add_option_function<std::string>(
      "--fitter",
      [&job](const std::string& f) {
        if (f == "cgal")
          job.surface.fitter = JetFitter::kFixedQr;
        else if (f == "cgal-default")
          job.surface.fitter = JetFitter::kCgalDefault;
        else if (f == "native")
          job.surface.fitter = JetFitter::kNative;
        else
          throw CLI::ValidationError("--fitter", "expected cgal, cgal-default or native");
      },
      "cgal (default): CGAL's Monge_via_jet_fitting on fixed-size QR traits; cgal-default: with CGAL's own "
      "SVD "
      "traits (slow, the reference); native: surfcap's fixed-size re-implementation (same results to ~1e-13, "
      "faster)");
  app->add_option("--neighbors", job.surface.neighbours,
                  "k: at least k points per fit: mesh rings or k nearest (default 32)");
  app->add_option("--radius", f.radius,
                  "Use every point within this radius (input unit) instead of k neighbours");
  app->add_option("--max-radius-points", job.surface.max_radius_points,
                  "A radius neighbourhood is subsampled evenly to this many");
  app->add_option("--select", f.select,
                  "cone (default): points whose normal is within --cone of --approach; all: every point");
  app->add_option("--cone", job.surface.cone_half_angle_deg,
                  "Half-angle of the approach cone, degrees (default 75)");
  app->add_option("--approach", f.approach,
                  "Approach direction x,y,z in the part frame: the side the tool comes from (default 0,0,1)");
  app->add_option("--viewpoint", f.viewpoint,
                  "Clouds without normals: orient normals towards this point x,y,z (input unit)");
  app->add_option("--sharp-edge", job.surface.sharp_edge_angle_deg,
                  "Mesh neighbourhoods never cross edges sharper than this, degrees (default 30)");
  app->add_option("--max-condition", job.surface.max_condition,
                  "Fits with a larger condition number are ill-conditioned (default 1e12)");
  app->add_option("--glyph-spacing", f.glyph_spacing,
                  "Distance between ellipse glyphs, input unit (default: 1/20 of the part)");
  app->add_option(
      "--surface-scale", job.glyphs.surface_scale,
      "Surface ellipse size, metres per 1/m of curvature (default: automatic; the paper: 0.00075)");
  app->add_flag("--no-table", f.no_table, "Do not write NAME_points.csv");
  app->add_flag("--no-png", f.no_png, "Do not write the PNG top views");
  app->add_option("--threads", job.surface.threads,
                  "Worker threads (default 0: all cores); results do not depend on it");
  app->add_flag("-q,--quiet", job.quiet, "No progress on stderr");
}

void ApplySurfaceFlags(JobOptions& job, const SurfaceFlags& f, CLI::App* app) {
  if (job.input.empty() && !(app->get_option_no_throw("--print-config") && app->count("--print-config"))) {
    throw SurfcapError(
        kExitUsage, app->get_name() + ": INPUT is required (run 'surfcap " + app->get_name() + " --help')");
  }
  if (app->count("--unit")) job.unit = ParseLengthUnit(f.unit);
  const double m = MetresPerUnit(job.unit);
  if (app->count("--jet-degree") && app->count("--neighbors") == 0) {
    job.surface.neighbours = std::max(job.surface.neighbours, JetCoefficientCount(job.surface.jet_degree));
  }
  if (app->count("--neighbors"))
    job.surface.max_neighbours = std::max(job.surface.max_neighbours, 3 * job.surface.neighbours);
  if (app->count("--radius")) job.surface.radius_m = f.radius * m;
  if (app->count("--select")) {
    if (f.select != "all" && f.select != "cone")
      throw SurfcapError(kExitUsage, "--select: expected cone or all, got '" + f.select + "'");
    job.surface.selection = f.select == "all" ? Selection::kAll : Selection::kApproachCone;
  }
  if (app->count("--approach")) {
    job.surface.approach = ParseVector(f.approach, "--approach");
    if (!(job.surface.approach.norm() > 0)) throw SurfcapError(kExitUsage, "--approach must not be zero");
  }
  if (app->count("--viewpoint")) {
    job.surface.use_viewpoint = true;
    job.surface.viewpoint_m = ParseVector(f.viewpoint, "--viewpoint") * m;
  }
  if (app->count("--glyph-spacing")) job.glyphs.spacing_m = f.glyph_spacing * m;
  if (f.no_table) job.write_table = false;
  if (f.no_png) job.write_png = false;
}

// Robot options of `analyze` (all in the base frame; lengths in mm as robot people give them).
struct RobotFlags {
  std::string model, bottom_centre, translation, rpy, branch, roll_reference;
  double tool_mm = 0;
  bool print_config = false;
  std::string config;
};

void AddRobotFlags(CLI::App* app, JobOptions& job, RobotFlags& f) {
  app->add_option("--config", f.config,
                  "JSON configuration file (see tools/example-config.json); flags override it");
  app->add_flag("--print-config", f.print_config,
                "Print the effective configuration as JSON (a valid --config file) and exit");
  app->add_option("--robot", f.model,
                  "Built-in robot: ur3 ur5 ur10 ur3e ur5e ur10e (default ur5; a DH table goes in --config)");
  app->add_option("--tool-mm", f.tool_mm,
                  "TCP offset along flange z, mm (default 284.5, the paper's hammer-peening tool)");
  app->add_option(
      "--bottom-centre", f.bottom_centre,
      "Place the centre of the part's bottom face at x,y,z mm in the base frame (default 0,-525,-97)");
  app->add_option("--translation", f.translation,
                  "Place the part origin at x,y,z mm in the base frame (instead of --bottom-centre)");
  app->add_option(
      "--rotation-rpy", f.rpy,
      "Part orientation in the base frame: roll,pitch,yaw degrees about fixed x, y, z (default 0,0,0)");
  app->add_option(
      "--branch", f.branch,
      "IK branch: most_reached (default: one branch for the whole surface, the one reaching most points), "
      "best_per_point, or a branch such as left-up-noflip");
  app->add_option("--roll-reference", f.roll_reference,
                  "Tool x = projection of this base-frame direction onto the tangent plane (default 1,0,0)");
  app->add_option("--singular-threshold", job.robot.point.singular_threshold,
                  "Points where sigma_min(J) is below this are 'singular' (default 0.01)");
  app->add_option("--velocity-scale", job.glyphs.velocity_scale,
                  "Velocity ellipse size, metres per (m/s per rad/s) (default: automatic; the paper: 0.05)");
}

void ApplyRobotFlags(JobOptions& job, const RobotFlags& f, CLI::App* app) {
  if (app->count("--robot")) {
    const Eigen::Isometry3d tool = job.robot.robot.flange_from_tcp;
    try {
      job.robot.robot = BuiltInRobot(f.model);
    } catch (const std::invalid_argument& e) {
      throw SurfcapError(kExitUsage, std::string("--robot: ") + e.what());
    }
    job.robot.robot.flange_from_tcp = tool;
  }
  if (app->count("--tool-mm")) {
    if (!std::isfinite(f.tool_mm)) throw SurfcapError(kExitUsage, "--tool-mm must be finite");
    job.robot.robot.flange_from_tcp = Eigen::Isometry3d(Eigen::Translation3d(0, 0, f.tool_mm * 1e-3));
  }
  if (app->count("--bottom-centre") && app->count("--translation")) {
    throw SurfcapError(kExitUsage, "give --bottom-centre or --translation, not both");
  }
  Eigen::Matrix3d R = job.robot.place_by_bottom_centre ? job.robot.base_from_part_rotation
                                                       : Eigen::Matrix3d(job.robot.base_from_part.linear());
  if (app->count("--rotation-rpy")) {
    const Eigen::Vector3d rpy = ParseVector(f.rpy, "--rotation-rpy") * (M_PI / 180);
    R = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
            .toRotationMatrix();
  }
  if (app->count("--bottom-centre")) {
    job.robot.place_by_bottom_centre = true;
    job.robot.bottom_centre_in_base_m = ParseVector(f.bottom_centre, "--bottom-centre") * 1e-3;
  }
  if (app->count("--translation")) {
    job.robot.place_by_bottom_centre = false;
    job.robot.base_from_part.translation() = ParseVector(f.translation, "--translation") * 1e-3;
  }
  job.robot.base_from_part_rotation = R;
  job.robot.base_from_part.linear() = R;
  if (app->count("--branch")) {
    if (f.branch == "most_reached") {
      job.robot.branch_policy = RobotJobOptions::BranchPolicy::kMostReached;
    } else if (f.branch == "best_per_point") {
      job.robot.branch_policy = RobotJobOptions::BranchPolicy::kBestPerPoint;
    } else if (ParseBranch(f.branch) >= 0) {
      job.robot.branch_policy = RobotJobOptions::BranchPolicy::kNamed;
      job.robot.named_branch = ParseBranch(f.branch);
    } else {
      throw SurfcapError(
          kExitUsage,
          "--branch: expected most_reached, best_per_point or a branch like left-up-noflip, got '" +
              f.branch + "'");
    }
  }
  if (app->count("--roll-reference")) {
    job.robot.point.roll_reference_in_base = ParseVector(f.roll_reference, "--roll-reference");
  }
}

// The value of --config, found before parsing so that the flags can override the file.
std::string FindConfigArgument(int argc, char** argv) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::string(argv[i]) == "--config") return argv[i + 1];
    if (std::string(argv[i]).rfind("--config=", 0) == 0) return std::string(argv[i]).substr(9);
  }
  if (argc > 1 && std::string(argv[argc - 1]).rfind("--config=", 0) == 0)
    return std::string(argv[argc - 1]).substr(9);
  return "";
}

void PrintResult(const JobResult& r, bool quiet) {
  for (const std::string& w : r.warnings) std::fprintf(stderr, "surfcap: warning: %s\n", w.c_str());
  (void)quiet;
  std::printf("%d points: ", r.points);
  bool first = true;
  auto show = [&](const char* name, int count) {
    if (count == 0) return;
    std::printf("%s%d %s", first ? "" : ", ", count, name);
    first = false;
  };
  if (r.point_counts[0] + r.point_counts[1] + r.point_counts[2] + r.point_counts[3] + r.point_counts[4] +
          r.point_counts[5] >
      0) {
    for (int s = 0; s < kPointStatusCount; ++s)
      show(PointStatusName(static_cast<PointStatus>(s)), r.point_counts[s]);
  } else {
    for (int s = 0; s < kSurfaceStatusCount; ++s)
      show(SurfaceStatusName(static_cast<SurfaceStatus>(s)), r.surface_counts[s]);
  }
  std::printf(" (%.2f s)\nwrote:\n", r.seconds_total);
  for (const std::string& f : r.files) std::printf("  %s\n", f.c_str());
}

std::string CommandLine(int argc, char** argv) {
  std::string s;
  for (int i = 0; i < argc; ++i) s += std::string(i ? " " : "") + argv[i];
  return s;
}

}  // namespace
}  // namespace surfcap

int main(int argc, char** argv) {
  using namespace surfcap;
  RestartWithHugePagesIfUseful(argc, argv);  // before any allocation that matters (pipeline/huge_pages.h)
  KeepFreedMemoryForReuse();
  InstallInterruptCleanup();
  CLI::App app{
      "surfcap: at every point of a workpiece surface, how fast can a robot move its tool along the surface\n"
      "while keeping it normal? (Hace, Mathematics 2024, 12(2), 257: surface-constrained manipulability)\n\n"
      "Exit codes: 0 ok, 1 internal error, 2 bad command line, 3 bad input file, 4 bad configuration,\n"
      "5 output not written, 130 interrupted.",
      "surfcap"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("surfcap ") + SURFCAP_VERSION_STRING);

  // surfcap curvature
  JobOptions curvature_job;
  SurfaceFlags curvature_flags;
  CLI::App* curvature = app.add_subcommand(
      "curvature",
      "Phase A: fit every point with CGAL's jet fitting; write the mesh coloured by mean curvature,\n"
      "the surface velocity ellipses, a per-point table and a summary");
  AddSurfaceFlags(curvature, curvature_job, curvature_flags);

  // surfcap analyze
  JobOptions analyze_job = DefaultAnalyzeJob();
  SurfaceFlags analyze_flags;
  RobotFlags robot_flags;
  CLI::App* analyze = app.add_subcommand(
      "analyze",
      "The main job: Phase A, then at every point the robot's surface-constrained kinematics (IK, J_C#,\n"
      "velocity ellipse, capability, feed under the joint speed limits); with no options the paper's\n"
      "setup: UR5, 284.5 mm tool, the part's bottom-face centre at (0, -525, -97) mm");
  AddSurfaceFlags(analyze, analyze_job, analyze_flags);
  AddRobotFlags(analyze, analyze_job, robot_flags);

  // surfcap workpiece
  std::string wp_name, wp_output;
  double wp_spacing_mm = 2;
  bool wp_open = false;
  CLI::App* workpiece = app.add_subcommand(
      "workpiece", "Write the reference workpiece WP1 or WP2 (DESIGN.md) as a binary STL in mm");
  workpiece->add_option("WORKPIECE", wp_name, "wp1 (monotone curvature) or wp2 (vivid curvature)")
      ->required();
  workpiece->add_option("--spacing", wp_spacing_mm, "Grid spacing of the top surface, mm")
      ->capture_default_str();
  workpiece->add_option("-o,--output", wp_output, "Output .stl file")->required();
  workpiece->add_flag("--open", wp_open, "Only the top surface (default: a closed solid block)");

  // surfcap robot
  std::string robot_model = "ur5", robot_joints, robot_pose, robot_point, robot_normal, robot_d1 = "1,0,0",
              robot_branch;
  double robot_tool_mm = kDefaultToolLength_m * 1e3, robot_k1 = 0, robot_k2 = 0;
  bool robot_json = false, robot_list = false;
  CLI::App* robot = app.add_subcommand(
      "robot",
      "Inspect one pose of a robot: TCP pose, J, its singular values, every IK solution; with --point\n"
      "also J_C#, the velocity ellipse and the capability figures at a surface point (base frame, SI)");
  robot->add_option("--model", robot_model, "Built-in model: ur3 ur5 ur10 ur3e ur5e ur10e")
      ->capture_default_str();
  robot->add_flag("--list", robot_list, "List the built-in models and their DH tables");
  robot->add_option("--joints", robot_joints, "q1,...,q6 in radians");
  robot->add_option("--pose", robot_pose,
                    "TCP pose as x,y,z,rx,ry,rz (m; rotation vector in rad, base frame)");
  robot->add_option("--tool-mm", robot_tool_mm, "TCP offset along flange z, mm")->capture_default_str();
  robot->add_option("--point", robot_point, "Surface point x,y,z (m, base frame)");
  robot->add_option("--normal", robot_normal, "Outward surface normal at --point");
  robot->add_option("--k1", robot_k1,
                    "Principal curvature along d1, 1/m (positive where the surface curves towards n)");
  robot->add_option("--k2", robot_k2, "Principal curvature along d2 = n x d1, 1/m");
  robot->add_option("--d1", robot_d1, "Principal direction of k1 (projected onto the tangent plane)")
      ->capture_default_str();
  robot->add_option("--branch", robot_branch,
                    "IK branch at --point, e.g. left-up-noflip (default: the best)");
  robot->add_flag("--json", robot_json, "Print one JSON object");

  // surfcap bench
  BenchOptions bench_options;
  std::string bench_sizes = "10000,100000,1000000", bench_table = "none";
  int bench_threads = -1;
  bool bench_no_baseline = false;
  CLI::App* bench = app.add_subcommand(
      "bench",
      "Time the pipeline per stage on WP2 at about 1e4, 1e5 and 1e6 vertices, for 1 and all threads, "
      "against\n"
      "the same pipeline on CGAL's default jet-fit traits (the baseline), and compare their results");
  bench->add_option("--sizes", bench_sizes, "Approximate vertex counts, comma-separated")
      ->capture_default_str();
  bench->add_option("--jet-degree", bench_options.jet_degree, "Jet degree d")->capture_default_str();
  bench->add_option("--neighbors", bench_options.neighbours, "k")->capture_default_str();
  bench->add_option("--threads", bench_threads, "Only this thread count (default: 1 and all cores)");
  bench->add_option("--table", bench_table, "none or csv: write the per-point table in the timed runs")
      ->capture_default_str();
  bench->add_flag("--no-baseline", bench_no_baseline, "Skip the baseline runs");
  bool bench_no_native = false;
  bench->add_flag("--no-native", bench_no_native, "Skip the native-fitter runs");
  bench->add_option("--repeat", bench_options.repeat,
                    "Rounds of every configuration (interleaved); the fastest run of each is reported")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  bench->add_option("--json", bench_options.json_path, "Also write the figures as JSON to this file");
  bench->add_flag("-q,--quiet", bench_options.quiet, "No progress on stderr");
  // One timed run, in a process of its own: how the bench starts each one (not for users, hidden).
  std::string bench_run_input, bench_run_output;
  int bench_run_fit = 0;
  bench->add_option("--run-one", bench_run_input)->group("");
  bench->add_option("--run-output", bench_run_output)->group("");
  bench->add_option("--run-fit", bench_run_fit)->group("");

  try {
    if (argc > 1 && std::string(argv[1]) == "analyze") {
      const std::string config = FindConfigArgument(argc, argv);
      if (!config.empty()) ApplyConfigFile(config, analyze_job);
    }
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      const int rc = app.exit(e);
      return rc == 0 ? kExitOk : kExitUsage;
    }
    if (false) {
    } else if (bench->parsed()) {
      bench_options.sizes.clear();
      for (double s :
           ParseList(bench_sizes, std::count(bench_sizes.begin(), bench_sizes.end(), ',') + 1, "--sizes")) {
        if (!(s >= 9 && s <= 1e8)) throw SurfcapError(kExitUsage, "--sizes: each between 9 and 1e8");
        bench_options.sizes.push_back(static_cast<long>(s));
      }
      if (bench_threads >= 0) bench_options.threads = {bench_threads};
      if (bench_table != "none" && bench_table != "csv")
        throw SurfcapError(kExitUsage, "--table: none or csv");
      bench_options.table = bench_table == "csv";
      bench_options.baseline = !bench_no_baseline;
      bench_options.native = !bench_no_native;
      if (!bench_run_input.empty()) {
        const std::string line = RunBenchmarkJob(bench_options, bench_run_input, bench_run_output, bench_run_fit);
        std::fputs(line.c_str(), stdout);
        return line.rfind("error", 0) == 0 ? kExitInternal : kExitOk;
      }
      std::fputs(RunBenchmark(bench_options).c_str(), stdout);
    } else if (analyze->parsed()) {
      ApplySurfaceFlags(analyze_job, analyze_flags, analyze);
      ApplyRobotFlags(analyze_job, robot_flags, analyze);
      if (robot_flags.print_config) {
        std::fputs(ConfigJson(analyze_job).c_str(), stdout);
        return kExitOk;
      }
      analyze_job.command_line = CommandLine(argc, argv);
      const JobResult r = RunJob(analyze_job);
      PrintResult(r, analyze_job.quiet);
    } else if (curvature->parsed()) {
      ApplySurfaceFlags(curvature_job, curvature_flags, curvature);
      curvature_job.command_line = CommandLine(argc, argv);
      const JobResult r = RunJob(curvature_job);
      PrintResult(r, curvature_job.quiet);
    } else if (workpiece->parsed()) {
      Workpiece w;
      try {
        w = ParseWorkpiece(wp_name);
      } catch (const std::invalid_argument& e) {
        throw SurfcapError(kExitUsage, e.what());
      }
      WorkpieceMeshOptions options;
      options.spacing_m = wp_spacing_mm * 1e-3;
      options.closed = !wp_open;
      try {
        options.Check();
      } catch (const std::invalid_argument& e) {
        throw SurfcapError(kExitUsage, std::string("--spacing: ") + e.what());
      }
      const SurfaceSamples mesh = MakeWorkpieceMesh(w, options);
      const std::string header =
          "surfcap " + WorkpieceName(w) + " spacing " + std::to_string(wp_spacing_mm) + " mm";
      AtomicWriteFile(wp_output, EncodeBinaryStl(mesh, 1e-3, header));
      std::printf("wrote %s: %s, %d vertices, %zu triangles, top grid %d x %d\n", wp_output.c_str(),
                  WorkpieceName(w).c_str(), mesh.VertexCount(), mesh.faces.size(),
                  WorkpieceGridSide(options.spacing_m), WorkpieceGridSide(options.spacing_m));
    } else if (robot->parsed()) {
      if (robot_list) {
        for (const std::string& name : BuiltInRobotNames()) {
          const RobotModel m = BuiltInRobot(name);
          std::printf("%-6s d1 %.5f a2 %.5f a3 %.5f d4 %.5f d5 %.5f d6 %.5f (m); max speed", name.c_str(),
                      m.d_m[0], m.a_m[1], m.a_m[2], m.d_m[3], m.d_m[4], m.d_m[5]);
          for (double s : m.max_speed_rad_s) std::printf(" %.0f", s * 180 / M_PI);
          std::printf(" deg/s\n");
        }
        return kExitOk;
      }
      RobotQuery query;
      try {
        query.robot = BuiltInRobot(robot_model);
      } catch (const std::invalid_argument& e) {
        throw SurfcapError(kExitUsage, std::string("--model: ") + e.what());
      }
      if (!std::isfinite(robot_tool_mm)) throw SurfcapError(kExitUsage, "--tool-mm must be finite");
      query.robot.flange_from_tcp = Eigen::Isometry3d(Eigen::Translation3d(0, 0, robot_tool_mm * 1e-3));
      const int given = !robot_joints.empty() + !robot_pose.empty() + !robot_point.empty();
      if (given != 1) throw SurfcapError(kExitUsage, "give exactly one of --joints, --pose or --point");
      if (!robot_joints.empty()) {
        const std::vector<double> q = ParseList(robot_joints, 6, "--joints");
        query.joints = Joints(q.data());
      } else if (!robot_pose.empty()) {
        const std::vector<double> p = ParseList(robot_pose, 6, "--pose");
        const Eigen::Vector3d rv(p[3], p[4], p[5]);
        Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
        if (rv.norm() > 0) T.linear() = Eigen::AngleAxisd(rv.norm(), rv.normalized()).toRotationMatrix();
        T.translation() << p[0], p[1], p[2];
        query.base_from_tcp = T;
      } else {
        if (robot_normal.empty())
          throw SurfcapError(kExitUsage, "--point needs --normal (and --k1, --k2, --d1)");
        RobotQuery::Surface s;
        s.position_m = ParseVector(robot_point, "--point");
        s.normal = ParseVector(robot_normal, "--normal");
        if (!(s.normal.norm() > 0)) throw SurfcapError(kExitUsage, "--normal must not be zero");
        s.d1 = ParseVector(robot_d1, "--d1");
        s.k1_per_m = robot_k1;
        s.k2_per_m = robot_k2;
        query.surface = s;
        if (!robot_branch.empty()) {
          query.branch = ParseBranch(robot_branch);
          if (query.branch < 0)
            throw SurfcapError(kExitUsage,
                               "--branch: unknown branch '" + robot_branch + "' (e.g. left-up-noflip)");
        }
      }
      try {
        std::fputs(RobotReport(query, robot_json).c_str(), stdout);
      } catch (const std::invalid_argument& e) {
        throw SurfcapError(kExitUsage, e.what());
      }
    }
    return kExitOk;
  } catch (const SurfcapError& e) {
    std::fflush(stdout);
    std::fprintf(stderr, "surfcap: %s\n", e.what());
    return e.code();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "surfcap: internal error: %s\n", e.what());
    return kExitInternal;
  }
}
