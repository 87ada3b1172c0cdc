// surfcap bench: the pipeline timed per stage, against the baseline fit (pipeline/bench/).
#include <algorithm>
#include <cstdio>

#include "pipeline/bench/benchmark.h"
#include "pipeline/io/errors.h"
#include "tools/commands/commands.h"
#include "tools/commands/flags.h"

namespace surfcap::commands {
namespace {

class BenchCommand : public Command {
 public:
  void Register(CLI::App& app) override {
    app_ = app.add_subcommand(
        "bench",
        "Time the pipeline per stage on WP2 at about 1e4, 1e5 and 1e6 vertices, for 1 and all threads, "
        "against\n"
        "the same pipeline on CGAL's default jet-fit traits (the baseline), and compare their results");
    app_->add_option("--sizes", sizes_, "Approximate vertex counts, comma-separated")->capture_default_str();
    app_->add_option("--jet-degree", options_.jet_degree, "Jet degree d")->capture_default_str();
    app_->add_option("--neighbors", options_.neighbours, "k")->capture_default_str();
    app_->add_option("--threads", threads_, "Only this thread count (default: 1 and all cores)");
    app_->add_option("--table", table_, "none or csv: write the per-point table in the timed runs")
        ->capture_default_str();
    app_->add_flag("--no-baseline", no_baseline_, "Skip the baseline runs");
    app_->add_flag("--no-native", no_native_, "Skip the native-fitter runs");
    app_->add_option("--repeat", options_.repeat,
                     "Rounds of every configuration (interleaved); the fastest run of each is reported")
        ->check(CLI::Range(1, 100))
        ->capture_default_str();
    app_->add_option("--json", options_.json_path, "Also write the figures as JSON to this file");
    app_->add_flag("-q,--quiet", options_.quiet, "No progress on stderr");
    // One timed run, in a process of its own: how the bench starts each one (not for users, hidden).
    app_->add_option("--run-one", run_input_)->group("");
    app_->add_option("--run-output", run_output_)->group("");
    app_->add_option("--run-fit", run_fit_)->group("");
  }
  int Run(const std::string&) override {
    options_.sizes.clear();
    const size_t count = std::count(sizes_.begin(), sizes_.end(), ',') + 1;
    for (double s : ParseList(sizes_, count, "--sizes")) {
      if (!(s >= 9 && s <= 1e8)) throw SurfcapError(kExitUsage, "--sizes: each between 9 and 1e8");
      options_.sizes.push_back(static_cast<long>(s));
    }
    if (threads_ >= 0) options_.threads = {threads_};
    if (table_ != "none" && table_ != "csv") throw SurfcapError(kExitUsage, "--table: none or csv");
    options_.table = table_ == "csv";
    options_.baseline = !no_baseline_;
    options_.native = !no_native_;
    if (!run_input_.empty()) {
      const std::string line = RunBenchmarkJob(options_, run_input_, run_output_, run_fit_);
      std::fputs(line.c_str(), stdout);
      return line.rfind("error", 0) == 0 ? kExitInternal : kExitOk;
    }
    std::fputs(RunBenchmark(options_).c_str(), stdout);
    return kExitOk;
  }

 private:
  BenchOptions options_;
  std::string sizes_ = "10000,100000,1000000", table_ = "none", run_input_, run_output_;
  int threads_ = -1, run_fit_ = 0;
  bool no_baseline_ = false, no_native_ = false;
};

}  // namespace

std::unique_ptr<Command> MakeBenchCommand() { return std::make_unique<BenchCommand>(); }

}  // namespace surfcap::commands
