#include "bench/bench_config.h"

#include <algorithm>
#include <set>

#include "refinery/config.h"
#include "refinery/error.h"

namespace refinery {

namespace fs = std::filesystem;

namespace {

std::string replaceScenario(std::string pattern, int scenario) {
  const std::string token = "{N}";
  for (std::size_t at = pattern.find(token); at != std::string::npos; at = pattern.find(token)) {
    pattern.replace(at, token.size(), std::to_string(scenario));
  }
  return pattern;
}

BenchSystem readSystem(const YAML::Node& node, const std::string& file, std::size_t index) {
  const std::string path = "systems[" + std::to_string(index) + "]";
  if (!node.IsMap()) {
    throw ConfigError(nodeLocation(file, node) + ": " + path +
                      ": expected a mapping such as {name: B, config: scenario{N}.yaml}");
  }
  ConfigReader reader(node, file, path);
  BenchSystem system;
  system.name = reader.require<std::string>("name");
  if (system.name.empty()) reader.failAt("name", "must not be empty");
  system.config = reader.require<std::string>("config");
  system.train = reader.get<bool>("train", false);
  reader.finish();
  return system;
}

}  // namespace

BenchConfig BenchConfig::load(const fs::path& file) {
  BenchConfig config;
  config.file = file;
  config.dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  const YAML::Node root = loadYamlFile(file);
  if (!root.IsDefined() || root.IsNull())
    throw ConfigError(file.string() + ": the config is empty");
  const std::string name = file.string();
  ConfigReader top(root, name, "");
  config.seed = top.get<std::uint64_t>("seed", 1);
  config.environments = static_cast<int>(top.getInt("environments", 50, 1, 100000));
  config.batch_size = static_cast<int>(top.getInt("batch_size", 5, 1, 100000));

  const YAML::Node scenarios = top.child("scenarios");
  if (!scenarios.IsDefined() || scenarios.IsNull()) top.fail("missing required key 'scenarios'");
  if (!scenarios.IsSequence() || scenarios.size() == 0) {
    top.failAt("scenarios", "expected a non-empty list of scenario numbers, e.g. [1, 2, 3, 4, 5]");
  }
  for (const YAML::Node& item : scenarios) {
    int number = 0;
    try {
      number = item.as<int>();
    } catch (const YAML::Exception&) {
      throw ConfigError(nodeLocation(name, item) + ": scenarios: expected an integer, got '" +
                        item.as<std::string>("?") + "'");
    }
    if (number < 1) {
      throw ConfigError(nodeLocation(name, item) + ": scenarios: a scenario number is >= 1");
    }
    if (std::find(config.scenarios.begin(), config.scenarios.end(), number) !=
        config.scenarios.end()) {
      throw ConfigError(nodeLocation(name, item) + ": scenarios: scenario " +
                        std::to_string(number) + " is listed twice");
    }
    config.scenarios.push_back(number);
  }

  const YAML::Node systems = top.child("systems");
  if (!systems.IsDefined() || systems.IsNull()) top.fail("missing required key 'systems'");
  if (!systems.IsSequence() || systems.size() == 0) {
    top.failAt("systems", "expected a non-empty list of {name: ..., config: ...}");
  }
  std::set<std::string> names;
  for (std::size_t i = 0; i < systems.size(); ++i) {
    BenchSystem system = readSystem(systems[i], name, i);
    if (!names.insert(system.name).second) {
      throw ConfigError(nodeLocation(name, systems[i]["name"]) + ": systems[" + std::to_string(i) +
                        "].name: system '" + system.name + "' is named twice");
    }
    config.systems.push_back(std::move(system));
  }

  const YAML::Node compare = top.child("compare");
  if (compare.IsDefined() && !compare.IsNull()) {
    if (!compare.IsSequence())
      top.failAt("compare", "expected a list of system names, e.g. [B, L]");
    for (const YAML::Node& item : compare) {
      const std::string system = item.as<std::string>("");
      if (names.count(system) == 0) {
        std::string valid;
        for (const auto& s : config.systems) valid += (valid.empty() ? "" : ", ") + s.name;
        throw ConfigError(nodeLocation(name, item) + ": compare: no system named '" + system +
                          "' (systems: " + valid + ")");
      }
      config.compare.push_back(system);
    }
  }

  if (top.has("quick")) {
    ConfigReader quick = top.childReader("quick");
    config.quick.environments =
        static_cast<int>(quick.getInt("environments", config.quick.environments, 1, 100000));
    config.quick.training_problems = static_cast<int>(
        quick.getInt("training_problems", config.quick.training_problems, 1, 100000));
    config.quick.samples_per_problem = static_cast<int>(
        quick.getInt("samples_per_problem", config.quick.samples_per_problem, 1, 100000));
    quick.finish();
  }
  top.finish();

  // Every run config must load now, not half an hour into the bench.
  for (std::size_t i = 0; i < config.systems.size(); ++i) {
    for (int scenario : config.scenarios) {
      const fs::path path = config.systemConfigPath(config.systems[i], scenario);
      const YAML::Node at = systems[i]["config"];
      if (!fs::exists(path)) {
        throw ConfigError(nodeLocation(name, at) + ": systems[" + std::to_string(i) +
                          "].config: file not found for scenario " + std::to_string(scenario) +
                          ": " + path.string());
      }
      const RunConfig run = RunConfig::load(path, /*weights_must_exist=*/false);
      // A problem seed fixed in the run config would make every environment the same.
      if (run.problem.settings.IsMap() && run.problem.settings["seed"].IsDefined()) {
        throw ConfigError(nodeLocation(name, at) + ": systems[" + std::to_string(i) +
                          "].config: " + path.string() +
                          " fixes problem.seed, so every test environment would be the same");
      }
    }
  }
  return config;
}

BenchConfig BenchConfig::quickVersion() const {
  BenchConfig quick_config = *this;
  quick_config.environments = quick.environments;
  quick_config.quick_mode = true;
  return quick_config;
}

fs::path BenchConfig::systemConfigPath(const BenchSystem& system, int scenario) const {
  const fs::path path = replaceScenario(system.config, scenario);
  return path.is_absolute() ? path : dir / path;
}

RunConfig BenchConfig::systemConfig(const BenchSystem& system, int scenario) const {
  RunConfig run = RunConfig::load(systemConfigPath(system, scenario), /*weights_must_exist=*/false);
  if (quick_mode) {
    auto& t = run.training;
    t.problems = std::min(t.problems, quick.training_problems);
    t.samples_per_problem = std::min(t.samples_per_problem, quick.samples_per_problem);
    t.episode_length = std::min(t.episode_length, t.samples_per_problem);
  }
  return run;
}

}  // namespace refinery
