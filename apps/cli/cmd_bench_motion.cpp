// `refinery bench motion DIR --robot URDF [--srdf SRDF] [--group G] [--planner P]
//  [--collision C] [--config F] [--validate-with C] [--jobs N] [--seed N] [--time-limit S]
//  --out OUT [--quiet]`: every MotionBenchMaker-style problem under DIR (motion/motion_bench.h).
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "bench_subcommands.h"
#include "motion/motion_bench.h"
#include "motion_options.h"
#include "progress_bar.h"
#include "refinery/atomic_file.h"

namespace refinery::app {
namespace {

namespace fs = std::filesystem;

struct BenchMotionOptions {
  std::string dir;
  MotionOptionsCommon common;
  int jobs = 1;
  std::string out;
  bool quiet = false;
};

int runBenchMotion(BenchMotionOptions& options) {
  MotionBenchOptions bench;
  bench.query = options.common.query();
  bench.jobs = options.jobs;
  bench.plugin_paths = options.common.pluginPaths();
  const std::vector<MotionBenchProblem> problems = findMotionProblems(options.dir);
  fs::create_directories(options.out);
  ProgressBar bar(std::cerr, static_cast<int>(problems.size()), ProgressBar::isTerminal(stderr),
                  options.quiet);
  int solved = 0;
  bench.on_row = [&](const MotionBenchRow& row, int done, int /*total*/) {
    solved += row.solved ? 1 : 0;
    bar.update(done, std::to_string(solved) + " solved · " + row.problem);
  };
  const auto started = std::chrono::steady_clock::now();
  const std::vector<MotionBenchRow> rows = runMotionBench(problems, bench);
  bar.finish();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  const MotionQuery& q = bench.query;
  const std::string about =
      "Robot `" + q.robot.string() + "`, " + q.planner.plugin + " in " + q.collision.plugin +
      (q.validate_with.empty() ? "" : ", every solution re-checked in " + q.validate_with) + "; " +
      std::to_string(rows.size()) + " problems from `" + options.dir + "` in " +
      ProgressBar::formatSeconds(wall) + " with " + std::to_string(options.jobs) + " jobs on `" +
      benchHostname() + "` (" + std::to_string(std::thread::hardware_concurrency()) +
      " hardware threads), " + benchDateNow() + ".";
  const auto summaries = summarizeMotionBench(rows);
  const fs::path out(options.out);
  writeFileAtomically(out / "problems.csv", motionBenchCsv(rows));
  writeFileAtomically(out / "summary.json", motionSummaryJson(summaries, about));
  writeFileAtomically(out / "summary.md", motionSummaryMarkdown(summaries, about));
  writeFileAtomically(out / "times.svg", motionTimesSvg(rows, "Planning time: " + q.planner.plugin +
                                                                  " in " + q.collision.plugin));
  std::cout << motionSummaryMarkdown(summaries, about)
            << "written: " << (out / "problems.csv").string()
            << ", summary.json, summary.md, times.svg\n";
  for (const MotionBenchRow& row : rows) {
    if (row.status == "bad_input")
      std::cout << "bad input: " << row.problem << ": " << row.message << "\n";
  }
  return kExitOk;
}

}  // namespace

Command addBenchMotionCommand(CLI::App& bench) {
  auto options = std::make_shared<BenchMotionOptions>();
  auto* app = bench.add_subcommand(
      "motion",
      "Plan every MotionBenchMaker-style problem (sceneNNNN.yaml + requestNNNN.yaml, MoveIt's "
      "formats) under DIR and its folders; CSV, summary and plot in OUT");
  app->add_option("dir", options->dir, "Folder of problems (or of folders of them)")
      ->required()
      ->check(CLI::ExistingDirectory);
  options->common.addOptions(*app, /*validate_default=*/"fcl");
  app->add_option("--jobs", options->jobs, "Problems planned at once (default 1)")
      ->check(CLI::PositiveNumber);
  app->add_option("--out", options->out, "Folder for problems.csv, summary.json/.md, times.svg")
      ->required();
  app->add_flag("--quiet", options->quiet, "No progress bar");
  return Command{app, [options] { return runBenchMotion(*options); }};
}

}  // namespace refinery::app
