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

/// Runs the benchmark and returns the report (a table). Each timed run is a child process (so its
/// peak memory is its own); the accuracy comparison runs both fitters on the same neighbourhoods.
std::string RunBenchmark(const BenchOptions& options);

}  // namespace surfcap
