#include "bench/bench_runner.h"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <tuple>

#include "refinery/learning/trainer.h"
#include "refinery/path_length.h"
#include "refinery/pipeline.h"
#include "refinery/plugin_loader.h"
#include "run_output.h"

namespace refinery::app {

namespace fs = std::filesystem;

std::size_t BenchOutcome::finished() const {
  std::size_t count = 0;
  for (const BenchRunRecord& run : runs) count += run.ran() ? 1 : 0;
  return count;
}

namespace {

struct Task {
  bool train = false;  ///< train the batch (else: run one environment of it)
  std::size_t batch = 0;
  std::size_t slot = 0;  ///< index into the batch's environments (for a run)
};

/// The shared state of the workers; every member is guarded by `mutex`.
class BenchScheduler {
 public:
  BenchScheduler(const BenchConfig& config, const BenchPlan& plan, const BenchRunOptions& options,
                 const BenchCallbacks& callbacks)
      : config_(config), plan_(plan), options_(options), callbacks_(callbacks) {
    runs_.resize(plan.batches.size());
    pending_.resize(plan.batches.size());
    trainings_.resize(plan.batches.size());
    weights_.resize(plan.batches.size());
    std::map<std::tuple<std::size_t, BenchScenario, int>, const BenchRunRecord*> finished;
    for (const BenchRunRecord& run : options.finished) {
      if (run.ran()) finished[{run.system_index, run.scenario, run.environment}] = &run;
    }
    // Trainings first, so that their environments are ready early; then the runs of the
    // systems that do not learn.
    for (std::size_t b = 0; b < plan.batches.size(); ++b) {
      const BenchBatch& batch = plan.batches[b];
      const BenchSystem& system = config.systems[batch.system];
      for (int env : batch.environments) {
        BenchRunRecord record;
        record.system = system.name;
        record.system_index = batch.system;
        record.scenario = batch.scenario;
        record.environment = env;
        record.env_seed = benchEnvironmentSeed(config.seed, batch.scenario, env);
        record.batch = batch.batch;
        const auto done = finished.find({batch.system, batch.scenario, env});
        const bool kept = done != finished.end() && done->second->env_seed == record.env_seed;
        runs_[b].push_back(kept ? *done->second : record);
        pending_[b].push_back(!kept);
      }
      if (batch.train) {
        BenchTrainingRecord& training = trainings_[b];
        training.system = system.name;
        training.scenario = batch.scenario;
        training.batch = batch.batch;
        training.seed = batch.training_seed;
        if (std::find(pending_[b].begin(), pending_[b].end(), true) == pending_[b].end()) continue;
        const fs::path weights =
            benchWeightsFile(options.weights_dir, system.name, batch.scenario, batch.batch);
        if (options.reuse_weights && fs::is_regular_file(weights)) {
          training.finished = true;
          training.weights_file = weights_[b] = weights.string();
          queueRuns(b, /*front=*/false);
        } else {
          ready_.push_back(Task{true, b, 0});
        }
      }
    }
    for (std::size_t b = 0; b < plan.batches.size(); ++b) {
      if (!plan.batches[b].train) queueRuns(b, /*front=*/false);
    }
  }

  void work() {
    std::map<std::string, std::unique_ptr<PluginLoader>> loaders;
    while (true) {
      Task task;
      {
        std::unique_lock<std::mutex> lock(mutex_);
        while (true) {
          if (failure_) return;
          if (options_.stop != nullptr && options_.stop->load()) {
            stopped_ = true;
            cv_.notify_all();
            return;
          }
          if (options_.deadline.expired()) {
            if (!ready_.empty() || training_running_ > 0) timed_out_ = true;
            cv_.notify_all();
            return;
          }
          if (!ready_.empty()) break;
          if (training_running_ == 0) return;  // nothing left anywhere
          cv_.wait_for(lock, std::chrono::milliseconds(100));
        }
        task = ready_.front();
        ready_.pop_front();
        if (task.train) ++training_running_;
      }
      try {
        if (task.train) {
          train(task, loaders);
        } else {
          run(task, loaders);
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex_);
        if (!failure_) failure_ = std::current_exception();
        if (task.train) --training_running_;
        cv_.notify_all();
        return;
      }
    }
  }

  BenchOutcome outcome() {
    if (failure_) std::rethrow_exception(failure_);
    BenchOutcome outcome;
    for (const auto& batch : runs_)
      outcome.runs.insert(outcome.runs.end(), batch.begin(), batch.end());
    sortBenchRuns(outcome.runs);
    for (std::size_t b = 0; b < plan_.batches.size(); ++b) {
      if (plan_.batches[b].train) outcome.trainings.push_back(trainings_[b]);
    }
    outcome.stopped = stopped_;
    outcome.timed_out = timed_out_;
    return outcome;
  }

 private:
  /// The runs of batch `b` still to do, in slot order, at the back or the front of the queue.
  void queueRuns(std::size_t b, bool front) {
    std::vector<Task> tasks;
    for (std::size_t slot = 0; slot < pending_[b].size(); ++slot) {
      if (pending_[b][slot]) tasks.push_back(Task{false, b, slot});
    }
    if (front) {
      ready_.insert(ready_.begin(), tasks.begin(), tasks.end());
    } else {
      ready_.insert(ready_.end(), tasks.begin(), tasks.end());
    }
  }

  PluginLoader& loaderFor(const RunConfig& run,
                          std::map<std::string, std::unique_ptr<PluginLoader>>& loaders) {
    std::string key;
    for (const fs::path& path : run.plugin_paths) key += path.string() + "\n";
    auto& loader = loaders[key];
    if (!loader) {
      PluginLoader::Options loader_options;
      loader_options.paths = run.plugin_paths;
      loader = std::make_unique<PluginLoader>(loader_options);
      if (options_.prepare_loader) options_.prepare_loader(*loader);
    }
    return *loader;
  }

  void train(const Task& task, std::map<std::string, std::unique_ptr<PluginLoader>>& loaders) {
    const BenchBatch& batch = plan_.batches[task.batch];
    const BenchSystem& system = config_.systems[batch.system];
    RunConfig run = config_.systemConfig(system, batch.scenario);
    run.weights.clear();  // from theta = 0, as the paper
    Pipeline pipeline(run, loaderFor(run, loaders));
    Trainer trainer(pipeline);
    const TrainingResult result = trainer.train(batch.training_seed, options_.deadline);

    std::string weights_file;
    if (!result.timed_out) {
      fs::create_directories(options_.weights_dir);
      const fs::path file =
          benchWeightsFile(options_.weights_dir, system.name, batch.scenario, batch.batch);
      WeightsFile weights = result.weights;
      weights.config = config_.systemConfigPath(system, batch.scenario).string();
      weights.write(file);
      weights_file = file.string();
    }

    std::lock_guard<std::mutex> lock(mutex_);
    --training_running_;
    BenchTrainingRecord& record = trainings_[task.batch];
    record.problems = run.training.problems;
    record.problems_done = result.problems_done;
    record.finished = !result.timed_out;
    record.wall_time_s = result.wall_time_s;
    record.weights_file = weights_file;
    record.episodes = result.episodes;
    weights_[task.batch] = weights_file;
    if (result.timed_out) {
      timed_out_ = true;
    } else {
      queueRuns(task.batch, /*front=*/true);  // a finished training should not wait
    }
    if (callbacks_.on_training) callbacks_.on_training(record);
    cv_.notify_all();
  }

  void run(const Task& task, std::map<std::string, std::unique_ptr<PluginLoader>>& loaders) {
    const BenchBatch& batch = plan_.batches[task.batch];
    const BenchSystem& system = config_.systems[batch.system];
    RunConfig run = config_.systemConfig(system, batch.scenario);
    if (batch.train) {
      std::lock_guard<std::mutex> lock(mutex_);
      run.weights = weights_[task.batch];
    }
    BenchRunRecord record = runs_[task.batch][task.slot];  // identity fields (read-only)
    Pipeline pipeline(run, loaderFor(run, loaders));
    const std::unique_ptr<DomainProblem> problem = pipeline.problem(record.env_seed);
    const RunOutcome outcome = pipeline.run(*problem, record.env_seed, options_.deadline);
    const bool cut = !outcome.solved && options_.deadline.expired();
    std::optional<RunValidation> validation;
    if (outcome.solved && !config_.validate_with.empty())
      validation = validateRun(pipeline, *problem, outcome, config_.validate_with);

    std::lock_guard<std::mutex> lock(mutex_);
    if (cut) {
      timed_out_ = true;
      return;  // stays "not_run"
    }
    record.status = toString(outcome.status);
    record.solved = outcome.solved;
    record.mp_calls = outcome.final_refinement.mp_calls;
    record.total_mp_calls = outcome.all_refinements.mp_calls;
    record.mp_time_s = outcome.final_refinement.mp_time_s;
    record.wall_time_s = outcome.wall_time_s;
    record.task_plans = outcome.task_plans;
    record.plan_length = outcome.plan.size();
    record.straight_checks = outcome.final_refinement.straight_checks;
    record.collision_checks = outcome.final_refinement.collision_checks;
    for (const Trajectory& t : outcome.trajectories) {
      if (!t.start) continue;
      const PathLength p = pathLength(t, t.start->robot.model());
      record.paths.push_back({t.phase, t.group, p.length, p.straight});
    }
    if (validation) {
      record.validated = validation->validated;
      record.validation = validation->validated ? "" : validation->detail;
    }
    runs_[task.batch][task.slot] = record;
    if (callbacks_.on_run) callbacks_.on_run(record);
  }

  const BenchConfig& config_;
  const BenchPlan& plan_;
  const BenchRunOptions& options_;
  const BenchCallbacks& callbacks_;

  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Task> ready_;
  int training_running_ = 0;
  std::vector<std::vector<BenchRunRecord>> runs_;  ///< by batch, by slot
  std::vector<std::vector<bool>> pending_;         ///< by batch, by slot: still to run
  std::vector<BenchTrainingRecord> trainings_;     ///< by batch (learning batches)
  std::vector<std::string> weights_;               ///< by batch: its trained weights file
  bool stopped_ = false;
  bool timed_out_ = false;
  std::exception_ptr failure_;
};

}  // namespace

fs::path benchWeightsFile(const fs::path& weights_dir, const std::string& system,
                          const BenchScenario& scenario, int batch) {
  std::string stem = system;
  for (char& c : stem) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return weights_dir /
         (stem + "_" + scenario.fileStem() + "_batch" + std::to_string(batch) + ".yaml");
}

BenchOutcome runBench(const BenchConfig& config, const BenchPlan& plan,
                      const BenchRunOptions& options, const BenchCallbacks& callbacks) {
  BenchScheduler scheduler(config, plan, options, callbacks);
  const int jobs = std::max(1, options.jobs);
  std::vector<std::thread> workers;
  for (int j = 0; j < jobs; ++j) workers.emplace_back([&scheduler] { scheduler.work(); });
  for (std::thread& worker : workers) worker.join();
  return scheduler.outcome();
}

}  // namespace refinery::app
