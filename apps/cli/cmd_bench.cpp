// `refinery bench CONFIG --out DIR [--quick] [--jobs N] [--time-limit S] [--quiet]
// [--shard K/N] [--resume DIR] [--ompl-log DIR]`: the experiments of Chitnis et al. 2016,
// Sec. VI-A (Table I). Writes DIR/bench.json (which bench and shard), DIR/runs.jsonl (line by
// line as runs finish, sorted at the end), DIR/table1.md, DIR/table1.csv, DIR/table1.svg (with
// a `ladder:`, DIR/ladder.csv and DIR/ladder.svg) and the trained weights under DIR/weights/.
// `bench merge`, `bench compare` and `bench motion` are in their own files (bench_subcommands.h).
// With `--html FILE
// --run SYSTEM/SCENARIO/ENV` it benches nothing and writes the browser replay of that one run
// (bench/bench_replay.h).
#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

#include <unistd.h>

#include "bench/bench_config.h"
#include "bench/bench_manifest.h"
#include "bench/bench_ompl_log.h"
#include "bench/bench_outputs.h"
#include "bench/bench_plan.h"
#include "bench/bench_replay.h"
#include "bench/bench_runner.h"
#include "bench/bench_runs_file.h"
#include "bench/bench_shard.h"
#include "bench/bench_table.h"
#include "bench/bench_training.h"
#include "bench_subcommands.h"
#include "command.h"
#include "progress_bar.h"
#include "refinery/atomic_file.h"
#include "refinery/error.h"

namespace refinery::app {
namespace {

namespace fs = std::filesystem;

constexpr int kExitInterrupted = 130;

struct BenchOptions {
  std::string config;
  std::string out;
  bool quick = false;
  int jobs = 0;
  double time_limit = 0.0;
  bool quiet = false;
  std::string html;
  std::string run;
  std::string shard;  ///< "K/N"; empty: the whole plan
  std::string resume;
  std::string ompl_log;
  /// Test-only (hidden): acts as Ctrl-C once this many runs have finished, so that a
  /// test interrupts at a known point instead of after a guessed number of seconds.
  int stop_after = 0;
};

// A signal handler can only reach a flag with static storage. It is set once per Ctrl-C
// and read by the runner; the second Ctrl-C gets the default action (quit at once).
std::atomic<bool> interrupted{false};

extern "C" void onInterrupt(int) {
  interrupted.store(true);
  std::signal(SIGINT, SIG_DFL);
  // write(2) is async-signal-safe; iostreams are not.
  static const char message[] =
      "\ninterrupted: no new runs; waiting for the running ones (Ctrl-C again quits at once)\n";
  const ssize_t written = ::write(STDERR_FILENO, message, sizeof(message) - 1);
  (void)written;
}

/// Restores the previous SIGINT handler when the command ends.
class InterruptGuard {
 public:
  InterruptGuard() { previous_ = std::signal(SIGINT, onInterrupt); }
  ~InterruptGuard() { std::signal(SIGINT, previous_); }
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  void (*previous_)(int) = SIG_DFL;
};

std::string fixed(double value, int precision) {
  std::ostringstream text;
  text << std::fixed << std::setprecision(precision) << value;
  return text.str();
}

/// The runs a resumed folder keeps: those its runs.jsonl finished, if its bench.json is
/// this bench's and this shard's. A folder without either starts afresh.
std::vector<BenchRunRecord> resumedRuns(const fs::path& out, const BenchManifest& manifest,
                                        const BenchConfig& config) {
  const fs::path manifest_file = out / "bench.json";
  if (!fs::exists(manifest_file)) {
    if (fs::exists(out / "runs.jsonl")) BenchManifest::read(manifest_file);  // throws, named
    return {};
  }
  const BenchManifest old = BenchManifest::read(manifest_file);
  std::string key = manifest.differingKey(old);
  if (key.empty() && old.shard != manifest.shard) key = "shard";
  if (!key.empty()) {
    throw Error(manifest_file.string() + ": key '" + key +
                "': the folder holds another bench (or shard) than " + manifest.config +
                "; resume it with the command that started it");
  }
  if (!fs::exists(out / "runs.jsonl")) return {};
  std::vector<BenchRunRecord> kept;
  for (BenchRunRecord& run : readBenchRuns(out / "runs.jsonl", config)) {
    if (run.ran()) kept.push_back(std::move(run));
  }
  return kept;
}

BenchManifest benchManifest(const BenchOptions& options, const BenchConfig& config,
                            BenchShard shard) {
  BenchManifest manifest;
  manifest.config = options.config;
  manifest.config_file = fs::absolute(options.config).lexically_normal().string();
  manifest.fingerprint = benchFingerprint(config);
  manifest.code = benchCodeVersion();
  manifest.quick = options.quick;
  manifest.shard = shard.index;
  manifest.shards = shard.count;
  return manifest;
}

/// The lines below table1.md's table: the command, and how complete the tables are.
std::vector<std::string> benchNotes(const BenchOptions& options, const std::string& out_name,
                                    int jobs, double wall, const BenchOutcome& outcome,
                                    std::size_t kept, BenchShard shard) {
  std::vector<std::string> notes;
  notes.push_back("Command: `refinery bench " + options.config + " --out " + out_name +
                  (options.quick ? " --quick" : "") +
                  (shard.count > 1 ? " --shard " + options.shard : std::string()) + " --jobs " +
                  std::to_string(jobs) + "`; wall time " + ProgressBar::formatSeconds(wall) + "; " +
                  std::to_string(outcome.finished()) + " of " +
                  std::to_string(outcome.runs.size()) + " runs finished" +
                  (kept == 0
                       ? std::string()
                       : " (" + std::to_string(kept) + " of them kept from before, --resume)") +
                  ".");
  if (outcome.stopped)
    notes.push_back("Interrupted (Ctrl-C): the tables cover the finished runs only.");
  if (outcome.timed_out)
    notes.push_back("Cut by --time-limit: the tables cover the finished runs only.");
  if (shard.count > 1) {
    notes.push_back("Shard " + options.shard +
                    " of the bench: the tables cover its runs only (`refinery bench merge` "
                    "joins the shards).");
  }
  return notes;
}

int runBenchCommand(const BenchOptions& options) {
  if (options.config.empty())
    throw Error(
        "bench: the bench CONFIG is required (or: bench merge, bench compare, bench motion)");
  if (!options.resume.empty() && !options.out.empty() &&
      fs::path(options.resume) != fs::path(options.out)) {
    throw Error("bench: --resume " + options.resume + " and --out " + options.out +
                " name two folders; --resume DIR continues the bench in DIR");
  }
  const std::string out_name = options.resume.empty() ? options.out : options.resume;
  if (out_name.empty()) throw Error("bench: --out DIR (or --resume DIR) is required");
  BenchConfig config = BenchConfig::load(options.config);
  if (options.quick) config = config.quickVersion();
  if (!options.html.empty() || !options.run.empty()) {
    if (options.html.empty() || options.run.empty())
      throw ConfigError("--html and --run go together: --html FILE --run SYSTEM/SCENARIO/ENV");
    const BenchRunChoice choice = parseBenchRunChoice(options.run, config);
    writeFileAtomically(options.html, benchRunReplay(config, makeBenchPlan(config), choice,
                                                     fs::path(out_name) / "weights"));
    std::cout << "wrote " << options.html << ": the replay of run " << options.run << "\n";
    return kExitOk;
  }
  const BenchShard shard = options.shard.empty() ? BenchShard{} : parseBenchShard(options.shard);
  const BenchPlan plan = benchShardPlan(config, makeBenchPlan(config), shard);
  const int jobs = options.jobs > 0
                       ? options.jobs
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const fs::path out = out_name;
  const BenchManifest manifest = benchManifest(options, config, shard);
  std::vector<BenchRunRecord> kept;
  if (!options.resume.empty()) kept = resumedRuns(out, manifest, config);
  fs::create_directories(out);
  writeFileAtomically(out / "bench.json", manifest.json());
  const fs::path runs_path = out / "runs.jsonl";
  {
    // A resumed folder's log starts with the runs it keeps; new ones are appended.
    std::string jsonl;
    for (const BenchRunRecord& run : kept) jsonl += run.jsonLine() + "\n";
    writeFileAtomically(runs_path, jsonl);
  }
  std::ofstream runs_log(runs_path, std::ios::app);
  if (!runs_log) throw Error(runs_path.string() + ": cannot write");

  int trainings_total = 0;
  for (const BenchBatch& batch : plan.batches) trainings_total += batch.train ? 1 : 0;
  std::cerr << "bench " << options.config << (options.quick ? " (--quick)" : "") << ": "
            << config.systems.size() << " systems x " << config.scenarios.size() << " scenarios x "
            << config.environments << " environments = " << plan.runs() << " runs"
            << (shard.count > 1 ? " in shard " + options.shard : std::string()) << ", "
            << trainings_total << " training batches, " << jobs << " jobs"
            << (kept.empty() ? std::string()
                             : "; resuming: " + std::to_string(kept.size()) + " runs kept")
            << "\n";

  interrupted.store(false);
  InterruptGuard guard;
  ProgressBar bar(std::cerr, static_cast<int>(plan.runs()), ProgressBar::isTerminal(stderr),
                  options.quiet);
  int done = 0, solved = 0, trained = 0;
  for (const BenchRunRecord& run : kept) {
    ++done;
    solved += run.solved ? 1 : 0;
  }
  auto status = [&] {
    return "solved " + std::to_string(solved) + "/" + std::to_string(done) + " · trained " +
           std::to_string(trained) + "/" + std::to_string(trainings_total) + " batches";
  };
  bar.update(0, status());

  BenchRunOptions run_options;
  run_options.jobs = jobs;
  run_options.deadline = Deadline::in(options.time_limit);
  run_options.stop = &interrupted;
  run_options.weights_dir = out / "weights";
  run_options.finished = kept;
  run_options.reuse_weights = !options.resume.empty();
  int new_runs = 0;
  BenchCallbacks callbacks;
  callbacks.on_run = [&](const BenchRunRecord& run) {
    runs_log << run.jsonLine() << '\n' << std::flush;  // nothing finished is lost
    ++done;
    solved += run.solved ? 1 : 0;
    bar.update(done, status());
    if (options.stop_after > 0 && ++new_runs == options.stop_after) interrupted.store(true);
  };
  callbacks.on_training = [&](const BenchTrainingRecord& training) {
    trained += training.finished ? 1 : 0;
    bar.update(done, status());
  };
  const auto start = std::chrono::steady_clock::now();
  const BenchOutcome outcome = runBench(config, plan, run_options, callbacks);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  bar.finish();
  runs_log.close();

  const std::size_t not_run = outcome.runs.size() - outcome.finished();
  BenchOutputText text;
  text.config = options.config;
  text.quick = options.quick;
  text.notes = benchNotes(options, out_name, jobs, wall, outcome, kept.size(), shard);
  writeBenchOutputs(out, config, outcome.runs, text);
  const bool wrote_training = writeBenchTraining(out, config, outcome.trainings);
  if (!options.ompl_log.empty()) {
    BenchOmplLogInfo info{options.config, benchHostname(), benchDateNow(), wall};
    writeBenchOmplLogs(options.ompl_log, config, outcome.runs, info);
  }
  const std::vector<BenchTableRow> rows = benchTable(config, outcome.runs);

  std::cout << "bench " << options.config << ": " << outcome.finished() << "/"
            << outcome.runs.size() << " runs in " << ProgressBar::formatSeconds(wall) << " with "
            << jobs << " jobs\n";
  for (const BenchTableRow& row : rows) {
    std::cout << "  " << std::left << std::setw(5) << row.system << " scenario " << row.scenario
              << ": solved " << std::right << std::setw(6) << fixed(row.solved_pct, 1) << "%"
              << "  avg MP calls " << (row.avg_mp_calls ? fixed(*row.avg_mp_calls, 2) : "-")
              << "  (" << row.n_envs << " envs)\n";
  }
  if (!config.validate_with.empty()) {
    std::size_t solved = 0, passed = 0;
    for (const BenchRunRecord& run : outcome.runs) {
      if (!run.validated) continue;
      ++solved;
      passed += *run.validated ? 1 : 0;
    }
    std::cout << "  re-checked in " << config.validate_with << ": " << passed << " of " << solved
              << " solved runs collision-free (runs.jsonl: validated, validation)\n";
  }
  std::cout << "  wrote " << (out / "table1.md").string() << ", table1.csv, table1.svg, runs.jsonl"
            << (config.ladder.scenarios.empty() ? "" : ", ladder.csv, ladder.svg")
            << (wrote_training ? ", training.csv, training.svg" : "") << "\n";
  if (outcome.stopped) {
    std::cout << "interrupted: " << not_run
              << " runs not run; the tables are from the finished runs\n";
    return kExitInterrupted;
  }
  if (outcome.timed_out || not_run > 0) {
    std::cout << "--time-limit reached: " << not_run
              << " runs not run; the tables are from the finished runs\n";
    return kExitNoSolution;
  }
  return kExitOk;
}

const RegisterCommand registration(50, [](CLI::App& root) {
  auto options = std::make_shared<BenchOptions>();
  auto* app = root.add_subcommand(
      "bench", "Run the paper's experiments (Table I): systems x scenarios x test environments");
  // Not ->required(): `bench merge` and `bench compare` have no config (checked when run).
  app->add_option("config", options->config,
                  "Bench config (YAML), e.g. examples/bench/table1.yaml");
  app->add_option("--out", options->out,
                  "Output folder: table1.md, table1.csv, table1.svg, runs.jsonl, bench.json, "
                  "weights/ (and training.csv, training.svg with learning systems)");
  app->add_flag("--quick", options->quick,
                "The config's quick numbers (a few environments, short training): a smoke test");
  app->add_option("--jobs", options->jobs, "Worker threads (default: the hardware threads)")
      ->check(CLI::PositiveNumber);
  app->add_option("--time-limit", options->time_limit,
                  "Bound the whole bench, in seconds; unfinished runs are reported as not run")
      ->check(CLI::NonNegativeNumber);
  app->add_flag("--quiet", options->quiet, "No progress bar");
  app->add_option("--html", options->html,
                  "Bench nothing: write the browser replay of the run --run names into this file "
                  "(a learning system's weights come from --out's weights/)");
  app->add_option("--run", options->run,
                  "The run --html replays: SYSTEM/SCENARIO/ENV, e.g. L/5/0 or L/hanoi_3/0");
  app->add_option("--shard", options->shard,
                  "Run only the K-th of N disjoint parts (whole batches), e.g. 2/4; "
                  "`bench merge` joins them");
  app->add_option("--resume", options->resume,
                  "Continue the bench in this folder: run only what its runs.jsonl lacks");
  app->add_option("--ompl-log", options->ompl_log,
                  "Also write OMPL benchmark logs here (one per scenario) for "
                  "ompl_benchmark_statistics and Planner Arena");
  app->add_option("--stop-after", options->stop_after)
      ->group("")  // for the tests: stop as Ctrl-C does after this many runs
      ->check(CLI::PositiveNumber);
  const Command merge = addBenchMergeCommand(*app);
  const Command compare = addBenchCompareCommand(*app);
  const Command motion = addBenchMotionCommand(*app);
  return Command{app, [options, merge, compare, motion] {
                   if (merge.app->parsed()) return merge.run();
                   if (compare.app->parsed()) return compare.run();
                   if (motion.app->parsed()) return motion.run();
                   return runBenchCommand(*options);
                 }};
});

}  // namespace
}  // namespace refinery::app
