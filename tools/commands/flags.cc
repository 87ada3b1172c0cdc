#include "tools/commands/flags.h"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>

#include "pipeline/io/errors.h"
#include "pipeline/io/load_urdf.h"
#include "pipeline/job/config.h"
#include "pipeline/job/job_stages.h"
#include "pipeline/parallel/mpi_tasks.h"

namespace surfcap::commands {

std::vector<double> ParseList(const std::string& text, size_t count, const std::string& what) {
  std::vector<double> v;
  std::string s = text;
  std::replace(s.begin(), s.end(), ',', ' ');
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

std::string BuiltInRobotList() {
  std::string list;
  for (const std::string& name : BuiltInRobotNames()) list += (list.empty() ? "" : " ") + name;
  return list;
}

Eigen::Vector3d ParseVector(const std::string& text, const std::string& what) {
  const std::vector<double> v = ParseList(text, 3, what);
  return {v[0], v[1], v[2]};
}

namespace {

// How a CAD model becomes points, and which of its faces are analysed.
void AddCadFlags(CLI::App* app, JobOptions& job, SurfaceFlags& f) {
  app->add_option("--deflection", job.cad.deflection_mm,
                  "CAD input: chord tolerance of the tessellation, mm (default 0.015, or 4e-5 of the "
                  "part's bounding-box diagonal where larger: 0.04 mm for a 1 m part; the summary "
                  "gives the one used). The values at the points are exact whatever it is");
  app->add_option("--angular-deflection", job.cad.angular_deflection_deg,
                  "CAD input: largest angle between neighbouring facets, degrees (default 28.6 = 0.5 rad)");
  app->add_option("--faces", f.faces,
                  "CAD input: analyse only these faces, e.g. 3,7,12 (surfcap faces INPUT lists them)");
  app->add_option("--spacing", job.cad.spacing_mm,
                  "CAD input: instead of the tessellator, an even grid in each face's (u, v), about this far "
                  "apart on the surface, mm (default 0: the tessellator)");
  app->add_option(
      "--curvature", f.curvature,
      "CAD input: exact (default: the CAD surface's own normal and curvatures at every point) or jet "
      "(the jet fit on the tessellation, as for a mesh)");
}

// How the job runs: threads, tiles, progress.
void AddRunFlags(CLI::App* app, JobOptions& job) {
  app->add_option("--threads", job.surface.threads,
                  "Worker threads (default 0: all cores); results do not depend on it");
  app->add_option("--tile-points", job.tile_points,
                  "Point clouds: analyse in tiles of about this many points, each with a halo of the\n"
                  "points around it (default 0: the whole cloud at once). Every output is the same, bit\n"
                  "for bit; the search structures are one tile's at a time. The summary's \"tiles\" says\n"
                  "how many points the halos added. Meshes are analysed whole")
      ->check(CLI::NonNegativeNumber);
  app->add_option(
         "--memory", job.memory_gb,
         "Keep the peak memory under this many GB (10^9 bytes) where the job can: the whole\n"
         "run if it fits, else a point cloud in the largest tiles that do (not with --tile-points).\n"
         "Today a cloud's records stay whole (about 345 B a point for curvature, 650 for\n"
         "analyze), so a cap below that is warned and the run goes on. The summary's \"tiles\"\n"
         "gives the estimate and the measured peak. Default 0: no cap")
      ->check(CLI::NonNegativeNumber);
  app->add_flag("-q,--quiet", job.quiet, "No progress on stderr");
}

}  // namespace

void AddSurfaceFlags(CLI::App* app, JobOptions& job, SurfaceFlags& f) {
  app->add_option(
      "INPUT", job.input,
      "Workpiece: CAD model (.step .stp .iges .igs .brep), mesh (.stl .ply .obj .off) or point cloud "
      "(.pcd .ply .xyz)");
  app->add_option("-o,--output", job.output_dir, "Output folder (created if needed)")->capture_default_str();
  app->add_option("--name", job.name, "Prefix of the output files (default: the input's name)");
  app->add_option("--unit", f.unit,
                  "Length unit of a mesh or cloud: mm (default), m or in (CAD files carry their own)");
  AddCadFlags(app, job, f);
  app->add_option_function<std::string>(
      "--preset",
      [&job](const std::string& p) {
        try {
          job.surface = WithPreset(ParseSurfacePreset(p), job.surface);
        } catch (const std::invalid_argument& e) {
          throw CLI::ValidationError("--preset", e.what());
        }
      },
      "cad (default): jet degree 4 on mesh rings of >= 32 points, grown where the data allow (--scale), for "
      "exact CAD tessellations; "
      "scan: jet degree 2 on every point within 20 median spacings (up to 128), for noisy scans");
  app->add_option("--jet-degree", job.surface.jet_degree, "Degree d of the fitted jet, 2..4 (default 4)");
  app->add_option_function<std::string>(
      "--fitter",
      [&job](const std::string& name) {
        try {
          job.surface.fitter = ParseJetFitter(name);
        } catch (const std::invalid_argument& e) {
          throw CLI::ValidationError("--fitter", e.what());
        }
      },
      "cgal (default): CGAL's Monge_via_jet_fitting on fixed-size QR traits; cgal-default: with CGAL's own "
      "SVD "
      "traits (slow, the reference); native: surfcap's fixed-size re-implementation (same results to ~1e-13, "
      "faster). Under --scale auto the shared fits on grown patches always use the native solver, "
      "which keeps the jet's polynomial");
  app->add_option_function<std::string>(
      "--scale",
      [&job](const std::string& name) {
        if (name != "auto" && name != "fixed")
          throw CLI::ValidationError("--scale", "expected auto or fixed");
        job.surface.select_scale = name == "auto";
      },
      "auto (default): each region's patch grows from the rings (or k nearest) while fits on larger\n"
      "patches agree within their noise, by up to 8x in radius (fine meshes: float32 rounding weighs\n"
      "less on a larger patch), and nearby points share one fit of it; the summary's\n"
      "surface_options.neighbourhood.scale_selection says what was chosen. fixed: the rings or k\n"
      "nearest alone, one fit per point. --radius always fixes the patch");
  app->add_option_function<std::string>(
      "--primitives",
      [&job](const std::string& name) {
        if (name != "on" && name != "off") throw CLI::ValidationError("--primitives", "expected on or off");
        job.surface.recognise_primitives = name == "on";
      },
      "on (default): on a mesh whose facets are coarse for its curvature (a CAD export), the planes,\n"
      "spheres, cylinders, cones and tori its vertices lie on (to 4 roundings of the coordinates) are\n"
      "recognised and their vertices take the primitive's exact values where the jet is the worse; the\n"
      "summary's surface_options.primitives counts them. off: the jet and the one-ring check alone");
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
  app->add_option(
      "--approach", f.approach,
      "Approach direction x,y,z in the part frame: the side the tool comes from (default 0,0,1);\n"
      "auto: the mean outward normal of the part's largest smooth sheet (for a part standing\n"
      "upright or on its side; the summary's surface_options.approach says what was found)");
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
  app->add_flag("--no-png,--no-pictures", f.no_png,
                "Do not write the map pictures (NAME_curvature, NAME_gauss, NAME_velocity, NAME_feed)");
  app->add_option("--plot-format", f.plot_format,
                  "Format of the map pictures: png (default), svg or pdf (vector axes and text; the\n"
                  "rendered part inside stays a raster)");
  app->add_flag("--no-report", f.no_report,
                "Do not write NAME_report.html (the self-contained page with the figures and pictures)");
  AddRunFlags(app, job);
}

namespace {

// A range check's message names the configuration key (options' Check()); on the command line the
// user set a flag: "--neighbors (neighbours) must be at least 15 for a jet of degree 4 (--jet-degree)".
std::string WithFlagNames(std::string message) {
  static const std::pair<const char*, const char*> kFlagOfKey[] = {
      {"max_neighbours", "--neighbors"},
      {"neighbours", "--neighbors"},
      {"jet_degree", "--jet-degree"},
      {"max_radius_points", "--max-radius-points"},
      {"radius", "--radius"},
      {"cone half-angle", "--cone"},
      {"sharp-edge angle", "--sharp-edge"},
      {"max_condition", "--max-condition"},
      {"threads", "--threads"},
      {"viewpoint", "--viewpoint"}};
  for (const auto& [key, flag] : kFlagOfKey) {
    if (message.rfind(key, 0) == 0) {
      std::string spelled = key;  // the key as a flag would spell it
      std::replace(spelled.begin(), spelled.end(), '_', '-');
      const std::string named = "--" + spelled == flag ? "" : std::string(" (") + key + ")";
      message = flag + named + message.substr(std::string(key).size());
      break;
    }
  }
  const std::string degree = "a jet of degree ";
  const size_t at = message.find(degree);
  if (at != std::string::npos) {
    const size_t end = std::min(message.size(), message.find_first_not_of("0123456789", at + degree.size()));
    message.insert(end, " (--jet-degree)");
  }
  return message;
}

}  // namespace

void ApplySurfaceFlags(JobOptions& job, const SurfaceFlags& f, CLI::App* app) {
  if (job.input.empty() && !(app->get_option_no_throw("--print-config") && app->count("--print-config"))) {
    throw SurfcapError(
        kExitUsage, app->get_name() + ": INPUT is required (run 'surfcap " + app->get_name() + " --help')");
  }
  if (app->count("--unit") && IsCadFileName(job.input)) {
    throw SurfcapError(kExitUsage,
                       "--unit: " + job.input +
                           " is a CAD file, which carries its own length unit (OpenCASCADE reads it in mm)");
  }
  if (app->count("--unit")) job.unit = ParseFlag("--unit", f.unit, ParseLengthUnit);
  if (app->count("--faces")) {
    const size_t count = std::count(f.faces.begin(), f.faces.end(), ',') + 1;
    for (double x : ParseList(f.faces, count, "--faces")) {
      if (x != std::floor(x) || x < 0)
        throw SurfcapError(kExitUsage, "--faces: face indices are integers >= 0");
      job.surface.cad_faces.push_back(static_cast<int>(x));
    }
  }
  if (app->count("--curvature"))
    job.surface.curvature = ParseFlag("--curvature", f.curvature, ParseCurvatureSource);
  if (app->count("--deflection") || app->count("--angular-deflection") || app->count("--spacing")) {
    try {
      job.cad.Check();
    } catch (const std::invalid_argument& e) {
      throw SurfcapError(kExitUsage,
                         std::string("--deflection / --angular-deflection / --spacing: ") + e.what());
    }
  }
  const double m = MetresPerUnit(job.unit);
  if (app->count("--jet-degree") && app->count("--neighbors") == 0) {
    job.surface.neighbours = std::max(job.surface.neighbours, JetCoefficientCount(job.surface.jet_degree));
  }
  if (app->count("--neighbors"))
    job.surface.max_neighbours = std::max(job.surface.max_neighbours, 3 * job.surface.neighbours);
  if (app->count("--radius")) job.surface.radius_m = f.radius * m;
  if (app->count("--select")) job.surface.selection = ParseFlag("--select", f.select, ParseSelection);
  if (app->count("--approach") && f.approach == "auto") {
    job.approach_auto = true;
  } else if (app->count("--approach")) {
    job.approach_auto = false;
    job.surface.approach = ParseVector(f.approach, "--approach (auto, or x,y,z)");
    if (!(job.surface.approach.norm() > 0)) throw SurfcapError(kExitUsage, "--approach must not be zero");
  }
  if (app->count("--viewpoint")) {
    job.surface.use_viewpoint = true;
    job.surface.viewpoint_m = ParseVector(f.viewpoint, "--viewpoint") * m;
  }
  if (app->count("--glyph-spacing")) job.glyphs.spacing_m = f.glyph_spacing * m;
  if (f.no_table) job.write_table = false;
  if (f.no_png) job.write_png = false;
  if (f.no_report) job.write_report = false;
  if (app->count("--plot-format"))
    job.plot_format = ParseFlag("--plot-format", f.plot_format, ParsePlotFormat);
  try {
    CheckJobOptions(job);  // a configuration file was checked when read: what fails now is a flag's
  } catch (const SurfcapError& e) {
    throw SurfcapError(kExitUsage, WithFlagNames(e.what()));
  }
}

void PrintResult(const JobResult& r) {
  for (const std::string& w : r.warnings) std::fprintf(stderr, "surfcap: warning: %s\n", w.c_str());
  std::printf("%d points: ", r.points);
  bool first = true;
  auto show = [&](const char* name, int count) {
    if (count == 0) return;
    std::printf("%s%d %s", first ? "" : ", ", count, name);
    first = false;
  };
  int robot_points = 0;
  for (int count : r.point_counts) robot_points += count;
  if (robot_points > 0) {
    for (int s = 0; s < kPointStatusCount; ++s)
      show(PointStatusName(static_cast<PointStatus>(s)), r.point_counts[s]);
  } else {
    for (int s = 0; s < kSurfaceStatusCount; ++s)
      show(SurfaceStatusName(static_cast<SurfaceStatus>(s)), r.surface_counts[s]);
  }
  std::printf(" (%.2f s)\n", r.seconds_total);
  if (r.primitive_points > 0) {
    std::printf(
        "%d ok points take the exact values of %d recognised primitives (planes, spheres, cylinders, "
        "cones, tori; --primitives)\n",
        r.primitive_points, r.primitives);
  }
  if (r.approach_auto)
    std::printf("approach (auto): %.3f,%.3f,%.3f\n", r.approach.x(), r.approach.y(), r.approach.z());
  std::printf("wrote:\n");
  for (const std::string& f : r.files) std::printf("  %s\n", f.c_str());
}

int RunJobOnRanks(const char* command, JobOptions job) {
  const MpiSession mpi;
  const MpiWorld& world = mpi.world();
  job.share = mpi.Share();
  job.write_outputs = world.rank == 0;
  if (world.rank > 0) job.quiet = true;
  // Ranks on one machine share its cores (unless --threads says otherwise). The limit is TBB's, not the
  // job's option, which the summary records as given: the files do not depend on it.
  int threads = job.surface.threads > 0 ? job.surface.threads : tbb::info::default_concurrency();
  std::optional<tbb::global_control> share_cores;
  if (world.active && job.surface.threads == 0) {
    threads = std::max(1, threads / world.local_size);
    share_cores.emplace(tbb::global_control::max_allowed_parallelism, threads);
  }
  if (world.size > 1 && !job.quiet)
    std::fprintf(stderr, "surfcap %s: %d MPI processes (%d on this machine), %d thread(s) each\n", command,
                 world.size, world.local_size, threads);
  try {
    const JobResult result = RunJob(job);
    if (world.rank == 0) PrintResult(result);
  } catch (const SurfcapError& e) {
    if (!world.active) throw;
    // Every rank meets the same error (same input and options); rank 0 says it.
    if (world.rank == 0) std::fprintf(stderr, "surfcap: %s\n", e.what());
    return e.code();
  }
  return kExitOk;
}

// Robot options (all in the base frame; lengths in mm as robot people give them).

void AddRobotFlags(CLI::App* app, JobOptions& job, RobotFlags& f) {
  app->add_option("--config", f.config,
                  "JSON configuration file (see tools/example-config.json); flags override it");
  app->add_flag("--print-config", f.print_config,
                "Print the effective configuration as JSON (a valid --config file) and exit");
  app->add_option(
      "--robot", f.model,
      "Built-in robot: " + BuiltInRobotList() +
          " (default ur5; `surfcap robot --list` shows their tables; a DH or OPW table goes in --config)");
  app->add_option(
      "--robot-urdf", f.urdf,
      "Any 6-axis arm from its URDF (a ROS-Industrial support package's, expanded from xacro): the "
      "chain --base -> --tip; OPW closed-form IK where the chain has that geometry, numerical IK otherwise");
  app->add_option("--base", f.base_link, "URDF link of the robot's base frame")->capture_default_str();
  app->add_option("--tip", f.tip_link,
                  "URDF link of the flange (z out of the flange face; the tool goes along it)")
      ->capture_default_str();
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
      "best_per_point, or a branch such as left-up-noflip (UR arms) or front-up-noflip (OPW arms: shoulder "
      "front/back, "
      "elbow up/down, wrist noflip/flip)");
  app->add_option(
      "--roll", f.roll,
      "Tool roll about its axis from the roll reference, degrees (default 0), or best: at each point "
      "the roll that maximises feed_min (a sweep in 15 deg steps, refined); the table's tool_roll "
      "column and the summary's robot.tool_roll say what was chosen and gained");
  app->add_option("--roll-reference", f.roll_reference,
                  "Tool x = projection of this base-frame direction onto the tangent plane (default 1,0,0)");
  app->add_option("--singular-threshold", job.robot.point.singular_threshold,
                  "Points where sigma_min(J) is below this are 'singular' (default 0.01)");
  app->add_option("--velocity-scale", job.glyphs.velocity_scale,
                  "Velocity ellipse size, metres per (m/s per rad/s) (default: automatic; the paper: 0.05)");
}

void ApplyPlacementFlags(JobOptions& job, const RobotFlags& f, CLI::App* app) {
  if (app->count("--bottom-centre") && app->count("--translation")) {
    throw SurfcapError(kExitUsage, "give --bottom-centre or --translation, not both");
  }
  PartPlacement& placement = job.robot.placement;
  const Eigen::Matrix3d R = app->count("--rotation-rpy")
                                ? RotationFromRpyDeg(ParseVector(f.rpy, "--rotation-rpy"))
                                : PlacementRotation(placement);
  if (app->count("--bottom-centre")) {
    placement = BottomCentrePlacement{ParseVector(f.bottom_centre, "--bottom-centre") / 1000.0, R};
  } else if (app->count("--translation")) {
    OriginPlacement origin;
    origin.base_from_part.linear() = R;
    origin.base_from_part.translation() = ParseVector(f.translation, "--translation") / 1000.0;
    placement = origin;
  } else {
    placement = WithRotation(placement, R);
  }
}

void ApplyRobotFlags(JobOptions& job, const RobotFlags& f, CLI::App* app) {
  if (app->count("--robot") && app->count("--robot-urdf"))
    throw SurfcapError(kExitUsage, "give --robot or --robot-urdf, not both");
  if ((app->count("--base") || app->count("--tip")) && !app->count("--robot-urdf"))
    throw SurfcapError(kExitUsage, "--base and --tip go with --robot-urdf");
  const Eigen::Isometry3d tool = job.robot.robot.flange_from_tcp;
  if (app->count("--robot")) {
    job.robot.robot = ParseFlag("--robot", f.model, BuiltInRobot);
    job.robot.urdf = {};
  }
  if (app->count("--robot-urdf")) {
    const UrdfArm arm = WarnAboutToolAxis(LoadUrdfArm(f.urdf, f.base_link, f.tip_link));
    job.robot.robot = arm.robot;
    job.robot.urdf = {std::filesystem::absolute(f.urdf).lexically_normal().string(), f.base_link, f.tip_link,
                      arm.collision.radii_m, arm.collision.note};
  }
  job.robot.robot.flange_from_tcp = tool;
  if (app->count("--tool-mm")) {
    if (!std::isfinite(f.tool_mm)) throw SurfcapError(kExitUsage, "--tool-mm must be finite");
    job.robot.robot.flange_from_tcp = Eigen::Isometry3d(Eigen::Translation3d(0, 0, f.tool_mm / 1000.0));
  }
  ApplyPlacementFlags(job, f, app);
  if (app->count("--branch")) job.robot.branch = ParseFlag("--branch", f.branch, ParseBranchSetting);
  if (app->count("--roll")) {
    if (f.roll == "best") {
      job.robot.best_roll = true;
    } else {
      job.robot.best_roll = false;
      std::vector<double> deg;
      try {
        deg = ParseList(f.roll, 1, "--roll");
      } catch (const SurfcapError&) {
        throw SurfcapError(kExitUsage, "--roll: expected degrees or best, got '" + f.roll + "'");
      }
      job.robot.point.tool_roll_rad = deg[0] * M_PI / 180;
    }
  }
  if (app->count("--roll-reference")) {
    job.robot.point.roll_reference_in_base = ParseVector(f.roll_reference, "--roll-reference");
  }
}

// The value of --config, found before parsing so that the flags can override the file.
std::string FindConfigArgument(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--config" && i + 1 < argc) return argv[i + 1];
    if (arg.rfind("--config=", 0) == 0) return arg.substr(9);
  }
  return "";
}

void ApplyConfigArgument(const std::string& command, int argc, char** argv, JobOptions& job) {
  if (argc < 2 || std::string(argv[1]) != command) return;
  const std::string config = FindConfigArgument(argc, argv);
  if (!config.empty()) ApplyConfigFile(config, job);
}

}  // namespace surfcap::commands
