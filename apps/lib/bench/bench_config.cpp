#include "bench/bench_config.h"

#include <algorithm>
#include <set>

#include "bench/bench_ladder.h"
#include "refinery/config.h"
#include "refinery/error.h"
#include "refinery/plugin_loader.h"
#include "refinery/run_config_yaml.h"

namespace refinery::app {

namespace fs = std::filesystem;

namespace {

std::string replaceScenario(std::string pattern, const BenchScenario& scenario) {
  const std::string token = "{N}";
  for (std::size_t at = pattern.find(token); at != std::string::npos; at = pattern.find(token)) {
    pattern.replace(at, token.size(), scenario.text());
  }
  return pattern;
}

/// A grid value in a system's name: a scalar as written, a list as its items joined by "+".
std::string valueName(const YAML::Node& value) {
  if (value.IsScalar()) return value.Scalar();
  std::string text;
  if (value.IsSequence()) {
    for (const YAML::Node& item : value) text += (text.empty() ? "" : "+") + valueName(item);
    return text;
  }
  YAML::Emitter out;
  out << YAML::Flow << value;
  return out.c_str();
}

/// The systems a `grid:` stands for: one per combination of its values, the first key
/// varying slowest.
std::vector<BenchSystem> expandGrid(const BenchSystem& base, const YAML::Node& grid,
                                    const std::string& file, const std::string& path) {
  if (!grid.IsMap() || grid.size() == 0) {
    throw ConfigError(nodeLocation(file, grid) + ": " + path +
                      ".grid: expected a mapping of run config keys to lists of values, e.g. "
                      "{training.step_size: [0.01, 0.05]}");
  }
  std::vector<BenchSystem> systems{base};
  bool first = true;  // the first key opens the name's brackets
  for (const auto& entry : grid) {
    const std::string key = entry.first.as<std::string>();
    const YAML::Node& values = entry.second;
    if (!values.IsSequence() || values.size() == 0) {
      throw ConfigError(nodeLocation(file, values) + ": " + path + ".grid." + key +
                        ": expected a non-empty list of values");
    }
    const std::string leaf = key.substr(key.rfind('.') + 1);
    std::vector<BenchSystem> next;
    for (const BenchSystem& system : systems) {
      for (const YAML::Node& value : values) {
        BenchSystem variant = system;
        variant.overrides.emplace_back(key, value);
        variant.name =
            (first ? system.name + "[" : system.name.substr(0, system.name.size() - 1) + ",") +
            leaf + "=" + valueName(value) + "]";
        next.push_back(std::move(variant));
      }
    }
    systems = std::move(next);
    first = false;
  }
  return systems;
}

/// `root` with `key` (dotted) set to `value`; missing maps on the way are made.
void setDotted(YAML::Node& root, const std::string& key, const YAML::Node& value) {
  YAML::Node node = root;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (dot == std::string::npos) {
      node[part] = YAML::Clone(value);
      return;
    }
    if (!node[part].IsDefined() || node[part].IsNull())
      node[part] = YAML::Node(YAML::NodeType::Map);
    node.reset(node[part]);  // rebinds; `node = node[part]` would assign into the map
    start = dot + 1;
  }
}

std::vector<BenchSystem> readSystem(const YAML::Node& node, const std::string& file,
                                    std::size_t index) {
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
  const YAML::Node overrides = reader.child("overrides");
  if (overrides.IsDefined() && !overrides.IsNull()) {
    if (!overrides.IsMap()) {
      reader.failAt("overrides",
                    "expected a mapping of run config keys to values, e.g. "
                    "{plugins.samplers.grasp_pose.plugin: uniform}");
    }
    for (const auto& entry : overrides)
      system.overrides.emplace_back(reader.keyText(entry.first), entry.second);
  }
  if (!reader.has("grid")) {
    reader.allow("grid");
    reader.finish();
    return {system};
  }
  reader.allow("grid");
  reader.finish();
  return expandGrid(system, node["grid"], file, path);
}

/// Which key of a system's entry, `overrides` or `grid`, made its run config fail to load:
/// `overrides` when they alone fail it.
std::string overriddenKeyAtFault(const BenchConfig& config, std::size_t s, const YAML::Node& node,
                                 const BenchScenario& scenario) {
  if (!node["grid"].IsDefined()) return "overrides";
  if (!node["overrides"].IsDefined() || node["overrides"].IsNull()) return "grid";
  BenchSystem own = config.systems[s];
  own.overrides.resize(node["overrides"].size());  // the grid's come after them
  try {
    config.systemConfig(own, scenario);
  } catch (const ConfigError&) {
    return "overrides";
  }
  return "grid";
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
    top.failAt("scenarios",
               "expected a non-empty list of scenario numbers or names, e.g. [1, 2, 3] or "
               "[hanoi_3, swap]");
  }
  for (const YAML::Node& item : scenarios) {
    const BenchScenario scenario = readBenchScenario(item, name, "scenarios");
    if (std::find(config.scenarios.begin(), config.scenarios.end(), scenario) !=
        config.scenarios.end()) {
      throw ConfigError(nodeLocation(name, item) + ": scenarios: scenario " + scenario.text() +
                        " is listed twice");
    }
    config.scenarios.push_back(scenario);
  }

  const YAML::Node systems = top.child("systems");
  if (!systems.IsDefined() || systems.IsNull()) top.fail("missing required key 'systems'");
  if (!systems.IsSequence() || systems.size() == 0) {
    top.failAt("systems", "expected a non-empty list of {name: ..., config: ...}");
  }
  std::set<std::string> names;
  std::vector<std::size_t> system_node;  // the systems[] entry each system comes from
  for (std::size_t i = 0; i < systems.size(); ++i) {
    for (BenchSystem& system : readSystem(systems[i], name, i)) {
      if (!names.insert(system.name).second) {
        throw ConfigError(nodeLocation(name, systems[i]["name"]) + ": systems[" +
                          std::to_string(i) + "].name: system '" + system.name +
                          "' is named twice");
      }
      config.systems.push_back(std::move(system));
      system_node.push_back(i);
    }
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
  config.validate_with = top.get<std::string>("validate_with", "");
  if (top.has("ladder")) {
    ConfigReader ladder = top.childReader("ladder");
    config.ladder = readBenchLadder(ladder, config.scenarios);
  }
  top.finish();

  // Every run config must load now, not half an hour into the bench.
  for (std::size_t s = 0; s < config.systems.size(); ++s) {
    const std::size_t i = system_node[s];
    for (const BenchScenario& scenario : config.scenarios) {
      const fs::path path = config.systemConfigPath(config.systems[s], scenario);
      const YAML::Node at = systems[i]["config"];
      if (!fs::exists(path)) {
        throw ConfigError(nodeLocation(name, at) + ": systems[" + std::to_string(i) +
                          "].config: file not found for scenario " + scenario.text() + ": " +
                          path.string());
      }
      RunConfig run;
      try {
        run = config.systemConfig(config.systems[s], scenario);
      } catch (const ConfigError& e) {
        if (config.systems[s].overrides.empty()) throw;
        const std::string key = overriddenKeyAtFault(config, s, systems[i], scenario);
        throw ConfigError(nodeLocation(name, systems[i][key]) + ": systems[" + std::to_string(i) +
                          "]." + key + ": system " + config.systems[s].name + ": " + e.what());
      }
      // A problem seed fixed in the run config would make every environment the same.
      if (run.problem.settings.IsMap() && run.problem.settings["seed"].IsDefined()) {
        throw ConfigError(nodeLocation(name, at) + ": systems[" + std::to_string(i) +
                          "].config: " + path.string() +
                          " fixes problem.seed, so every test environment would be the same");
      }
    }
  }
  if (!config.validate_with.empty()) {
    // The plugin must be there now, not when the first run (or training) has finished.
    PluginLoader::Options loader_options;
    loader_options.paths =
        config.systemConfig(config.systems.front(), config.scenarios.front()).plugin_paths;
    PluginLoader loader(loader_options);
    if (!loader.has(PluginInterface::CollisionWorld, config.validate_with)) {
      throw ConfigError(nodeLocation(name, root["validate_with"]) +
                        ": validate_with: no collision_world plugin named '" +
                        config.validate_with + "' (e.g. fcl, bullet)");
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

fs::path BenchConfig::systemConfigPath(const BenchSystem& system,
                                       const BenchScenario& scenario) const {
  const fs::path path = replaceScenario(system.config, scenario);
  return path.is_absolute() ? path : dir / path;
}

RunConfig BenchConfig::systemConfig(const BenchSystem& system,
                                    const BenchScenario& scenario) const {
  const fs::path path = systemConfigPath(system, scenario);
  RunConfig run;
  if (system.overrides.empty()) {
    run = RunConfig::load(path, /*weights_must_exist=*/false);
  } else {
    YAML::Node root = YAML::Clone(loadYamlFile(path));
    for (const auto& [key, value] : system.overrides) setDotted(root, key, value);
    run = runConfigFromYaml(root, path, /*weights_must_exist=*/false);
  }
  if (quick_mode) {
    auto& t = run.training;
    t.problems = std::min(t.problems, quick.training_problems);
    t.samples_per_problem = std::min(t.samples_per_problem, quick.samples_per_problem);
    t.episode_length = std::min(t.episode_length, t.samples_per_problem);
  }
  return run;
}

}  // namespace refinery::app
