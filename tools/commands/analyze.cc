// surfcap analyze: the main job, Phase A and Phase B, with the robot's options and the
// configuration file.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "pipeline/io/load_urdf.h"
#include "pipeline/job/analysis_job.h"
#include "pipeline/job/config.h"
#include "tools/commands/commands.h"
#include "tools/commands/flags.h"

namespace surfcap::commands {
namespace {

// Robot options (all in the base frame; lengths in mm as robot people give them).
struct RobotFlags {
  std::string model, bottom_centre, translation, rpy, branch, roll_reference;
  std::string urdf, base_link = "base_link", tip_link = "tool0";
  double tool_mm = 0;
  bool print_config = false;
  std::string config;
};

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
    job.robot.robot = LoadUrdfArm(f.urdf, f.base_link, f.tip_link).robot;
    job.robot.urdf = {std::filesystem::absolute(f.urdf).lexically_normal().string(), f.base_link, f.tip_link};
  }
  job.robot.robot.flange_from_tcp = tool;
  if (app->count("--tool-mm")) {
    if (!std::isfinite(f.tool_mm)) throw SurfcapError(kExitUsage, "--tool-mm must be finite");
    job.robot.robot.flange_from_tcp = Eigen::Isometry3d(Eigen::Translation3d(0, 0, f.tool_mm / 1000.0));
  }
  ApplyPlacementFlags(job, f, app);
  if (app->count("--branch")) job.robot.branch = ParseFlag("--branch", f.branch, ParseBranchSetting);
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

class AnalyzeCommand : public Command {
 public:
  void Register(CLI::App& app) override {
    app_ = app.add_subcommand(
        "analyze",
        "The main job: Phase A, then at every point the robot's surface-constrained kinematics (IK, J_C#,\n"
        "velocity ellipse, capability, feed under the joint speed limits); with no options the paper's\n"
        "setup: UR5, 284.5 mm tool, the part's bottom-face centre at (0, -525, -97) mm");
    AddSurfaceFlags(app_, job_, surface_flags_);
    AddRobotFlags(app_, job_, robot_flags_);
  }
  void BeforeParse(int argc, char** argv) override {
    if (argc < 2 || std::string(argv[1]) != "analyze") return;
    const std::string config = FindConfigArgument(argc, argv);
    if (!config.empty()) ApplyConfigFile(config, job_);
  }
  int Run(const std::string& command_line) override {
    ApplySurfaceFlags(job_, surface_flags_, app_);
    ApplyRobotFlags(job_, robot_flags_, app_);
    if (robot_flags_.print_config) {
      std::fputs(ConfigJson(job_).c_str(), stdout);
      return kExitOk;
    }
    job_.command_line = command_line;
    PrintResult(RunJob(job_));
    return kExitOk;
  }

 private:
  JobOptions job_ = DefaultAnalyzeJob();
  SurfaceFlags surface_flags_;
  RobotFlags robot_flags_;
};

}  // namespace

std::unique_ptr<Command> MakeAnalyzeCommand() { return std::make_unique<AnalyzeCommand>(); }

}  // namespace surfcap::commands
