// `surfcap bench`: the whole pipeline on WP2 at about 1e4, 1e5 and 1e6 vertices, per stage, for 1 and
// for all threads, against the same pipeline on CGAL's default jet-fit traits (the baseline), run in
// the same process session and interleaved; plus the largest difference between the two fits.
#pragma once

#include <string>
#include <vector>

namespace surfcap {

struct BenchOptions {
  std::vector<long> sizes = {10000, 100000, 1000000};  ///< Approximate vertex counts of the WP2 block.
  int jet_degree = 4;
  int neighbours = 32;
  std::vector<int> threads = {1, 0};  ///< 0: all cores.
  bool table = false;                 ///< Write NAME_points.csv in the timed runs.
  bool baseline = true;               ///< Also time CGAL's default traits.
  bool native = true;                 ///< Also time the native fitter.
  int repeat = 1;                     ///< Rounds; each configuration reports its fastest run.
  std::string json_path;              ///< Write the results here too (empty: no).
  bool quiet = false;
};

/// Runs the benchmark and returns the report (a table). Each timed run is a new surfcap process
/// (`surfcap bench --run-one ...`, see RunBenchmarkJob), started as a user would start one: its
/// memory, its peak and its thread pool are its own. The accuracy comparison runs both fitters on
/// the same neighbourhoods.
std::string RunBenchmark(const BenchOptions& options);

/// One timed run, in the process that RunBenchmark started for it: the job on `input` (an STL in
/// mm) with options.threads[0] threads and fit `fit` (0 fixed-QR, 1 baseline, 2 native), its
/// outputs in `output_dir`. Returns the line of figures RunBenchmark reads, or "error ..." and the
/// reason.
std::string RunBenchmarkJob(const BenchOptions& options, const std::string& input,
                            const std::string& output_dir, int fit);

}  // namespace surfcap
