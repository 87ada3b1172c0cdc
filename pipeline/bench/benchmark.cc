#include "pipeline/bench/benchmark.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "pipeline/io/json_format.h"
#include <sstream>
#include <stdexcept>
#include <thread>
#include <vector>

#include "geometry/analysis/surface_analysis.h"
#include "geometry/surface/workpiece.h"
#include "pipeline/io/errors.h"
#include "pipeline/io/file_io.h"
#include "pipeline/io/fork_with_pipe.h"
#include "pipeline/io/load_surface.h"
#include "pipeline/io/stl_writer.h"
#include "pipeline/io/text_format.h"
#include "pipeline/job/analysis_job.h"

namespace surfcap {
namespace {

struct RunFigures {
  bool ok = false;
  double load = 0, neighbourhoods = 0, fit = 0, branches = 0, kinematics = 0, write = 0, total = 0;
  long peak_kb = 0;
  long points = 0;
};

// Runs `work` in a forked child (for the untimed accuracy comparison). Every run that uses TBB
// happens in a child: a process that forks after TBB has started its workers leaves the child
// without them (it would silently run on one thread).
template <typename Work>
PipedChild StartChild(Work work) {
  return ForkWithPipe([&work](int out) {
    std::string line;
    try {
      line = work();
    } catch (const std::exception& e) {
      line = std::string("error ") + e.what() + "\n";
    }
    _exit(::write(out, line.data(), line.size()) < 0 ? 3 : 0);
  });
}

// Starts surfcap itself (RunningProgramPath) with `args`, its standard output into the pipe. A timed
// run is a new process rather than a fork: a forked child would inherit this process's heap, and
// its first writes to that memory would be copy-on-write faults that no user's run pays.
PipedChild StartProcess(const std::vector<std::string>& args) {
  const std::string program = RunningProgramPath();
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  return ForkWithPipe([&](int out) {
    if (::dup2(out, STDOUT_FILENO) < 0) _exit(127);
    ::close(out);
    ::execv(program.c_str(), argv.data());
    const char message[] = "error bench: cannot start surfcap again\n";
    if (::write(STDOUT_FILENO, message, sizeof message - 1) < 0) _exit(127);
    _exit(127);
  });
}

// What the child printed (a failure if it printed an error or nothing), and its peak memory.
std::string ChildReport(const PipedChild& child, long& peak_kb) {
  const ChildOutcome outcome = FinishChild(child);
  const std::string& out = outcome.output;
  if (out.rfind("error", 0) == 0 || out.empty())
    throw SurfcapError(kExitInternal, "bench: child failed: " + (out.empty() ? "it printed nothing" : out));
  peak_kb = outcome.usage.ru_maxrss;
  return out;
}

template <typename Work>
std::string InChild(Work work, long& peak_kb) {
  return ChildReport(StartChild(work), peak_kb);
}

// The timed run's side: runs `job` and returns its stage times as one line.
std::string JobFigures(const JobOptions& job) {
  const auto t0 = std::chrono::steady_clock::now();
  const JobResult r = RunJob(job);
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& s = r.stage_seconds;
  // Neighbourhoods: building the sheets and the kd-tree, then each point's share of gathering.
  const SurfaceTimings& st = r.surface_timings;
  const double surface_cpu = st.neighbourhood_cpu_s + st.fit_cpu_s;
  const double neighbourhood_share = surface_cpu > 0 ? st.neighbourhood_cpu_s / surface_cpu : 0;
  const double setup = st.setup_s, per_point = s.at("surface") - setup;
  char buffer[512];
  const double branches = s.count("branches") ? s.at("branches") : 0.0;
  std::snprintf(buffer, sizeof buffer, "%.9g %.9g %.9g %.9g %.9g %.9g %.9g %d\n", s.at("load"),
                setup + per_point * neighbourhood_share, per_point * (1 - neighbourhood_share), branches,
                (s.count("kinematics") ? s.at("kinematics") : 0.0) - branches, s.at("encode") + s.at("write"),
                total, r.points);
  return buffer;
}

RunFigures ParseFigures(const std::string& out, long peak_kb) {
  RunFigures f;
  std::istringstream in(out);
  in >> f.load >> f.neighbourhoods >> f.fit >> f.branches >> f.kinematics >> f.write >> f.total >> f.points;
  f.ok = static_cast<bool>(in);
  f.peak_kb = peak_kb;
  return f;
}

// The command line of one timed run (RunBenchmarkJob in a new surfcap process).
std::vector<std::string> JobCommand(const std::string& input, const std::string& output_dir,
                                    const BenchOptions& options, int threads, int variant) {
  return {"surfcap",      "bench",
          "--run-one",    input,
          "--run-output", output_dir,
          "--run-fit",    std::to_string(variant),
          "--threads",    std::to_string(threads),
          "--jet-degree", std::to_string(options.jet_degree),
          "--neighbors",  std::to_string(options.neighbours),
          "--table",      options.table ? "csv" : "none",
          "--quiet"};
}

RunFigures TimedRun(const std::vector<std::string>& command) {
  long peak_kb = 0;
  const std::string out = ChildReport(StartProcess(command), peak_kb);
  return ParseFigures(out, peak_kb);
}

// `copies` one-thread runs of the default fit side by side (each writing its own folder): their mean
// time. Against one such run alone this is what the machine gives `copies` threads of independent
// work, the ceiling for what they can give one job.
double SideBySideSeconds(const std::string& input, const std::string& output_dir, const BenchOptions& options,
                         int copies) {
  std::vector<PipedChild> children;
  for (int c = 0; c < copies; ++c) {
    children.push_back(
        StartProcess(JobCommand(input, output_dir + "-copy" + std::to_string(c), options, 1, 0)));
  }
  double sum = 0;
  for (const PipedChild& child : children) {
    long peak_kb = 0;
    sum += ParseFigures(ChildReport(child, peak_kb), peak_kb).total;
  }
  return sum / copies;
}

struct Accuracy {
  double k = 0, normal = 0;
  double native_k = 0, native_normal = 0;
  long compared = 0;
};
Accuracy Compare(const SurfaceAnalysis& a, const SurfaceAnalysis& b);

// Both fitters on the same samples and neighbourhoods: the largest relative difference in k1, k2
// (relative to |k1| + |k2| + 1 1/m) and in the normal.
Accuracy CompareFits(const SurfaceSamples& samples, const SurfaceAnalysisOptions& base) {
  SurfaceAnalysisOptions fast = base, baseline = base;
  fast.fitter = JetFitter::kFixedQr;
  baseline.fitter = JetFitter::kCgalDefault;
  const SurfaceAnalysis b = AnalyzeSurface(samples, baseline);
  Accuracy acc = Compare(AnalyzeSurface(samples, fast), b);
  SurfaceAnalysisOptions native = base;
  native.fitter = JetFitter::kNative;
  const Accuracy n = Compare(AnalyzeSurface(samples, native), b);
  acc.native_k = n.k;
  acc.native_normal = n.normal;
  return acc;
}

Accuracy Compare(const SurfaceAnalysis& a, const SurfaceAnalysis& b) {
  Accuracy acc;
  for (size_t v = 0; v < a.points.size(); ++v) {
    if (a.points[v].status != SurfaceStatus::kOk || b.points[v].status != SurfaceStatus::kOk) continue;
    const MongeFrame &fa = a.points[v].frame, &fb = b.points[v].frame;
    // Relative to |k1| + |k2| + 1 1/m: on near-flat patches (radius of curvature beyond 1 m) the curvature is
    // rounding noise of the fit and only its absolute difference means anything.
    const double scale = std::abs(fb.k1_per_m) + std::abs(fb.k2_per_m) + 1;
    acc.k = std::max(
        {acc.k, std::abs(fa.k1_per_m - fb.k1_per_m) / scale, std::abs(fa.k2_per_m - fb.k2_per_m) / scale});
    acc.normal = std::max(acc.normal, (fa.normal - fb.normal).norm());
    ++acc.compared;
  }
  return acc;
}

constexpr const char* kLabels[3] = {"cgal-qr   ", "baseline  ", "native    "};
constexpr const char* kNames[3] = {"cgal-qr", "baseline", "native"};
constexpr const char* kJsonNames[3] = {"cgal_fixed_qr", "cgal_default", "native"};
using Json = nlohmann::ordered_json;

// The timed job: WP2 through the whole pipeline with fit `variant` (0 fixed-QR, 1 baseline, 2 native).
JobOptions BenchJob(const std::string& input, const std::string& output_dir, const BenchOptions& options,
                    int threads, int variant) {
  JobOptions job;
  job.input = input;
  job.output_dir = output_dir;
  job.quiet = true;
  job.write_png = false;
  job.write_report = false;  // the maps and the table, as the README's bench tables have always timed them
  job.write_table = options.table;
  job.surface.jet_degree = options.jet_degree;
  job.surface.neighbours = options.neighbours;
  job.surface.max_neighbours = std::max(job.surface.max_neighbours, 3 * options.neighbours);
  job.surface.threads = threads;
  job.surface.fitter = variant == 0   ? JetFitter::kFixedQr
                       : variant == 1 ? JetFitter::kCgalDefault
                                      : JetFitter::kNative;
  job.robot.enabled = true;
  job.robot.robot = BuiltInRobot("ur5");
  return job;
}

std::string Fixed(double v, int decimals) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

double Median(std::vector<double> r) {
  std::sort(r.begin(), r.end());
  return r.size() % 2 ? r[r.size() / 2] : 0.5 * (r[r.size() / 2 - 1] + r[r.size() / 2]);
}

// The timed runs of one part size: rounds of every configuration (thread counts and fits)
// interleaved, so that a slow spell of the machine hits them alike; each configuration keeps its
// fastest run (the least disturbed), and the ratio of N threads to 1 is also taken round by round.
struct SizeRuns {
  std::vector<std::array<RunFigures, 3>> best;                   // [thread count][fit]
  std::vector<std::array<std::vector<double>, 3>> round_totals;  // [thread count][fit][round]
  int one = 0;                              // the index of the 1-thread count (= size if none)
  bool side_by_side = false;                // `all` one-thread runs side by side were timed too
  std::vector<double> side_by_side_totals;  // per round
};

SizeRuns RunRounds(const std::string& input, const std::string& dir, const BenchOptions& options, int all,
                   long vertices) {
  const size_t thread_counts = options.threads.size();
  SizeRuns runs;
  runs.best.resize(thread_counts);
  runs.round_totals.resize(thread_counts);
  // And `all` one-thread runs of the default fit side by side: what this machine gives `all`
  // threads of independent work (two virtual cores need not give twice one).
  runs.one = static_cast<int>(std::find(options.threads.begin(), options.threads.end(), 1) -
                              options.threads.begin());
  runs.side_by_side = all > 1 && all <= 8 && runs.one < static_cast<int>(thread_counts) &&
                      std::find(options.threads.begin(), options.threads.end(), 0) != options.threads.end();
  for (int round = 0; round < std::max(1, options.repeat); ++round) {
    for (size_t t = 0; t < thread_counts; ++t) {
      const int threads = options.threads[t];
      for (int variant = 0; variant < 3; ++variant) {
        if ((variant == 1 && !options.baseline) || (variant == 2 && !options.native)) continue;
        const RunFigures f = TimedRun(JobCommand(input, dir + "/out", options, threads, variant));
        if (!options.quiet) {
          std::fprintf(stderr, "surfcap bench: %ld vertices, %d threads, %s fit, round %d: %.2f s\n",
                       vertices, threads ? threads : all, kLabels[variant], round + 1, f.total);
        }
        if (f.ok) runs.round_totals[t][variant].push_back(f.total);
        if (f.ok && (!runs.best[t][variant].ok || f.total < runs.best[t][variant].total))
          runs.best[t][variant] = f;
      }
    }
    if (runs.side_by_side) {
      runs.side_by_side_totals.push_back(SideBySideSeconds(input, dir + "/out", options, all));
      if (!options.quiet) {
        std::fprintf(stderr,
                     "surfcap bench: %ld vertices, %d one-thread runs side by side, round %d: %.2f s\n",
                     vertices, all, round + 1, runs.side_by_side_totals.back());
      }
    }
  }
  return runs;
}

// One configuration's line of the table, and its entry in the JSON.
void ReportRun(const RunFigures& f, int variant, int threads, std::ostringstream& table, Json& runs) {
  const double per = 1e6 / std::max(1L, f.points);
  table << kLabels[variant] << std::to_string(threads) << "       " << f.points
        << std::string(std::max(1, 10 - static_cast<int>(std::to_string(f.points).size())), ' ')
        << Fixed(f.load, 2) << "  " << Fixed(f.neighbourhoods, 2) << "  " << Fixed(f.fit, 2) << "   "
        << Fixed(f.branches, 2) << "  " << Fixed(f.kinematics, 2) << "  " << Fixed(f.write, 2) << "  "
        << Fixed(f.total, 2) << " |        " << Fixed(f.neighbourhoods * per, 2) << "  "
        << Fixed(f.fit * per, 2) << "   " << Fixed(f.branches * per, 2) << "  "
        << Fixed(f.kinematics * per, 2) << "  " << Fixed(f.total * per, 2) << " |  "
        << Fixed(f.peak_kb / 1024.0, 0) << "  " << Fixed(f.peak_kb * 1024.0 / std::max(1L, f.points), 0)
        << "\n";
  runs.push_back({{"vertices", f.points},
                  {"threads", threads},
                  {"fit", kJsonNames[variant]},
                  {"seconds",
                   {{"load", f.load},
                    {"neighbourhoods", f.neighbourhoods},
                    {"fit", f.fit},
                    {"branches", f.branches},
                    {"kinematics", f.kinematics},
                    {"write", f.write},
                    {"total", f.total}}},
                  {"us_per_point", f.total * per},
                  {"points_per_second", f.points / std::max(f.total, 1e-9)},
                  {"peak_rss_kb", f.peak_kb}});
}

// The ratios of thread count t's runs: against the baseline, against one thread, and (all threads)
// what `all` independent one-thread runs get from the machine.
void ReportRatios(const SizeRuns& runs, size_t t, const BenchOptions& options, int all,
                  std::ostringstream& ratios, Json& side_by_side) {
  const int threads = options.threads[t] ? options.threads[t] : all;
  const RunFigures &fast = runs.best[t][0], &base = runs.best[t][1], &native = runs.best[t][2];
  if (options.baseline && fast.ok && base.ok) {
    ratios << "  " << fast.points << " vertices, " << threads << " threads: fit "
           << Fixed(base.fit / fast.fit, 2) << "x, end to end " << Fixed(base.total / fast.total, 2)
           << "x faster than the baseline";
    if (native.ok) {
      ratios << "; native fit " << Fixed(base.fit / native.fit, 2) << "x, end to end "
             << Fixed(base.total / native.total, 2) << "x";
    }
    ratios << "\n";
  }
  const int one = runs.one;
  if (threads == 1 || one >= static_cast<int>(runs.best.size())) return;
  for (int variant = 0; variant < 3; ++variant) {
    const std::vector<double>&a = runs.round_totals[one][variant], &b = runs.round_totals[t][variant];
    if (a.empty() || a.size() != b.size() || !runs.best[t][variant].ok) continue;
    std::vector<double> r;
    for (size_t i = 0; i < a.size(); ++i) r.push_back(a[i] / b[i]);
    ratios << "  " << runs.best[t][variant].points << " vertices, " << threads << " threads vs 1, "
           << kNames[variant]
           << " fit, end to end: " << Fixed(runs.best[one][variant].total / runs.best[t][variant].total, 2)
           << "x (fastest runs), " << Fixed(Median(r), 2) << "x (median of " << r.size()
           << " rounds' ratios)\n";
  }
  const std::vector<double>& alone = runs.round_totals[one][0];
  const std::vector<double>& together = runs.side_by_side_totals;
  if (options.threads[t] != 0 || !runs.side_by_side || alone.size() != together.size() || alone.empty())
    return;
  std::vector<double> r;
  for (size_t i = 0; i < alone.size(); ++i) r.push_back(all * alone[i] / together[i]);
  const double fastest = *std::min_element(together.begin(), together.end());
  const RunFigures& single = runs.best[one][0];
  ratios << "  " << single.points << " vertices, " << all
         << " one-thread cgal-qr runs side by side: " << Fixed(fastest, 2) << " s each (alone "
         << Fixed(single.total, 2) << " s): the machine gives " << all << " threads "
         << Fixed(all * single.total / fastest, 2) << "x one (fastest runs), " << Fixed(Median(r), 2)
         << "x (median of " << r.size() << " rounds)\n";
  side_by_side.push_back({{"vertices", single.points},
                          {"copies", all},
                          {"seconds_each", fastest},
                          {"seconds_alone", single.total}});
}

// The three fits' results on the same part, compared (untimed, in a child: see InChild).
void ReportAccuracy(const std::string& input, const BenchOptions& options, std::ostringstream& ratios,
                    Json& runs) {
  SurfaceAnalysisOptions so;
  so.jet_degree = options.jet_degree;
  so.neighbours = options.neighbours;
  so.max_neighbours = std::max(so.max_neighbours, 3 * options.neighbours);
  long peak = 0, vertices = 0;
  Accuracy acc;
  std::istringstream in(InChild(
      [&]() {
        const LoadedSurface loaded = LoadSurface(input, LengthUnit::kMillimetre);
        const Accuracy a = CompareFits(loaded.samples, so);
        char buffer[128];
        std::snprintf(buffer, sizeof buffer, "%.17g %.17g %.17g %.17g %ld %d\n", a.k, a.normal, a.native_k,
                      a.native_normal, a.compared, loaded.samples.VertexCount());
        return std::string(buffer);
      },
      peak));
  in >> acc.k >> acc.normal >> acc.native_k >> acc.native_normal >> acc.compared >> vertices;
  ratios << "  " << vertices
         << " vertices: fixed-QR vs baseline, largest relative difference in k1, k2: " << acc.k
         << ", in the normal: " << acc.normal << "; native vs baseline: " << acc.native_k << ", "
         << acc.native_normal << " (" << acc.compared << " points)\n";
  runs.push_back({{"vertices", vertices},
                  {"accuracy",
                   {{"max_relative_k_difference", acc.k},
                    {"max_normal_difference", acc.normal},
                    {"native_max_relative_k_difference", acc.native_k},
                    {"native_max_normal_difference", acc.native_normal},
                    {"points", acc.compared}}}});
}

// WP2's closed block with about `size` vertices, as a binary STL in `dir`; returns its path.
std::string WriteBenchPart(const std::string& dir, long size, long& vertices) {
  const int n = std::max(3, static_cast<int>(std::lround(std::sqrt(static_cast<double>(size)))));
  WorkpieceMeshOptions mesh_options;
  mesh_options.spacing_m = 2 * kWorkpieceHalfWidth_m / (n - 1);
  const SurfaceSamples mesh = MakeWorkpieceMesh(Workpiece::kWp2, mesh_options);
  const std::string input = dir + "/wp2_" + std::to_string(size) + ".stl";
  AtomicWriteFile(input, EncodeBinaryStl(mesh, 1e-3, "surfcap bench"));
  vertices = mesh.VertexCount();
  return input;
}

}  // namespace

std::string RunBenchmark(const BenchOptions& options) {
  char pattern[] = "/tmp/surfcap-bench-XXXXXX";
  const char* dir_c = ::mkdtemp(pattern);
  if (!dir_c) throw SurfcapError(kExitIo, "bench: cannot create a temporary folder");
  const std::string dir = dir_c;
  const int all =
      static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));  // not TBB: see InChild
  std::ostringstream table, ratios;
  Json runs = Json::array(), side_by_side = Json::array();
  table << "surfcap bench: WP2 closed block, jet degree " << options.jet_degree
        << ", k = " << options.neighbours << ", UR5, every PLY written, table "
        << (options.table ? "on" : "off") << "\n";
  // kin: Phase B per point (tool pose, IK, J, sigma_min, J_C#, ellipse, capability); branch: choosing
  // the most_reached branch (8 IK solutions per point).
  table << "fit       threads vertices   load  neigh    fit branch   kin  write  total | us/pt: neigh    fit "
           "branch    kin  total |  peak MB  B/vertex\n";
  for (long size : options.sizes) {
    long vertices = 0;
    const std::string input = WriteBenchPart(dir, size, vertices);
    const SizeRuns size_runs = RunRounds(input, dir, options, all, vertices);
    for (size_t t = 0; t < options.threads.size(); ++t) {
      for (int variant = 0; variant < 3; ++variant) {
        if (size_runs.best[t][variant].ok)
          ReportRun(size_runs.best[t][variant], variant, options.threads[t] ? options.threads[t] : all, table,
                    runs);
      }
      ReportRatios(size_runs, t, options, all, ratios, side_by_side);
    }
    if (options.baseline) ReportAccuracy(input, options, ratios, runs);
    ::unlink(input.c_str());
  }
  std::system(("rm -rf '" + dir + "'").c_str());
  if (!options.json_path.empty()) {
    const Json json = {{"machine_threads", all},
                       {"jet_degree", options.jet_degree},
                       {"neighbours", options.neighbours},
                       {"runs", runs},
                       {"side_by_side", side_by_side}};
    AtomicWriteFile(options.json_path, PrettyJson(json));
  }
  return table.str() + (ratios.str().empty() ? "" : "ratios (same machine, same run):\n" + ratios.str());
}

std::string RunBenchmarkJob(const BenchOptions& options, const std::string& input,
                            const std::string& output_dir, int fit) {
  try {
    if (options.threads.size() != 1 || fit < 0 || fit > 2)
      throw std::invalid_argument("bench: bad timed-run options");
    return JobFigures(BenchJob(input, output_dir, options, options.threads[0], fit));
  } catch (const std::exception& e) {
    return std::string("error ") + e.what() + "\n";
  }
}

}  // namespace surfcap
