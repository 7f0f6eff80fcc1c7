// `refinery bench CONFIG --out DIR [--quick] [--jobs N] [--time-limit S] [--quiet]`: the
// experiments of Chitnis et al. 2016, Sec. VI-A (Table I). Writes DIR/runs.jsonl (line by line as
// runs finish, sorted at the end), DIR/table1.md, DIR/table1.csv, DIR/table1.svg and the
// trained weights under DIR/weights/. With `--html FILE --run SYSTEM/SCENARIO/ENV` it benches
// nothing and writes the browser replay of that one run (bench/bench_replay.h).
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
#include "bench/bench_plan.h"
#include "bench/bench_plot.h"
#include "bench/bench_replay.h"
#include "bench/bench_runner.h"
#include "bench/bench_table.h"
#include "command.h"
#include "progress_bar.h"
#include "refinery/atomic_file.h"
#include "refinery/error.h"

namespace refinery::cli {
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

int runBenchCommand(const BenchOptions& options) {
  BenchConfig config = BenchConfig::load(options.config);
  if (options.quick) config = config.quickVersion();
  const BenchPlan plan = makeBenchPlan(config);
  if (!options.html.empty() || !options.run.empty()) {
    if (options.html.empty() || options.run.empty())
      throw ConfigError("--html and --run go together: --html FILE --run SYSTEM/SCENARIO/ENV");
    const BenchRunChoice choice = parseBenchRunChoice(options.run, config);
    writeFileAtomically(options.html,
                        benchRunReplay(config, plan, choice, fs::path(options.out) / "weights"));
    std::cout << "wrote " << options.html << ": the replay of run " << options.run << "\n";
    return kExitOk;
  }
  const int jobs = options.jobs > 0
                       ? options.jobs
                       : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const fs::path out = options.out;
  fs::create_directories(out);
  const fs::path runs_path = out / "runs.jsonl";
  std::ofstream runs_log(runs_path, std::ios::trunc);
  if (!runs_log) throw Error(runs_path.string() + ": cannot write");

  int trainings_total = 0;
  for (const BenchBatch& batch : plan.batches) trainings_total += batch.train ? 1 : 0;
  std::cerr << "bench " << options.config << (options.quick ? " (--quick)" : "") << ": "
            << config.systems.size() << " systems x " << config.scenarios.size() << " scenarios x "
            << config.environments << " environments = " << plan.runs() << " runs, "
            << trainings_total << " training batches, " << jobs << " jobs\n";

  interrupted.store(false);
  InterruptGuard guard;
  ProgressBar bar(std::cerr, static_cast<int>(plan.runs()), ProgressBar::isTerminal(stderr),
                  options.quiet);
  int done = 0, solved = 0, trained = 0;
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
  BenchCallbacks callbacks;
  callbacks.on_run = [&](const BenchRunRecord& run) {
    runs_log << run.jsonLine() << '\n' << std::flush;  // nothing finished is lost
    ++done;
    solved += run.solved ? 1 : 0;
    bar.update(done, status());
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

  // The sorted files, from the finished runs (and "not_run" lines for the others).
  std::string jsonl;
  for (const BenchRunRecord& run : outcome.runs) jsonl += run.jsonLine() + "\n";
  writeFileAtomically(runs_path, jsonl);

  const std::size_t not_run = outcome.runs.size() - outcome.finished();
  std::vector<std::string> notes;
  notes.push_back("Command: `refinery bench " + options.config + " --out " + options.out +
                  (options.quick ? " --quick" : "") + " --jobs " + std::to_string(jobs) +
                  "`; wall time " + ProgressBar::formatSeconds(wall) + "; " +
                  std::to_string(outcome.finished()) + " of " +
                  std::to_string(outcome.runs.size()) + " runs finished.");
  if (outcome.stopped)
    notes.push_back("Interrupted (Ctrl-C): the tables cover the finished runs only.");
  if (outcome.timed_out)
    notes.push_back("Cut by --time-limit: the tables cover the finished runs only.");
  const std::vector<BenchTableRow> rows = benchTable(config, outcome.runs);
  writeFileAtomically(out / "table1.md",
                      "# Table I (refinery bench)\n\n" + benchTableMarkdown(config, rows, notes));
  writeFileAtomically(out / "table1.csv", benchTableCsv(rows));
  writeFileAtomically(
      out / "table1.svg",
      benchPlotSvg(config, rows,
                   "Table I: " + options.config + (options.quick ? " (--quick)" : "") + ", " +
                       std::to_string(config.environments) + " environments per scenario"));

  std::cout << "bench " << options.config << ": " << outcome.finished() << "/"
            << outcome.runs.size() << " runs in " << ProgressBar::formatSeconds(wall) << " with "
            << jobs << " jobs\n";
  for (const BenchTableRow& row : rows) {
    std::cout << "  " << std::left << std::setw(5) << row.system << " scenario " << row.scenario
              << ": solved " << std::right << std::setw(6) << fixed(row.solved_pct, 1) << "%"
              << "  avg MP calls " << (row.avg_mp_calls ? fixed(*row.avg_mp_calls, 2) : "-")
              << "  (" << row.n_envs << " envs)\n";
  }
  std::cout << "  wrote " << (out / "table1.md").string()
            << ", table1.csv, table1.svg, runs.jsonl\n";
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
  app->add_option("config", options->config, "Bench config (YAML), e.g. examples/bench/table1.yaml")
      ->required();
  app->add_option("--out", options->out,
                  "Output folder: table1.md, table1.csv, table1.svg, runs.jsonl, weights/")
      ->required();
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
  app->add_option("--run", options->run, "The run --html replays: SYSTEM/SCENARIO/ENV, e.g. L/5/0");
  return Command{app, [options] { return runBenchCommand(*options); }};
});

}  // namespace
}  // namespace refinery::cli
