// refinery.run, refinery.train and refinery.bench: the CLI's `run`, `train` and `bench`
// without the printing. Each drives the same Pipeline, Trainer and bench runner the CLI
// does and returns the same fields (run: runJson, the JSON of `run --json`), with the GIL
// released while it works and Ctrl-C stopping it at the cancel points of interrupt.h.
#include <filesystem>
#include <optional>
#include <string>

#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "bench/bench_config.h"
#include "bench/bench_outputs.h"
#include "bench/bench_plan.h"
#include "bench/bench_runner.h"
#include "bench/bench_table.h"
#include "bindings.h"
#include "interrupt.h"
#include "python_sampler.h"
#include "refinery/atomic_file.h"
#include "refinery/deadline.h"
#include "refinery/learning/trainer.h"
#include "refinery/pipeline.h"
#include "refinery/plugin_loader.h"
#include "run_output.h"
#include "run_problem.h"
#include "yaml_python.h"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace refinery::python {

using namespace refinery::app;  // the applications' library: the run JSON, the bench, the replay

namespace {

/// A loader as the CLI makes one for `config` (its plugin_paths first), with the Python
/// samplers registered in front.
std::unique_ptr<PluginLoader> loaderFor(const RunConfig& config,
                                        const std::vector<RegisteredSampler>& samplers) {
  PluginLoader::Options options;
  options.paths = config.plugin_paths;
  auto loader = std::make_unique<PluginLoader>(options);
  addRegisteredSamplers(*loader, samplers);
  return loader;
}

/// `refinery run CONFIG [--seed N] [--time-limit S] [--weights W] [--html FILE]
/// [--validate-with PLUGIN] --json FILE`, as data. The replay is cmd_run.cpp's: the same page,
/// subtitle and atomic write.
py::object run(const LoadedConfig& loaded, std::optional<std::uint64_t> seed_option,
               double time_limit, const std::optional<std::string>& weights,
               const std::optional<std::string>& html,
               const std::optional<std::string>& validate_with) {
  const std::vector<RegisteredSampler> samplers = registeredSamplers();
  std::string json;
  {
    SigintGuard guard;
    py::gil_scoped_release release;
    const Deadline deadline = Deadline::in(time_limit);  // counts loading too, as in the CLI
    RunConfig config = weights ? loaded.forTraining() : loaded.forRun();
    if (weights) config.weights = *weights;
    const auto loader = loaderFor(config, samplers);
    InterruptObserver cancel_points;  // Ctrl-C stops the run at these
    RunRequest request;
    request.seed = seed_option;
    if (validate_with) request.validate_with = *validate_with;
    request.record_samples = html.has_value();
    request.observer = &cancel_points;
    request.config_label = loaded.file.string();
    ProblemRun run(config, *loader, request, deadline);
    json = run.json().dump();
    if (html) writeFileAtomically(*html, run.replayHtml());
  }
  return jsonToPython(json);
}

/// `refinery train CONFIG --out WEIGHTS [--seed N] [--time-limit S]`; `progress` is
/// called after every training problem with what the CLI's progress bar shows.
/// What refinery.train returns (needs the GIL).
py::dict trainingAnswer(const TrainingResult& result, std::uint64_t seed,
                        const std::optional<std::string>& out) {
  py::dict answer;
  answer["seed"] = seed;
  answer["problems_done"] = result.problems_done;
  answer["timed_out"] = result.timed_out;
  py::list episodes, rewards;
  for (const EpisodeRecord& e : result.episodes) {
    py::dict episode;
    episode["problem"] = e.problem;
    episode["reward"] = e.reward;
    episode["rewards"] = e.rewards;
    episode["resamples"] = e.resamples;
    episode["mp_calls"] = e.mp_calls;
    episode["valid"] = e.valid;  // the plan refined completely at some point of the episode
    episodes.append(episode);
    rewards.append(e.reward);
  }
  answer["episodes"] = episodes;
  answer["rewards"] = rewards;  // R(xi) of every episode, in order: the reward trace
  answer["stats"] = jsonToPython(app::statsJson(result.stats).dump());
  answer["updates"] = result.updates;
  answer["wall_time_s"] = result.wall_time_s;
  answer["warm_start_fits"] = result.warm_start_fits;  // empty without training.warm_start
  answer["first_quarter_mean_reward"] = result.firstQuarterMeanReward();
  answer["last_quarter_mean_reward"] = result.lastQuarterMeanReward();
  py::dict weights;
  for (const auto& [key, node] : result.weights.samplers) weights[py::str(key)] = fromYaml(node);
  answer["weights"] = weights;
  answer["out"] = out ? py::object(py::str(*out)) : py::object(py::none());
  return answer;
}

/// `refinery train CONFIG --out WEIGHTS [--seed N] [--time-limit S]`; `progress` is
/// called after every training problem with what the CLI's progress bar shows.
py::object train(const LoadedConfig& loaded, const std::optional<std::string>& out,
                 std::optional<std::uint64_t> seed_option, double time_limit,
                 const std::function<void(py::dict)>& progress) {
  const std::vector<RegisteredSampler> samplers = registeredSamplers();
  py::object answer;
  {
    SigintGuard guard;
    py::gil_scoped_release release;
    // As `refinery train`: the weights file may not exist yet, and training starts from
    // theta = 0.
    RunConfig config = loaded.forTraining();
    config.weights.clear();
    const auto loader = loaderFor(config, samplers);
    Pipeline pipeline(config, *loader);
    Trainer trainer(pipeline);
    const std::uint64_t seed = seed_option.value_or(config.seed);
    // Declared after the pipeline, so destroyed before it: the weights' YAML nodes may have
    // been made by plugin code, which must still be loaded when they go.
    const TrainingResult result =
        trainer.train(seed, Deadline::in(time_limit), [&](const TrainingProgress& p) {
          if (progress) {
            py::gil_scoped_acquire gil;
            py::dict report;
            report["problems_done"] = p.problems_done;
            report["problems_total"] = p.problems_total;
            report["resamples"] = p.resamples;
            report["recent_mean_reward"] = p.recent_mean_reward;
            report["recent_episodes"] = p.recent_episodes;
            progress(report);
          }
          // The cancel point: the Trainer's only hook between problems. The problem that
          // was running when Ctrl-C came is finished and reported first (the CLI's train
          // has no handler: it dies at once, mid-problem).
          SigintGuard::check();
        });
    if (out) {
      WeightsFile weights = result.weights;
      weights.config = loaded.file.string();
      weights.write(*out);
    }
    py::gil_scoped_acquire gil;
    answer = trainingAnswer(result, seed, out);
  }
  return answer;
}

/// `refinery bench CONFIG --out DIR [--quick] [--jobs N] [--time-limit S]`: writes the
/// same runs.jsonl, table1.md, table1.csv and table1.svg (bench_outputs.h) and returns Table I's
/// rows. Ctrl-C schedules no new run (as in the CLI), then raises KeyboardInterrupt.
py::object bench(const std::string& file, const std::string& out, bool quick, int jobs,
                 double time_limit) {
  const std::vector<RegisteredSampler> samplers = registeredSamplers();
  std::vector<BenchTableRow> rows;
  bool stopped = false;
  {
    SigintGuard guard;
    py::gil_scoped_release release;
    BenchConfig config = BenchConfig::load(file);
    if (quick) config = config.quickVersion();
    const BenchPlan plan = makeBenchPlan(config);
    fs::create_directories(out);
    BenchRunOptions options;
    options.jobs = std::max(1, jobs);
    options.deadline = Deadline::in(time_limit);
    options.stop = SigintGuard::flag();
    options.weights_dir = fs::path(out) / "weights";
    options.prepare_loader = [&samplers](PluginLoader& loader) {
      addRegisteredSamplers(loader, samplers);
    };
    const BenchOutcome outcome = runBench(config, plan, options);
    BenchOutputText text;  // the plot's title names the config as given, as the CLI's
    text.config = file;
    text.quick = quick;
    text.notes = {"refinery.bench('" + file + "', out='" + out + "'" +
                  (quick ? ", quick=True" : "") + ", jobs=" + std::to_string(options.jobs) +
                  "): " + std::to_string(outcome.finished()) + " of " +
                  std::to_string(outcome.runs.size()) + " runs finished."};
    if (outcome.stopped)
      text.notes.push_back("Interrupted (Ctrl-C): the tables cover the finished runs only.");
    if (outcome.timed_out)
      text.notes.push_back("Cut by the time limit: the tables cover the finished runs only.");
    // runs.jsonl, table1.md, table1.csv and table1.svg: the files of `refinery bench`.
    writeBenchOutputs(out, config, outcome.runs, text);
    rows = benchTable(config, outcome.runs);
    stopped = outcome.stopped;
  }
  if (stopped) throw Interrupted{};
  auto optional = [](const std::optional<double>& v) {
    return v ? py::object(py::float_(*v)) : py::object(py::none());
  };
  py::list answer;
  for (const BenchTableRow& row : rows) {
    py::dict r;
    r["system"] = row.system;
    // A number stays an int, as before names existed; a named scenario is its name.
    r["scenario"] = row.scenario.named() ? py::object(py::str(row.scenario.text()))
                                         : py::object(py::int_(row.scenario.number()));
    r["n_envs"] = row.n_envs;
    r["not_run"] = row.not_run;
    r["solved"] = row.solved;
    r["solved_pct"] = row.solved_pct;
    r["n_averaged"] = row.n_averaged;
    r["avg_mp_time_s"] = optional(row.avg_mp_time_s);
    r["avg_mp_calls"] = optional(row.avg_mp_calls);
    r["ci95_mp_calls"] = optional(row.ci95_mp_calls);
    r["median_wall_s"] = optional(row.median_wall_s);
    r["avg_plan_length"] = optional(row.avg_plan_length);
    answer.append(r);
  }
  return std::move(answer);
}

}  // namespace

void bindRun(py::module_& m) {
  m.def("run", &run, py::arg("config"), py::arg("seed") = py::none(), py::arg("time_limit") = 0.0,
        py::arg("weights") = py::none(), py::arg("html") = py::none(),
        py::arg("validate_with") = py::none());
  m.def("train", &train, py::arg("config"), py::arg("out") = py::none(),
        py::arg("seed") = py::none(), py::arg("time_limit") = 0.0, py::arg("progress") = nullptr);
  m.def("bench", &bench, py::arg("config"), py::arg("out"), py::arg("quick") = false,
        py::arg("jobs") = 1, py::arg("time_limit") = 0.0);
}

}  // namespace refinery::python
