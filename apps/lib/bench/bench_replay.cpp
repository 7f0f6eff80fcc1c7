#include "bench/bench_replay.h"

#include <algorithm>
#include <memory>

#include "bench/bench_runner.h"
#include "pictures/replay/replay_page.h"
#include "pictures/replay/sample_recorder.h"
#include "refinery/error.h"
#include "refinery/pipeline.h"
#include "refinery/plugin_loader.h"

namespace refinery::app {

namespace fs = std::filesystem;

namespace {

int parseNumber(const std::string& text, const std::string& what, const std::string& whole) {
  std::size_t used = 0;
  int value = -1;
  try {
    value = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw ConfigError("--run '" + whole + "': " + what + " '" + text + "' is not a number");
  return value;
}

}  // namespace

BenchRunChoice parseBenchRunChoice(const std::string& text, const BenchConfig& config) {
  const std::size_t last = text.rfind('/');
  const std::size_t middle =
      last == std::string::npos || last == 0 ? std::string::npos : text.rfind('/', last - 1);
  if (middle == std::string::npos)
    throw ConfigError("--run '" + text + "': expected SYSTEM/SCENARIO/ENV, e.g. " +
                      (config.systems.empty() ? std::string("B") : config.systems[0].name) + "/" +
                      (config.scenarios.empty() ? "1" : config.scenarios[0].text()) + "/0");
  BenchRunChoice choice;
  choice.system = text.substr(0, middle);
  const std::string scenario = text.substr(middle + 1, last - middle - 1);
  if (validBenchScenarioName(scenario)) {
    choice.scenario = BenchScenario(scenario);
  } else {
    choice.scenario = parseNumber(scenario, "scenario", text);
  }
  choice.environment = parseNumber(text.substr(last + 1), "environment", text);
  std::string systems;
  bool known = false;
  for (const auto& s : config.systems) {
    systems += (systems.empty() ? "" : ", ") + s.name;
    known = known || s.name == choice.system;
  }
  if (!known)
    throw ConfigError("--run '" + text + "': no system '" + choice.system + "' in " +
                      config.file.string() + " (systems: " + systems + ")");
  if (std::find(config.scenarios.begin(), config.scenarios.end(), choice.scenario) ==
      config.scenarios.end()) {
    std::string scenarios;
    for (const BenchScenario& s : config.scenarios)
      scenarios += (scenarios.empty() ? "" : ", ") + s.text();
    throw ConfigError("--run '" + text + "': no scenario " + choice.scenario.text() + " in " +
                      config.file.string() + " (scenarios: " + scenarios + ")");
  }
  if (choice.environment < 0 || choice.environment >= config.environments)
    throw ConfigError("--run '" + text + "': environment " + std::to_string(choice.environment) +
                      " is not in 0.." + std::to_string(config.environments - 1));
  return choice;
}

std::string benchRunReplay(const BenchConfig& config, const BenchPlan& plan,
                           const BenchRunChoice& choice, const fs::path& weights_dir) {
  std::size_t system_index = 0;
  while (config.systems[system_index].name != choice.system) ++system_index;
  const BenchSystem& system = config.systems[system_index];
  const BenchBatch* batch = nullptr;
  for (const BenchBatch& b : plan.batches) {
    if (b.system == system_index && b.scenario == choice.scenario &&
        std::find(b.environments.begin(), b.environments.end(), choice.environment) !=
            b.environments.end())
      batch = &b;
  }
  if (batch == nullptr)
    throw Error("bench plan has no batch for run " + choice.system + "/" + choice.scenario.text() +
                "/" + std::to_string(choice.environment));
  RunConfig run = config.systemConfig(system, choice.scenario);
  if (batch->train) {
    const fs::path weights =
        benchWeightsFile(weights_dir, system.name, batch->scenario, batch->batch);
    if (!fs::exists(weights))
      throw ConfigError(weights.string() + ": no trained weights for system " + system.name +
                        " (run the bench with this --out first)");
    run.weights = weights;
  }
  PluginLoader::Options loader_options;
  loader_options.paths = run.plugin_paths;
  PluginLoader loader(loader_options);
  Pipeline pipeline(run, loader);
  const std::uint64_t seed = benchEnvironmentSeed(config.seed, choice.scenario, choice.environment);
  const std::unique_ptr<DomainProblem> problem = pipeline.problem(seed);
  SampleRecorder recorder;
  const RunOutcome outcome = pipeline.run(*problem, seed, Deadline::never(), &recorder);
  const std::string subtitle = "bench " + config.file.string() + "  \xc2\xb7  system " +
                               system.name + ", " + choice.scenario.label() + ", environment " +
                               std::to_string(choice.environment) + "  \xc2\xb7  seed " +
                               std::to_string(seed);
  return renderRunReplay(pipeline, *problem, outcome, seed, &recorder, subtitle);
}

}  // namespace refinery::app
