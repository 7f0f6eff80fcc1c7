#include "refinery/run_config.h"
#include "refinery/run_config_yaml.h"

#include "refinery/config.h"
#include "refinery/default_config.h"
#include "refinery/error.h"

namespace refinery {

namespace fs = std::filesystem;

namespace {

PluginSpec readPluginSpec(ConfigReader& parent, const std::string& key, PluginInterface interface) {
  ConfigReader reader = parent.childReader(key);
  if (!reader.node().IsMap()) {
    parent.failAt(key, "expected a mapping such as {plugin: NAME, ...settings}");
  }
  PluginSpec spec;
  spec.plugin = reader.require<std::string>("plugin");
  spec.settings = reader.node();
  spec.key_path = reader.keyPath();
  spec.interface = interface;
  // The plugin's own settings are checked by its factory.
  return spec;
}

/// The default config's entry for `key`, as a spec of the run config.
PluginSpec defaultSpec(const std::string& key, const std::string& key_path,
                       PluginInterface interface) {
  PluginSpec spec;
  spec.settings = defaultPluginSettings(key);
  spec.plugin = spec.settings["plugin"].as<std::string>();
  spec.key_path = key_path;
  spec.interface = interface;
  return spec;
}

void requireExisting(ConfigReader& reader, const std::string& key, const fs::path& path) {
  std::error_code ec;
  if (!path.empty() && !fs::exists(path, ec)) {
    reader.failAt(key, "file not found: " + path.string());
  }
}

/// A file, not a folder (`robot: .` would otherwise fail later, on something else).
void requireFile(ConfigReader& reader, const std::string& key, const fs::path& path) {
  requireExisting(reader, key, path);
  std::error_code ec;
  if (!path.empty() && !fs::is_regular_file(path, ec)) {
    reader.failAt(key, "not a file: " + path.string());
  }
}

}  // namespace

TrainingSettings TrainingSettings::read(ConfigReader& training) {
  TrainingSettings t;
  t.problems = static_cast<int>(training.getInt("problems", t.problems, 1, 100000));
  t.samples_per_problem =
      static_cast<int>(training.getInt("samples_per_problem", t.samples_per_problem, 1, 1000000));
  t.episode_length =
      static_cast<int>(training.getInt("episode_length", t.episode_length, 1, 1000000));
  t.step_size = training.getPositive("step_size", t.step_size);
  t.reward_baseline = training.get<bool>("reward_baseline", t.reward_baseline);
  t.reward_violations = training.get<bool>("reward_violations", t.reward_violations);
  t.rule_problems = static_cast<int>(training.getInt("rule_problems", t.rule_problems, 1, 100000));
  if (training.has("warm_start")) {
    ConfigReader warm = training.childReader("warm_start");
    if (!warm.node().IsMap())
      training.failAt("warm_start", "expected a mapping such as {sampler: {plugin: baseline}}");
    auto& w = t.warm_start;
    w.enabled = true;
    if (!warm.has("sampler"))
      warm.fail("missing required key 'sampler' (the reference, e.g. {plugin: baseline})");
    w.sampler = readPluginSpec(warm, "sampler", PluginInterface::Sampler);
    w.problems = static_cast<int>(warm.getInt("problems", w.problems, 1, 100000));
    w.l2 = warm.getPositive("l2", w.l2);
    w.draws = static_cast<int>(warm.getInt("draws", w.draws, 1, 100000));
    warm.finish();
  }
  if (training.has("rewards")) {
    ConfigReader rewards = training.childReader("rewards");
    auto& r = t.rewards;
    r.ik_infeasible = rewards.get<double>("ik_infeasible", r.ik_infeasible);
    r.ik_feasible = rewards.get<double>("ik_feasible", r.ik_feasible);
    r.motion_failure = rewards.get<double>("motion_failure", r.motion_failure);
    r.motion_success = rewards.get<double>("motion_success", r.motion_success);
    rewards.finish();
  }
  training.finish();
  return t;
}

namespace {

/// `key: NUMBER` (both kinds) or `key: {linear: NUMBER, angular: NUMBER}`.
void readLinearAngular(ConfigReader& timing, const std::string& key, double& linear,
                       double& angular) {
  if (!timing.has(key)) return;
  if (timing.node()[key].IsMap()) {
    ConfigReader both = timing.childReader(key);
    linear = both.getPositive("linear", linear);
    angular = both.getPositive("angular", angular);
    both.finish();
    return;
  }
  linear = angular = timing.getPositive(key, linear);
}

}  // namespace

TimingSettings TimingSettings::read(ConfigReader& timing) {
  TimingSettings t;
  readLinearAngular(timing, "velocity", t.velocity_linear, t.velocity_angular);
  readLinearAngular(timing, "acceleration", t.acceleration_linear, t.acceleration_angular);
  if (timing.has("joints")) {
    ConfigReader joints = timing.childReader("joints");
    for (const auto& item : joints.node()) {
      const std::string name = joints.keyText(item.first);
      ConfigReader entry = joints.childReader(name);
      Joint joint;
      joint.velocity = entry.getPositive("velocity", 0.0, true);
      joint.acceleration = entry.getPositive("acceleration", 0.0, true);
      if (entry.has("velocity") && joint.velocity == 0.0)
        entry.failAt("velocity", "must be a finite number > 0, got 0");
      if (entry.has("acceleration") && joint.acceleration == 0.0)
        entry.failAt("acceleration", "must be a finite number > 0, got 0");
      entry.finish();
      joint.where = nodeLocation(joints.file(), item.first) + ": " + joints.qualified(name);
      t.joints[name] = joint;
    }
    joints.finish();
  }
  timing.finish();
  return t;
}

RunConfig RunConfig::load(const fs::path& file) {
  return load(file, true);
}

namespace {

/// Merges `overrides` into `base` (both mappings) as RunConfig::load(file, ..., overrides)
/// documents; `key_path` names where, for errors.
void mergeOverrides(YAML::Node base, const YAML::Node& overrides, const std::string& file,
                    const std::string& key_path) {
  for (const auto& item : overrides) {
    if (!item.first.IsScalar()) {
      throw ConfigError(file + ": overrides" + (key_path.empty() ? "" : " of " + key_path) +
                        ": a key must be a string");
    }
    const std::string key = item.first.as<std::string>();
    const YAML::Node value = item.second;
    YAML::Node existing = base[key];
    const bool other_plugin = value.IsMap() && existing.IsMap() && value["plugin"].IsDefined() &&
                              existing["plugin"].IsDefined() &&
                              value["plugin"].Scalar() != existing["plugin"].Scalar();
    if (value.IsMap() && existing.IsMap() && !other_plugin) {
      mergeOverrides(existing, value, file, key_path.empty() ? key : key_path + "." + key);
    } else {
      base[key] = YAML::Clone(value);
    }
  }
}

}  // namespace

RunConfig RunConfig::load(const fs::path& file, bool weights_must_exist) {
  return load(file, weights_must_exist, YAML::Node());
}

RunConfig RunConfig::load(const fs::path& file, bool weights_must_exist,
                          const YAML::Node& overrides) {
  YAML::Node root = loadYamlFile(file);
  if (overrides.IsDefined() && !overrides.IsNull()) {
    if (!root.IsDefined() || root.IsNull()) {
      throw ConfigError(file.string() + ": the config is empty");
    }
    if (!overrides.IsMap() || !root.IsMap()) {
      throw ConfigError(file.string() + ": overrides: expected a mapping of keys to values");
    }
    mergeOverrides(root, overrides, file.string(), "");
  }
  return runConfigFromYaml(root, file, weights_must_exist);
}

RunConfig runConfigFromYaml(const YAML::Node& root, const fs::path& file, bool weights_must_exist) {
  RunConfig config;
  config.file = file;
  config.dir = file.has_parent_path() ? file.parent_path() : fs::path(".");
  if (!root.IsDefined() || root.IsNull()) {
    throw ConfigError(file.string() + ": the config is empty");
  }
  ConfigReader top(root, file.string(), "");

  config.robot = top.getPath("robot", config.dir);
  requireFile(top, "robot", config.robot);
  if (top.has("srdf")) {
    config.srdf = top.getPath("srdf", config.dir);
    requireFile(top, "srdf", config.srdf);
  } else {
    top.allow("srdf");
  }
  if (top.has("domain")) {
    if (!top.node()["domain"].IsMap()) {
      // Before domains were plugins, `domain:` named a PDDL file.
      top.failAt("domain", "expected the domain plugin, e.g. {plugin: " + defaultPlugin("domain") +
                               "} (a domain's PDDL file now ships with its plugin; `refinery "
                               "plugins` lists the domains)");
    }
    config.domain = readPluginSpec(top, "domain", PluginInterface::Domain);
  } else {
    config.domain = defaultSpec("domain", "domain", PluginInterface::Domain);
  }
  config.seed = top.get<std::uint64_t>("seed", 1);
  config.weights = top.getPath("weights", config.dir);
  if (weights_must_exist) requireExisting(top, "weights", config.weights);

  if (top.has("problem")) {
    ConfigReader problem = top.childReader("problem");
    if (!problem.node().IsMap()) top.failAt("problem", "expected a mapping");
    // Its keys (a generator's, a scene file and a goal) are the domain's to check.
    config.problem.settings = problem.node();
  }

  for (const auto& entry : top.get<std::vector<std::string>>("plugin_paths", {})) {
    fs::path path(entry);
    config.plugin_paths.push_back(
        (path.is_relative() ? config.dir / path : path).lexically_normal());
  }

  config.task_planner =
      defaultSpec("task_planner", "plugins.task_planner", PluginInterface::TaskPlanner);
  config.motion_planner =
      defaultSpec("motion_planner", "plugins.motion_planner", PluginInterface::MotionPlanner);
  config.collision_world =
      defaultSpec("collision_world", "plugins.collision_world", PluginInterface::CollisionWorld);
  if (top.has("plugins")) {
    ConfigReader plugins = top.childReader("plugins");
    if (plugins.has("task_planner")) {
      config.task_planner = readPluginSpec(plugins, "task_planner", PluginInterface::TaskPlanner);
    }
    if (plugins.has("motion_planner")) {
      config.motion_planner =
          readPluginSpec(plugins, "motion_planner", PluginInterface::MotionPlanner);
    }
    if (plugins.has("collision_world")) {
      config.collision_world =
          readPluginSpec(plugins, "collision_world", PluginInterface::CollisionWorld);
    }
    if (plugins.has("samplers")) {
      ConfigReader samplers = plugins.childReader("samplers");
      for (const auto& item : samplers.node()) {
        const std::string type = samplers.keyText(item.first);
        config.samplers.emplace(type, readPluginSpec(samplers, type, PluginInterface::Sampler));
      }
      samplers.finish();
    }
    plugins.finish();
  }

  if (top.has("refinement")) {
    ConfigReader refinement = top.childReader("refinement");
    auto& r = config.refinement;
    r.algorithm = refinement.getChoice("algorithm", r.algorithm, {"randomized", "backtracking"});
    r.max_iterations =
        static_cast<int>(refinement.getInt("max_iterations", r.max_iterations, 1, 1000000));
    r.max_replans = static_cast<int>(refinement.getInt("max_replans", r.max_replans, 0, 10000));
    r.return_after_repeats = static_cast<int>(
        refinement.getInt("return_after_repeats", r.return_after_repeats, 0, 1000000));
    r.forget_facts_after =
        static_cast<int>(refinement.getInt("forget_facts_after", r.forget_facts_after, 0, 1000000));
    r.raise = refinement.getChoice("raise", r.raise, {"last", "most_frequent"});
    r.return_rule = refinement.getChoice("return_rule", r.return_rule, {"fixed", "learned"});
    r.resample_rule =
        refinement.getChoice("resample_rule", r.resample_rule, {"uniform", "learned"});
    r.time_limit_s = refinement.getPositive("time_limit", r.time_limit_s);
    refinement.finish();
  }

  if (top.has("training")) {
    ConfigReader training = top.childReader("training");
    config.training = TrainingSettings::read(training);
  }

  if (top.has("timing")) {
    ConfigReader timing = top.childReader("timing");
    config.timing = TimingSettings::read(timing);
  }

  top.finish();
  return config;
}

std::vector<PluginSpec> RunConfig::pluginSpecs() const {
  std::vector<PluginSpec> specs{domain, task_planner, motion_planner, collision_world};
  for (const auto& [type, spec] : samplers) specs.push_back(spec);
  if (training.warm_start.enabled) specs.push_back(training.warm_start.sampler);
  return specs;
}

PluginContext RunConfig::contextFor(const PluginSpec& spec) const {
  PluginContext context;
  context.config_dir = dir;
  context.config_file = file.string();
  context.key_path = spec.key_path;
  context.seed = seed;
  return context;
}

}  // namespace refinery
