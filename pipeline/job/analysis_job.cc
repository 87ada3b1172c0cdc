#include "pipeline/job/analysis_job.h"

#include <tbb/global_control.h>
#include <tbb/info.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <thread>

#include "geometry/paths/approach_direction.h"
#include "pipeline/io/errors.h"
#include "pipeline/io/file_io.h"
#include "pipeline/io/input_validation.h"
#include "pipeline/io/parallel_writer.h"
#include "pipeline/job/config.h"
#include "pipeline/job/config_json.h"
#include "pipeline/job/job_stages.h"
#include "pipeline/job/memory_budget.h"
#include "pipeline/outputs/html_report.h"
#include "pipeline/outputs/point_table.h"
#include "pipeline/outputs/robot_maps.h"
#include "pipeline/outputs/summary.h"
#include "pipeline/outputs/surface_maps.h"

namespace surfcap {
namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

std::string Gigabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f GB", bytes / 1e9);
  return text;
}

}  // namespace

std::string OutputName(const JobOptions& options) {
  std::string name = options.name;
  if (name.empty()) name = std::filesystem::path(options.input).stem().string();
  return name.empty() ? "surface" : name;
}

std::string OutputPrefix(const JobOptions& options) {
  return (options.output_dir.empty() ? std::string(".") : options.output_dir) + "/" + OutputName(options);
}

namespace {

struct Outputs {
  SurfaceMaps surface;
  std::optional<RobotMaps> robot;
  std::optional<double> table_mb;
  GlyphLayout layout;
  Eigen::Vector3d extent_m = Eigen::Vector3d::Zero();  ///< The part's bounding-box size.
};

// The unit of the outputs' positions: the input's; a CAD model's is mm (OpenCASCADE's).
LengthUnit PositionsUnit(const JobOptions& options, const LoadedSurface& loaded) {
  return IsCadFormat(loaded.info.format) ? LengthUnit::kMillimetre : options.unit;
}

// Every map, glyph layer, picture and the table, written as temporaries into `files`.
Outputs WriteOutputs(OutputSet& files, const LoadedSurface& loaded, const SurfaceStage& surface,
                     const RobotStage* robot, const PartBounds& bounds, const JobOptions& options,
                     int threads, std::map<std::string, double>& seconds) {
  const std::string prefix = OutputPrefix(options);
  const MapSources sources{loaded.samples,
                           surface.analysis,
                           MetresPerUnit(PositionsUnit(options, loaded)),
                           LengthUnitName(PositionsUnit(options, loaded)),
                           OutputName(options),
                           options.surface.approach,
                           bounds.hi - bounds.lo,
                           options.glyphs,
                           options.write_png,
                           options.plot_format,
                           options.write_report};
  Outputs out;
  out.extent_m = sources.extent_m;
  out.layout = LayOutGlyphs(options.glyphs, sources.extent_m);
  ParallelWriter writer(files, threads);
  out.surface = WriteSurfaceMaps(writer, sources, out.layout, prefix);
  if (robot) {
    const std::string branch = robot->branch >= 0 ? BranchName(robot->branch, options.robot.robot.structure)
                                                  : std::string("best per point");
    const RobotMapSources robot_sources{robot->points, robot->base_from_part, options.robot.robot.name, branch};
    out.robot = WriteRobotMaps(writer, sources, robot_sources, out.layout, prefix, out.surface.spare_meshes,
                               out.surface.view.valid() ? &out.surface.view.get() : nullptr);
  }
  out.surface.spare_meshes[0] = out.surface.spare_meshes[1] = PlyMesh();  // free them before the table
  out.surface.view = {};
  if (options.write_table) {
    const auto t_table = Clock::now();
    out.table_mb = WritePointTable(files, prefix + "_points.csv", surface.analysis, loaded.samples.cad_face,
                                   robot ? &robot->points : nullptr,
                                   robot ? robot->base_from_part : Eigen::Isometry3d::Identity(),
                                   options.robot.robot.structure);
    seconds["table"] = Seconds(t_table);  // formatting and writing NAME_points.csv (part of "encode")
  }
  return out;
}

// --roll best: feed_min at the best and at the fixed roll, the median gain, and the roll's largest jump
// across a mesh edge whose ends are both ok (where a path could connect them).
RollSummary SummarizeRoll(const RobotStage& robot, const SurfaceSamples& samples, double sweep_step_deg) {
  RollSummary s;
  Values best, fixed, gain;
  for (size_t v = 0; v < robot.points.size(); ++v) {
    const PointKinematics& k = robot.points[v];
    const double f = robot.fixed_roll_feed_min_m_s[v];
    if (k.status == PointStatus::kOk) best.push_back(k.capability.feed_min_m_s);
    if (std::isfinite(f)) fixed.push_back(f);
    if (k.status == PointStatus::kOk && std::isfinite(f) && f > 0)
      gain.push_back(k.capability.feed_min_m_s / f);
  }
  s.feed_min_best_m_s = StatsOf(best);
  s.feed_min_fixed_m_s = StatsOf(fixed);
  s.median_gain = gain.empty() ? 0 : StatsOf(gain).median;
  for (const auto& f : samples.faces) {
    for (int e = 0; e < 3; ++e) {
      const PointKinematics& a = robot.points[f[e]];
      const PointKinematics& b = robot.points[f[(e + 1) % 3]];
      if (a.status != PointStatus::kOk || b.status != PointStatus::kOk) continue;
      const double jump = std::abs(std::remainder(a.tool_roll_rad - b.tool_roll_rad, 2 * M_PI)) * 180 / M_PI;
      s.largest_neighbour_jump_deg = std::max(s.largest_neighbour_jump_deg, jump);
      s.edges_over_sweep_step += jump > sweep_step_deg;
    }
  }
  return s;
}

std::string Summary(const JobOptions& options, const LoadedSurface& loaded, const SurfaceStage& surface,
                    const RobotStage* robot, const Outputs& out, const JobResult& result,
                    const std::optional<MemoryFigures>& memory, const std::vector<std::string>& files,
                    double elapsed_s) {
  std::optional<RobotSummary> robot_summary;
  const std::optional<RollSummary>& roll = robot ? robot->roll : std::nullopt;
  if (robot) {
    robot_summary.emplace(RobotSummary{options.robot.robot, robot->base_from_part, options.robot.branch,
                                       robot->branch, robot->reach, options.robot.point, robot->status_counts,
                                       *out.robot, roll ? &*roll : nullptr});
  }
  SummaryInputs in{options.command_line,
                   options.input,
                   InputFormatName(loaded.info.format),
                   LengthUnitName(PositionsUnit(options, loaded)),
                   loaded.samples.VertexCount(),
                   static_cast<int>(loaded.samples.faces.size()),
                   out.extent_m,
                   surface.analysis,
                   options.surface,
                   out.surface,
                   out.layout.spacing_m,
                   robot_summary ? &*robot_summary : nullptr,
                   result.warnings,
                   files,
                   result.stage_seconds,
                   elapsed_s,
                   out.table_mb,
                   surface.jet_vs_exact,
                   std::nullopt};
  in.approach_auto = options.approach_auto;
  if (surface.tiles) in.tiles = &*surface.tiles;
  in.memory = memory;
  if (IsCadFormat(loaded.info.format)) {
    in.cad = options.cad;
    in.cad_face = &loaded.samples.cad_face;
    in.cad_face_types = &loaded.samples.cad_face_types;
    if (robot) in.robot_points = &robot->points;
  }
  return SummaryJson(in);
}

// Refuses a run this machine's memory cannot hold; with --memory, chooses the tiles (options.tile_points)
// and says when the cap cannot be met. Returns the figures for the summary (with --memory).
std::optional<MemoryFigures> PlanJobMemory(long long points, bool mesh, JobOptions& options,
                                           std::vector<std::string>& warnings) {
  const MemoryJob job{points, mesh, options.robot.enabled};
  const double cap = options.memory_gb * 1e9;
  MemoryPlan plan;
  if (cap > 0) {
    plan = PlanMemory(cap, job);
    options.tile_points = plan.tile_points;
  } else if (options.tile_points > 0 && !job.mesh) {
    const double halo = TiledAnalysisOptions().halo_in_spacings;
    const double loaded = std::min(LoadedPoints(options.tile_points, halo), double(job.points));
    plan.estimate_bytes = TiledRunHeldBytes(job) + TileBytes(static_cast<long long>(loaded));
  } else {
    plan.estimate_bytes = WholeRunBytes(job);
  }
  const std::string held = "surfcap holds every point's results whole, about " +
                           std::to_string(std::lround(options.tile_points > 0 ? HeldBytesPerPoint(job)
                                                                              : WholeBytesPerPoint(job))) +
                           " bytes a point here";
  const double physical = PhysicalMemoryBytes();
  if (physical > 0 && plan.estimate_bytes > physical) {
    throw InputError(options.input, std::to_string(job.points) + " points need about " +
                                        Gigabytes(plan.estimate_bytes) + " of memory and this machine has " +
                                        Gigabytes(physical) + " (" + held +
                                        "): subsample or split the input");
  }
  if (!plan.within_cap) {
    warnings.push_back(
        "--memory " + Gigabytes(cap) + ": this run needs about " + Gigabytes(plan.estimate_bytes) + " (" +
        held + (job.mesh ? "; a mesh is analysed whole" : "; tiles bound only the search structures") +
        "), going on over the cap");
  }
  if (cap <= 0) return std::nullopt;
  return MemoryFigures{cap, plan.estimate_bytes, 0, 0, plan.within_cap};
}

// A PLY is checked from its header before its body is read: a truncated binary body, or more points than
// this machine's memory can analyse, is refused in milliseconds (reading 10^8 points' 2.4 GB took 0.4 s
// cached and 3.7 s not, and 2.4 GB of memory, before the refusal).
void CheckPlyBeforeReading(const JobOptions& options) {
  std::int64_t file_bytes = 0;
  const std::string head = ReadFileHead(options.input, (1 << 20) + 4096, file_bytes);  // a header's limit
  const std::optional<InputInfo> info = ValidatePlyHead(options.input, head, file_bytes);
  if (!info || info->vertex_count <= 0) return;
  JobOptions copy = options;
  std::vector<std::string> warnings;
  PlanJobMemory(info->vertex_count, info->has_faces, copy, warnings);
}

// The peaks so far (the outputs are encoded by now; the commit only renames them), and a warning when the
// cap was passed although the plan expected to stay under it.
void MeasurePeak(MemoryFigures& memory, std::vector<std::string>& warnings) {
  memory.peak_bytes = PeakResidentBytes();
  memory.reader_peak_bytes = PeakChildResidentBytes();
  const double peak = std::max(memory.peak_bytes, memory.reader_peak_bytes);
  if (memory.cap_bytes > 0 && memory.within_cap && peak > memory.cap_bytes) {
    memory.within_cap = false;
    warnings.push_back("--memory " + Gigabytes(memory.cap_bytes) + ": the peak was " + Gigabytes(peak) +
                       ", over the cap (the estimate was " + Gigabytes(memory.estimate_bytes) + ")");
  }
}

// NAME_report.html: the summary and the pictures, maps first, then the histograms.
std::string Report(const JobOptions& options, const Outputs& out, const std::string& summary,
                   const std::vector<ReportPicture>& first_pictures, const ReportLead& lead) {
  std::vector<ReportPicture> maps = first_pictures, histograms;
  const auto sort = [&](const std::vector<ReportPicture>& pictures) {
    for (const ReportPicture& p : pictures) (p.histogram ? histograms : maps).push_back(p);
  };
  sort(out.surface.pictures);
  if (out.robot) sort(out.robot->pictures);
  maps.insert(maps.end(), histograms.begin(), histograms.end());
  return HtmlReport({summary, ConfigJson(options), std::move(maps), lead});
}

// A pause point for the interrupt test (tests/pipeline/cli_test.cc, InterruptLeavesNothingBehind):
// with SURFCAP_PAUSE_BEFORE_COMMIT=FILE set, the job creates FILE once every output exists as a
// temporary, then waits 60 s before committing, so that the test's Ctrl-C comes at a known moment.
void PauseBeforeCommitIfAsked() {
  const char* ready = std::getenv("SURFCAP_PAUSE_BEFORE_COMMIT");
  if (!ready || !*ready) return;
  std::ofstream(ready) << "every output is a temporary now\n";
  std::this_thread::sleep_for(std::chrono::seconds(60));
}

}  // namespace

// --approach auto: the part's dominant outward direction, or a refusal saying what to give instead.
void FindApproach(const LoadedSurface& loaded, JobOptions& options) {
  const std::optional<Eigen::Vector3d> found =
      DominantApproach(loaded.samples, options.surface.sharp_edge_angle_deg);
  if (!found) {
    throw InputError(options.input,
                     "--approach auto needs a mesh or a cloud with normals; give --approach X,Y,Z");
  }
  options.surface.approach = *found;
}

AnalysedPart LoadAndAnalyse(const JobOptions& requested) {
  AnalysedPart part{requested, {}, {}, Clock::now(), {}};
  JobOptions& options = part.options;  // --approach auto fills in the approach once the part is loaded
  CheckJobOptions(options);
  JobResult& result = part.result;
  std::map<std::string, double>& seconds = result.stage_seconds;

  // 1. Load. The input is read while TBB starts (~1.5 ms on this project's VMs; reading 1 MB ~5 ms).
  auto t = Clock::now();
  CheckPlyBeforeReading(options);
  std::future<std::string> input_bytes =
      std::async(std::launch::async, [&options] { return ReadWholeFile(options.input); });
  CadMeshOptions cad = options.cad;
  cad.progress = !options.quiet;
  {
    const std::string data = input_bytes.get();
    part.loaded = LoadSurface(options.input, data, options.unit, cad);
  }  // the file's bytes freed before Phase A
  const LoadedSurface& loaded = part.loaded;
  if (IsCadFormat(loaded.info.format)) options.cad = loaded.cad;  // the default deflection resolved
  if (options.approach_auto) FindApproach(loaded, options);
  result.approach = options.surface.approach.normalized();
  result.approach_auto = options.approach_auto;
  seconds["load"] = Seconds(t);
  result.warnings = loaded.warnings;
  result.points = loaded.samples.VertexCount();
  part.memory = PlanJobMemory(result.points, loaded.samples.IsMesh(), options, result.warnings);

  // 2. Surface: Phase A.
  t = Clock::now();
  part.surface = RunSurfaceStage(loaded.samples, options);
  const SurfaceStage& surface = part.surface;
  seconds["surface"] = Seconds(t);
  result.warnings.insert(result.warnings.end(), surface.warnings.begin(), surface.warnings.end());
  result.surface_counts = surface.analysis.status_counts;
  result.primitives = surface.analysis.primitive_count;
  result.primitive_points = surface.analysis.primitive_point_count;
  result.surface_timings = surface.timings;
  return part;
}

int JobThreads(const JobOptions& options) {
  return options.surface.threads > 0 ? options.surface.threads : tbb::info::default_concurrency();
}

JobResult RunJob(const JobOptions& options) {
  tbb::global_control thread_limit(tbb::global_control::max_allowed_parallelism, JobThreads(options));
  return RunJobOnPart(options, LoadAndAnalyse(options));
}

JobResult RunJobOnPart(const JobOptions& requested, const AnalysedPart& part,
                       const std::vector<ReportPicture>& first_pictures, const ReportLead& lead) {
  JobOptions options = requested;
  options.surface.approach = part.options.surface.approach;  // as resolved when the part was loaded
  options.approach_auto = part.options.approach_auto;
  options.cad = part.options.cad;  // the default deflection resolved
  CheckJobOptions(options);
  const int threads = JobThreads(options);
  tbb::global_control thread_limit(tbb::global_control::max_allowed_parallelism, threads);
  const auto t_start = part.t_start;
  JobResult result = part.result;
  std::map<std::string, double>& seconds = result.stage_seconds;
  const LoadedSurface& loaded = part.loaded;
  const SurfaceStage& surface = part.surface;
  auto t = Clock::now();
  const PartBounds bounds = BoundsOf(loaded.samples.positions_m);

  // 3.-5. Placement, branch, kinematics: Phase B.
  std::optional<RobotStage> robot;
  if (options.robot.enabled) {
    robot = RunRobotStage(surface.analysis, bounds, options);
    if (robot->reach)
      seconds["branches"] = robot->branch_seconds;  // choosing the branch (part of "kinematics")
    seconds["kinematics"] = robot->kinematics_seconds;
    result.point_counts = robot->status_counts;
    result.warnings.insert(result.warnings.end(), robot->warnings.begin(), robot->warnings.end());
    if (options.robot.best_roll) {
      robot->roll = SummarizeRoll(*robot, loaded.samples, options.robot.roll.sweep_step_deg);
      if (robot->roll->edges_over_sweep_step > 0) {
        char text[320];
        std::snprintf(
            text, sizeof text,
            "the best tool roll jumps by up to %.0f deg between neighbouring points (%d mesh edges by "
            "more than %.0f deg): a path across them would have to turn the tool; the table's "
            "tool_roll column shows where",
            robot->roll->largest_neighbour_jump_deg, robot->roll->edges_over_sweep_step,
            options.robot.roll.sweep_step_deg);
        result.warnings.push_back(text);
      }
    }
  }

  // Under mpirun the ranks but 0 stop here: their results are rank 0's, which writes them.
  if (!options.write_outputs) {
    result.seconds_total = Seconds(t_start);
    return result;
  }

  // 6. Outputs, written as temporaries.
  t = Clock::now();
  OutputSet files(options.output_dir, options.input);
  const RobotStage* robot_stage = robot ? &*robot : nullptr;
  const Outputs outputs =
      WriteOutputs(files, loaded, surface, robot_stage, bounds, options, threads, seconds);
  seconds["encode"] = Seconds(t);
  seconds["total_before_write"] = Seconds(t_start);
  std::vector<std::string> listed = files.paths();
  const std::string report_path = OutputPrefix(options) + "_report.html";
  if (options.write_report) listed.push_back(report_path);
  std::optional<MemoryFigures> memory = part.memory;
  if (memory) MeasurePeak(*memory, result.warnings);
  const std::string summary =
      Summary(options, loaded, surface, robot_stage, outputs, result, memory, listed, Seconds(t_start));
  if (options.write_report) files.Add(report_path, Report(options, outputs, summary, first_pictures, lead));
  files.Add(OutputPrefix(options) + "_summary.json", summary);

  // 7. Commit: every output renamed into place, or none.
  PauseBeforeCommitIfAsked();
  t = Clock::now();
  files.Commit();
  result.files = files.paths();
  seconds["write"] = Seconds(t);
  result.seconds_total = Seconds(t_start);
  return result;
}

}  // namespace surfcap
